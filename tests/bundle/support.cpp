#include "support.h"

#include <cstdio>
#include <span>

#include "jcf/bundle/checksum.h"
#include "jcf/bundle/format.h"

namespace jcf::bundle::testing {

void storeU32(std::vector<std::uint8_t>& file, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) file[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::uint32_t loadU32(const std::vector<std::uint8_t>& file, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v |= std::uint32_t{file[at + i]} << (8 * i);
  return v;
}

namespace {

// Header size and section count when the header and table lie inside the file.
bool tableBounds(const std::vector<std::uint8_t>& file, std::size_t& headerSize,
                 std::size_t& count) {
  if (file.size() < format::kHeaderFixedSize) return false;
  headerSize = loadU32(file, format::kHeaderSize);
  count = loadU32(file, format::kHeaderSectionCount);
  if (headerSize < format::kHeaderFixedSize + 36 || headerSize > file.size()) return false;
  return count <= (file.size() - headerSize) / format::kSectionEntrySize;
}

}  // namespace

std::optional<SectionSpan> findSection(const std::vector<std::uint8_t>& file, const char* tag) {
  std::size_t headerSize = 0, count = 0;
  if (!tableBounds(file, headerSize, count)) return std::nullopt;
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t entry = headerSize + i * format::kSectionEntrySize;
    bool match = true;
    for (std::size_t k = 0; k < 4; ++k) match = match && file[entry + k] == std::uint8_t(tag[k]);
    if (match) return SectionSpan{entry, loadU32(file, entry + 4), loadU32(file, entry + 8)};
  }
  return std::nullopt;
}

void fixupChecksums(std::vector<std::uint8_t>& file) {
  std::size_t headerSize = 0, count = 0;
  if (!tableBounds(file, headerSize, count)) return;
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t entry = headerSize + i * format::kSectionEntrySize;
    std::size_t offset = loadU32(file, entry + 4), size = loadU32(file, entry + 8);
    if (offset <= file.size() && size <= file.size() - offset) {
      storeU32(file, entry + 12, crc32(std::span(file).subspan(offset, size)));
    }
  }
  std::vector<std::uint8_t> covered(file.begin(), file.begin() + long(headerSize - 4));
  covered.insert(covered.end(), file.begin() + long(headerSize),
                 file.begin() + long(headerSize + count * format::kSectionEntrySize));
  storeU32(file, headerSize - 4, crc32(covered));
}

std::vector<RawSection> splitSections(const std::vector<std::uint8_t>& file) {
  std::vector<RawSection> out;
  std::size_t headerSize = 0, count = 0;
  if (!tableBounds(file, headerSize, count)) return out;
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t entry = headerSize + i * format::kSectionEntrySize;
    RawSection s;
    for (std::size_t k = 0; k < 4; ++k) s.tag[k] = static_cast<char>(file[entry + k]);
    std::size_t offset = loadU32(file, entry + 4), size = loadU32(file, entry + 8);
    s.payload.assign(file.begin() + long(offset), file.begin() + long(offset + size));
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::uint8_t> assemble(const std::vector<std::uint8_t>& like,
                                   const std::vector<RawSection>& sections) {
  std::size_t headerSize = loadU32(like, format::kHeaderSize);
  std::vector<std::uint8_t> out(like.begin(), like.begin() + long(headerSize));
  storeU32(out, format::kHeaderSectionCount, static_cast<std::uint32_t>(sections.size()));
  std::size_t table = out.size();
  out.resize(table + sections.size() * format::kSectionEntrySize);
  for (std::size_t i = 0; i < sections.size(); ++i) {
    std::size_t entry = table + i * format::kSectionEntrySize;
    for (std::size_t k = 0; k < 4; ++k) out[entry + k] = std::uint8_t(sections[i].tag[k]);
    storeU32(out, entry + 4, static_cast<std::uint32_t>(out.size()));
    storeU32(out, entry + 8, static_cast<std::uint32_t>(sections[i].payload.size()));
    out.insert(out.end(), sections[i].payload.begin(), sections[i].payload.end());
    while (out.size() % 4 != 0) out.push_back(0);
  }
  fixupChecksums(out);
  return out;
}

std::string hex(const std::vector<std::uint8_t>& bytes, std::size_t count) {
  std::string s;
  for (std::size_t i = 0; i < count && i < bytes.size(); ++i) {
    char buf[4];
    std::snprintf(buf, sizeof buf, "%02x", bytes[i]);
    s += buf;
  }
  return s;
}

}  // namespace jcf::bundle::testing
