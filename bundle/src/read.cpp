// readBundle: the container (header, section table, layout, checksums), then the section
// payloads, then validateBundle. Checks run in file order so the first error is the earliest
// problem; nothing is allocated from a size field before that size is checked against the file.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "decode.h"
#include "jcf/bundle/checksum.h"
#include "jcf/bundle/codec.h"
#include "jcf/bundle/format.h"
#include "jcf/bundle/validate.h"

namespace jcf::bundle {
namespace {

using Bytes = std::span<const std::uint8_t>;

std::uint32_t loadU32(Bytes b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t{b[at + i]} << (8 * i);
  return v;
}

std::string hex32(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", v);
  return buf;
}

std::string n(std::uint64_t v) { return std::to_string(v); }

// A tag as text: printable ASCII kept, anything else as \xNN.
std::string tagText(const format::Tag& tag) {
  std::string s;
  for (char c : tag) {
    auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7F && c != '\\') {
      s += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", u);
      s += buf;
    }
  }
  return s;
}

std::string truncated(const std::string& what, std::uint64_t needed, std::uint64_t at,
                      std::uint64_t fileSize) {
  return "truncated: " + what + " needs " + n(needed) + " bytes at offset " + n(at) +
         ", file has " + n(fileSize);
}

using Section = detail::SectionEntry;

ReadResult failure(std::string error) { return ReadResult{std::nullopt, std::move(error)}; }

// What a refused version's writer says about itself: the header's compiler version when it is
// short, printable text that lies inside the file, else nothing (the header may be garbage).
std::string writtenBy(Bytes file) {
  constexpr std::uint32_t kMaxShown = 64;
  const std::uint32_t length = loadU32(file, format::kHeaderVersionLength);
  if (length == 0 || length > kMaxShown || length > file.size() - format::kHeaderVersionText) {
    return {};
  }
  std::string text;
  for (std::size_t i = 0; i < length; ++i) {
    const std::uint8_t c = file[format::kHeaderVersionText + i];
    if (c < 0x20 || c >= 0x7F) return {};
    text += static_cast<char>(c);
  }
  return " (written by " + text + ")";
}

// Which jcfc writes this runtime's version: the build's own when the build says so.
std::string matchingCompiler() {
#ifdef JCF_VERSION
  return std::string("jcfc ") + JCF_VERSION;
#else
  return "the jcfc that matches this runtime";
#endif
}

// A bundle of another format version: both versions and what to do about it.
std::string versionRefusal(Bytes file, std::uint32_t version) {
  const std::string head = "bundle format version " + n(version) + writtenBy(file) + " is ";
  const std::string ours = " than this runtime's version " + n(kFormatVersion);
  if (version < kFormatVersion) {
    return head + "older" + ours + ": recompile the JCF with " + matchingCompiler();
  }
  return head + "newer" + ours +
         ": update the runtime or compile with a jcfc that writes version " + n(kFormatVersion);
}

// Magic, fixed header, version and flags: what the first kHeaderFixedSize bytes decide alone.
std::string checkFixedHeader(Bytes file) {
  const std::size_t size = file.size();
  if (size < kMagic.size()) return truncated("magic", kMagic.size(), 0, size);
  for (std::size_t i = 0; i < kMagic.size(); ++i) {
    if (file[i] != static_cast<std::uint8_t>(kMagic[i])) {
      return "bad magic: not a jcf bundle (expected \"JCFBNDL\\0\", got \"" +
             tagText({static_cast<char>(file[0]), static_cast<char>(file[1]),
                      static_cast<char>(file[2]), static_cast<char>(file[3])}) +
             tagText({static_cast<char>(file[4]), static_cast<char>(file[5]),
                      static_cast<char>(file[6]), static_cast<char>(file[7])}) +
             "\")";
    }
  }
  if (size < format::kHeaderFixedSize) {
    return truncated("header", format::kHeaderFixedSize, 0, size);
  }
  const std::uint32_t version = loadU32(file, format::kHeaderFormatVersion);
  if (version != kFormatVersion) return versionRefusal(file, version);
  const std::uint32_t flags = loadU32(file, format::kHeaderFlags);
  if (flags != 0) {
    return "unsupported header flags " + hex32(flags) + " at offset " + n(format::kHeaderFlags) +
           " (version " + n(kFormatVersion) + " defines none)";
  }
  return {};
}

// Header and section table; on success `sections` holds the validated table.
std::string readContainer(Bytes file, std::string& headerVersion,
                          std::array<std::uint8_t, 32>& headerHash,
                          std::vector<Section>& sections) {
  if (std::string e = checkFixedHeader(file); !e.empty()) return e;
  const std::size_t size = file.size();
  const std::uint32_t headerSize = loadU32(file, format::kHeaderSize);
  const std::uint32_t count = loadU32(file, format::kHeaderSectionCount);
  const std::uint32_t versionLength = loadU32(file, format::kHeaderVersionLength);
  if (versionLength > size - format::kHeaderFixedSize) {
    return truncated("compiler version string (length field at offset 24)", versionLength,
                     format::kHeaderVersionText, size);
  }
  const std::size_t hashAt = format::alignUp(format::kHeaderVersionText + versionLength);
  const std::size_t crcAt = hashAt + format::kHashSize;
  const std::size_t expectedHeaderSize = crcAt + 4;
  if (headerSize != expectedHeaderSize) {
    return "header size field at offset 12 says " + n(headerSize) +
           " bytes, but a compiler version of " + n(versionLength) + " bytes makes it " +
           n(expectedHeaderSize);
  }
  if (headerSize > size) return truncated("header", headerSize, 0, size);
  for (std::size_t i = format::kHeaderVersionText + versionLength; i < hashAt; ++i) {
    if (file[i] != 0) return "header: nonzero padding byte at offset " + n(i);
  }
  const std::uint64_t tableSize = std::uint64_t{count} * format::kSectionEntrySize;
  if (tableSize > size - headerSize) {
    return truncated("section table", tableSize, headerSize, size) + " (" + n(count) +
           " entries of 16 bytes)";
  }
  const std::size_t tableEnd = headerSize + static_cast<std::size_t>(tableSize);

  // The header CRC covers the header up to the CRC field and the section table.
  std::vector<std::uint8_t> covered(file.begin(),
                                    file.begin() + static_cast<std::ptrdiff_t>(crcAt));
  covered.insert(covered.end(), file.begin() + static_cast<std::ptrdiff_t>(headerSize),
                 file.begin() + static_cast<std::ptrdiff_t>(tableEnd));
  const std::uint32_t storedHeaderCrc = loadU32(file, crcAt);
  const std::uint32_t headerCrc = crc32(covered);
  if (storedHeaderCrc != headerCrc) {
    return "header: CRC-32 mismatch (stored " + hex32(storedHeaderCrc) + ", computed " +
           hex32(headerCrc) + ")";
  }
  headerVersion.assign(reinterpret_cast<const char*>(file.data() + format::kHeaderVersionText),
                       versionLength);
  for (std::size_t i = 0; i < format::kHashSize; ++i) headerHash[i] = file[hashAt + i];

  // Layout: sections follow the table in table order, each at the next 4-byte boundary; the
  // padding is zero and the file ends at the padded end of the last section.
  sections.reserve(count);
  std::size_t expected = tableEnd;
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t entry = headerSize + i * format::kSectionEntrySize;
    Section s;
    for (std::size_t k = 0; k < 4; ++k) s.tag[k] = static_cast<char>(file[entry + k]);
    s.offset = loadU32(file, entry + 4);
    s.size = loadU32(file, entry + 8);
    s.crc = loadU32(file, entry + 12);
    const std::string where = "section " + n(i) + " '" + tagText(s.tag) + "'";
    if (s.offset > size) {
      return where + ": offset " + n(s.offset) + " is past the end of the file (" + n(size) +
             " bytes)";
    }
    if (s.offset != expected) {
      return where + ": offset " + n(s.offset) + ", expected " + n(expected) +
             " (sections follow the table in order, each at the next 4-byte boundary)";
    }
    if (s.size > size - s.offset) {
      return truncated("section " + tagText(s.tag), s.size, s.offset, size);
    }
    const std::size_t end = s.offset + s.size;
    const std::size_t padded = format::alignUp(end);
    if (padded > size)
      return truncated("padding after section " + tagText(s.tag), padded - end, end, size);
    for (std::size_t k = end; k < padded; ++k) {
      if (file[k] != 0) return where + ": nonzero padding byte at offset " + n(k);
    }
    expected = padded;
    sections.push_back(s);
  }
  if (expected != size) {
    return n(size - expected) + " unexpected bytes at offset " + n(expected) +
           " after the last section";
  }
  for (const Section& s : sections) {
    const std::uint32_t crc = crc32(file.subspan(s.offset, s.size));
    if (crc != s.crc) {
      return "section " + tagText(s.tag) + ": CRC-32 mismatch (stored " + hex32(s.crc) +
             ", computed " + hex32(crc) + ")";
    }
  }
  return {};
}

}  // namespace

