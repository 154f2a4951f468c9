// writeBundle: header, section table, then the sections the field lists describe (fields.h),
// each padded with zeros to 4 bytes. Every byte comes from the Bundle's values, never from
// memory layout.
#include <array>
#include <concepts>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "byte_writer.h"
#include "jcf/bundle/checksum.h"
#include "jcf/bundle/codec.h"
#include "jcf/bundle/fields.h"
#include "jcf/bundle/format.h"

namespace jcf::bundle {
namespace {

using detail::ByteWriter;

// Encodes one field (docs/bundle.md, "Conventions") by its type.
class FieldWriter {
 public:
  explicit FieldWriter(ByteWriter& w) : w_(w) {}

  template <class T>
  void operator()(std::string_view, const T& value) {
    put(value);
  }

 private:
  template <class T>
  void put(const T& v) {
    if constexpr (std::same_as<T, bool>) {
      w_.boolean(v);
    } else if constexpr (std::same_as<T, std::uint8_t>) {
      w_.u8(v);
    } else if constexpr (std::same_as<T, std::uint32_t>) {
      w_.u32(v);
    } else if constexpr (std::same_as<T, std::int32_t>) {
      w_.i32(v);
    } else if constexpr (std::same_as<T, float>) {
      w_.f32(v);
    } else if constexpr (BundleEnum<T>) {
      w_.u32(static_cast<std::uint32_t>(v));
    } else if constexpr (std::same_as<T, std::string>) {
      w_.str(v);
    } else if constexpr (FixedArray<T>) {
      for (const auto& e : v) put(e);
    } else if constexpr (Vector<T>) {
      w_.count(v.size());
      if constexpr (std::same_as<typename T::value_type, std::uint8_t>) {
        w_.bytes(v);
      } else {
        for (const auto& e : v) put(e);
      }
    } else {
      visitFields(*this, v);
    }
  }

  ByteWriter& w_;
};

// Writes each section's payload and fills in its table entry; sections are zero-padded to 4.
class SectionWriter {
 public:
  SectionWriter(ByteWriter& w, std::size_t tableAt, std::size_t count)
      : w_(w), tableAt_(tableAt), count_(count) {}

  template <class Fields>
  void section(const format::Tag& tag, Fields&& fields) {
    if (failed || index_ == count_) {  // more sections than the table has room for
      failed = true;
      return;
    }
    const std::size_t begin = w_.size();
    FieldWriter f(w_);
    fields(f);
    const std::size_t end = w_.size();
    if (end > std::numeric_limits<std::uint32_t>::max()) {
      failed = true;
      return;
    }
    const std::size_t entry = tableAt_ + index_ * format::kSectionEntrySize;
    for (std::size_t k = 0; k < tag.size(); ++k) {
      w_.data()[entry + k] = static_cast<std::uint8_t>(tag[k]);
    }
    w_.patchU32(entry + 4, static_cast<std::uint32_t>(begin));
    w_.patchU32(entry + 8, static_cast<std::uint32_t>(end - begin));
    w_.patchU32(entry + 12, crc32(std::span(w_.data().data() + begin, end - begin)));
    w_.padTo4();
    ++index_;
  }

  bool failed = false;  // a section past 4 GiB, or more sections than the table holds

 private:
  ByteWriter& w_;
  std::size_t tableAt_;
  std::size_t count_;
  std::size_t index_ = 0;
};

}  // namespace

std::vector<std::uint8_t> writeBundle(const Bundle& bundle) {
  constexpr std::size_t kSections = format::kRequiredSections.size();
  ByteWriter w;
  for (char c : kMagic) w.u8(static_cast<std::uint8_t>(c));
  w.u32(kFormatVersion);
  std::size_t headerSizeAt = w.size();
  w.u32(0);  // header size, patched below
  w.u32(static_cast<std::uint32_t>(kSections));
  w.u32(0);  // flags
  w.str(bundle.compilerVersion);
  w.padTo4();
  w.bytes(bundle.sourceHash);
  std::size_t headerCrcAt = w.size();
  w.u32(0);  // header CRC, patched below
  std::size_t headerSize = w.size();
  w.patchU32(headerSizeAt, static_cast<std::uint32_t>(headerSize));

  // The table is filled in as visitSections writes the sections, in kRequiredSections order.
  std::size_t tableAt = w.size();
  for (std::size_t i = 0; i < kSections * format::kSectionEntrySize; ++i) w.u8(0);
  SectionWriter sections(w, tableAt, kSections);
  visitSections(sections, bundle);
  if (sections.failed) return {};
  if (w.overflowed() || w.size() > std::numeric_limits<std::uint32_t>::max()) return {};

  // The header CRC covers the header before the CRC field and the whole section table.
  std::vector<std::uint8_t>& out = w.data();
  std::vector<std::uint8_t> covered(out.begin(),
                                    out.begin() + static_cast<std::ptrdiff_t>(headerCrcAt));
  covered.insert(
      covered.end(), out.begin() + static_cast<std::ptrdiff_t>(tableAt),
      out.begin() + static_cast<std::ptrdiff_t>(tableAt + kSections * format::kSectionEntrySize));
  w.patchU32(headerCrcAt, crc32(covered));
  return std::move(out);
}

std::vector<std::uint8_t> writeProgramRecord(const Program& program) {
  ByteWriter w;
  FieldWriter f(w);
  f("program", program);
  if (w.overflowed()) return {};
  return std::move(w.data());
}

}  // namespace jcf::bundle
