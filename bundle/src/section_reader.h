#pragma once
// Bounds-checked little-endian reads from one section payload (internal to the bundle library).
// The first failure is recorded with the section tag, the element being decoded and the file
// offset; every later read returns a default value, so decoders need no error plumbing beyond
// checking failed() in their loops.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "jcf/bundle/fields.h"

namespace jcf::bundle::detail {

class SectionReader {
 public:
  SectionReader(std::span<const std::uint8_t> payload, std::size_t fileOffset, std::string tag)
      : data_(payload), base_(fileOffset), tag_(std::move(tag)) {}

  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }
  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t fileOffset() const { return base_ + pos_; }

  // What is being decoded, e.g. "programs[2] 'ssao': attributes[1]"; a stack of parts.
  class Scope {
   public:
    Scope(SectionReader& r, std::string part) : r_(r) { r_.context_.push_back(std::move(part)); }
    ~Scope() { r_.context_.pop_back(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    SectionReader& r_;
  };

  // Adds to the innermost part, e.g. the element's name once it has been read.
  void label(std::string_view text) {
    if (!context_.empty()) context_.back() += text;
  }

  void fail(const std::string& message) {
    if (failed()) return;
    error_ = "section " + tag_ + ": ";
    for (const std::string& part : context_) error_ += part + ": ";
    error_ += message;
  }

  std::uint8_t u8(std::string_view field) {
    if (!need(1, field)) return 0;
    return data_[pos_++];
  }

  std::uint32_t u32(std::string_view field) {
    if (!need(4, field)) return 0;
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t{data_[pos_ + i]} << (8 * i);
    pos_ += 4;
    return v;
  }

  std::int32_t i32(std::string_view field) { return static_cast<std::int32_t>(u32(field)); }
  float f32(std::string_view field) { return std::bit_cast<float>(u32(field)); }

  bool boolean(std::string_view field) {
    std::size_t at = fileOffset();
    std::uint8_t v = u8(field);
    if (v > 1) {
      fail("bool field '" + std::string(field) + "' at offset " + std::to_string(at) + " is " +
           std::to_string(v) + " (must be 0 or 1)");
    }
    return v == 1;
  }

  // An enum stored as u32; valid values are those EnumTraits<E> lists.
  template <BundleEnum E>
  E enumeration(std::string_view field) {
    std::size_t at = fileOffset();
    std::uint32_t v = u32(field);
    const E fallback = EnumTraits<E>::values[0].value;
    if (failed()) return fallback;
    if (!isValid(static_cast<E>(v))) {
      fail("field '" + std::string(field) + "' at offset " + std::to_string(at) + ": " +
           std::string(EnumTraits<E>::name) + " value " + std::to_string(v) + " is not one of " +
           validValues<E>());
      return fallback;
    }
    return static_cast<E>(v);
  }

  // An element count, checked against the bytes left before anything is allocated: each
  // element takes at least minElementSize bytes.
  std::uint32_t count(std::string_view what, std::size_t minElementSize) {
    std::size_t at = fileOffset();
    std::uint32_t n = u32(what);
    if (failed()) return 0;
    std::uint64_t needed = std::uint64_t{n} * minElementSize;
    if (needed > remaining()) {
      fail("count " + std::to_string(n) + " of '" + std::string(what) + "' at offset " +
           std::to_string(at) + " needs at least " + std::to_string(needed) +
           " bytes but the section has " + std::to_string(remaining()) + " left");
      return 0;
    }
    return n;
  }

  std::string str(std::string_view field) {
    std::size_t at = fileOffset();
    std::uint32_t n = u32(field);
    if (failed()) return {};
    if (n > remaining()) {
      fail("string '" + std::string(field) + "' at offset " + std::to_string(at) + " has length " +
           std::to_string(n) + " but the section has " + std::to_string(remaining()) +
           " bytes left");
      return {};
    }
    std::string s(reinterpret_cast<const char*>(data_.data() + pos_), n);
    pos_ += n;
    return s;
  }

  void bytes(std::string_view field, std::span<std::uint8_t> out) {
    if (!need(out.size(), field)) return;
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = data_[pos_ + i];
    pos_ += out.size();
  }

  // After the last field: the payload must be used up exactly.
  void expectEnd() {
    if (!failed() && remaining() != 0) {
      fail(std::to_string(remaining()) + " unexpected bytes after the last field at offset " +
           std::to_string(fileOffset()));
    }
  }

 private:
  bool need(std::size_t n, std::string_view field) {
    if (failed()) return false;
    if (n > remaining()) {
      fail("truncated: field '" + std::string(field) + "' needs " + std::to_string(n) +
           " bytes at offset " + std::to_string(fileOffset()) + ", section has " +
           std::to_string(remaining()) + " left");
      return false;
    }
    return true;
  }

  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
  std::size_t base_;
  std::string tag_;
  std::vector<std::string> context_;
  std::string error_;
};

}  // namespace jcf::bundle::detail