std::string checkBundleHead(std::span<const std::uint8_t> head, std::uint64_t fileSize,
                            std::uint64_t& headEnd) {
  headEnd = 0;
  if (std::string e = checkFixedHeader(head.first(std::min(head.size(), format::kHeaderFixedSize)));
      !e.empty())
    return e;
  const std::uint64_t headerSize = loadU32(head, format::kHeaderSize);
  const std::uint64_t count = loadU32(head, format::kHeaderSectionCount);
  headEnd = headerSize + count * format::kSectionEntrySize;
  if (headEnd > fileSize) {
    return truncated("section table", count * format::kSectionEntrySize, headerSize, fileSize) +
           " (" + n(count) + " entries of 16 bytes)";
  }
  if (head.size() < headEnd) return {};
  std::uint64_t end = headEnd;
  if (count > 0) {
    const auto last = static_cast<std::size_t>(headEnd - format::kSectionEntrySize);
    end = format::alignUp(std::uint64_t{loadU32(head, last + 4)} + loadU32(head, last + 8));
  }
  if (end != fileSize) {
    return "the section table ends the bundle at byte " + n(end) + ", but the file has " +
           n(fileSize) + " bytes";
  }
  return {};
}

ReadResult readBundle(std::span<const std::uint8_t> file) {
  std::string headerVersion;
  std::array<std::uint8_t, 32> headerHash{};
  std::vector<Section> sections;
  if (std::string e = readContainer(file, headerVersion, headerHash, sections); !e.empty()) {
    return failure(std::move(e));
  }

  // Each required section exactly once; unknown tags were checksummed and are skipped.
  std::array<const Section*, format::kRequiredSections.size()> known{};
  for (const Section& s : sections) {
    for (std::size_t k = 0; k < known.size(); ++k) {
      if (s.tag != format::kRequiredSections[k]) continue;
      if (known[k] != nullptr) {
        return failure("section " + tagText(s.tag) + " appears twice (at offsets " +
                       n(known[k]->offset) + " and " + n(s.offset) + ")");
      }
      known[k] = &s;
    }
  }
  for (std::size_t k = 0; k < known.size(); ++k) {
    if (known[k] == nullptr) {
      return failure("required section " + tagText(format::kRequiredSections[k]) + " is missing");
    }
  }

  Bundle b;
  if (std::string e = detail::decodeSections(file, sections, b); !e.empty()) {
    return failure(std::move(e));
  }

  if (b.compilerVersion != headerVersion) {
    return failure("header compiler version '" + headerVersion + "' differs from section META's '" +
                   b.compilerVersion + "'");
  }
  if (b.sourceHash != headerHash) return failure("header source hash differs from section META's");
  if (std::string e = validateBundle(b); !e.empty()) return failure(std::move(e));
  return ReadResult{std::move(b), {}};
}

}  // namespace jcf::bundle
