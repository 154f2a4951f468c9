#pragma once
// Appends little-endian primitives to a byte vector (internal to the bundle library). Records
// overflow of the format's 32-bit lengths instead of throwing.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

namespace jcf::bundle::detail {

class ByteWriter {
 public:
  void u8(std::uint8_t v) { out_.push_back(v); }
  void boolean(bool v) { out_.push_back(v ? 1 : 0); }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void count(std::size_t n) {
    if (n > std::numeric_limits<std::uint32_t>::max()) overflow_ = true;
    u32(static_cast<std::uint32_t>(n));
  }
  void bytes(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  void str(std::string_view s) {
    count(s.size());
    out_.insert(out_.end(), s.begin(), s.end());
  }
  void padTo4() {
    while (out_.size() % 4 != 0) out_.push_back(0);
  }
  void patchU32(std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  }

  std::size_t size() const { return out_.size(); }
  bool overflowed() const { return overflow_; }
  std::vector<std::uint8_t>& data() { return out_; }

 private:
  std::vector<std::uint8_t> out_;
  bool overflow_ = false;
};

}  // namespace jcf::bundle::detail
