// Section payload decoding: one generic reader over the field lists. Every count is checked
// against the bytes left times the element's minimum encoded size before anything is reserved.
#include "decode.h"

#include <concepts>
#include <string>
#include <string_view>
#include <vector>

#include "jcf/bundle/codec.h"
#include "jcf/bundle/fields.h"
#include "section_reader.h"

namespace jcf::bundle::detail {
namespace {

class FieldReader {
 public:
  explicit FieldReader(SectionReader& r) : r_(r) {}

  template <class T>
  void operator()(std::string_view name, T& value) {
    read(name, value);
  }

 private:
  template <class T>
  void read(std::string_view name, T& v) {
    if constexpr (std::same_as<T, bool>) {
      v = r_.boolean(name);
    } else if constexpr (std::same_as<T, std::uint8_t>) {
      v = r_.u8(name);
    } else if constexpr (std::same_as<T, std::uint32_t>) {
      v = r_.u32(name);
    } else if constexpr (std::same_as<T, std::int32_t>) {
      v = r_.i32(name);
    } else if constexpr (std::same_as<T, float>) {
      v = r_.f32(name);
    } else if constexpr (BundleEnum<T>) {
      v = r_.enumeration<T>(name);
    } else if constexpr (std::same_as<T, std::string>) {
      v = r_.str(name);
      // The element's name makes later messages readable: "targets[0] 'ao': field 'format'".
      if (name == "name" && !r_.failed()) r_.label(" '" + v + "'");
    } else if constexpr (FixedArray<T>) {
      if constexpr (std::same_as<typename T::value_type, std::uint8_t>) {
        r_.bytes(name, v);
      } else {
        for (auto& e : v) read(name, e);
      }
    } else if constexpr (Vector<T>) {
      readVector(name, v);
    } else {
      SectionReader::Scope scope(r_, std::string(name));
      visitFields(*this, v);
    }
  }

  template <class E>
  void readVector(std::string_view name, std::vector<E>& v) {
    const std::uint32_t n = r_.count(name, minEncodedSize<E>());
    if constexpr (std::same_as<E, std::uint8_t>) {
      v.resize(n);
      r_.bytes(name, v);
    } else {
      v.reserve(n);
      for (std::uint32_t i = 0; i < n && !r_.failed(); ++i) {
        if constexpr (Record<E>) {
          SectionReader::Scope scope(r_, std::string(name) + "[" + std::to_string(i) + "]");
          visitFields(*this, v.emplace_back());
        } else {
          read(name, v.emplace_back());
        }
      }
    }
  }

  SectionReader& r_;
};

class SectionDecoder {
 public:
  SectionDecoder(std::span<const std::uint8_t> file, std::span<const SectionEntry> sections)
      : file_(file), sections_(sections) {}

  template <class Fields>
  void section(const format::Tag& tag, Fields&& fields) {
    if (!error.empty()) return;
    const SectionEntry* s = nullptr;
    for (const SectionEntry& e : sections_) {
      if (e.tag == tag) s = &e;
    }
    const std::string name(tag.begin(), tag.end());
    if (s == nullptr) {
      error = "required section " + name + " is missing";
      return;
    }
    SectionReader r(file_.subspan(s->offset, s->size), s->offset, name);
    FieldReader f(r);
    fields(f);
    r.expectEnd();
    if (r.failed()) error = r.error();
  }

  std::string error;

 private:
  std::span<const std::uint8_t> file_;
  std::span<const SectionEntry> sections_;
};

}  // namespace

std::string decodeSections(std::span<const std::uint8_t> file,
                           std::span<const SectionEntry> sections, Bundle& b) {
  SectionDecoder decoder(file, sections);
  visitSections(decoder, b);
  return decoder.error;
}

}  // namespace jcf::bundle::detail

namespace jcf::bundle {

ProgramRecordResult readProgramRecord(std::span<const std::uint8_t> bytes) {
  detail::SectionReader r(bytes, 0, "program record");
  detail::FieldReader f(r);
  Program program;
  f("program", program);
  r.expectEnd();
  if (r.failed()) return {std::nullopt, r.error()};
  return {std::move(program), {}};
}

}  // namespace jcf::bundle
