// firstDifference: walks both bundles together through the field lists (fields.h), in file
// order, and reports the first field whose values differ.
#include "jcf/bundle/compare.h"

#include <bit>
#include <concepts>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "jcf/bundle/fields.h"

namespace jcf::bundle {
namespace {

std::string show(const std::string& s) { return "'" + s + "'"; }
std::string show(bool v) { return v ? "true" : "false"; }
std::string show(float v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9g (0x%08X)", static_cast<double>(v),
                std::bit_cast<std::uint32_t>(v));
  return buf;
}
template <class T>
std::string show(T v) {
  if constexpr (BundleEnum<T>) {
    std::string s = std::to_string(static_cast<std::uint32_t>(v));
    std::string_view name = spelling(v);
    return name.empty() ? s : s + " (" + std::string(name) + ")";
  } else {
    return std::to_string(v);
  }
}

// Floats by bit pattern: what the file stores.
bool same(float a, float b) {
  return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}
template <class T>
bool same(const T& a, const T& b) {
  return a == b;
}

class Differ {
 public:
  std::optional<std::string> result;

  template <class Fields>
  void section(const format::Tag&, Fields&& fields) {
    fields(*this);
  }

  template <class T>
  void operator()(std::string_view name, const T& a, const T& b) {
    if (result) return;
    const std::string saved = path_;
    path_ = path_.empty() ? std::string(name) : path_ + "." + std::string(name);
    compare(a, b);
    path_ = saved;
  }

 private:
  template <class T>
  void compare(const T& a, const T& b) {
    if (result) return;
    if constexpr (Record<T>) {
      visitFields(*this, a, b);
    } else if constexpr (Vector<T> || FixedArray<T>) {
      if (a.size() != b.size()) {
        result = path_ + ".size(): " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
        return;
      }
      const std::string base = path_;
      for (std::size_t i = 0; i < a.size() && !result; ++i) {
        // Equal plain elements need no path (saves building one per float or byte).
        if constexpr (!Record<typename T::value_type>) {
          if (same(a[i], b[i])) continue;
        }
        path_ = base + "[" + std::to_string(i) + "]";
        compare(a[i], b[i]);
      }
      path_ = base;
    } else if (!same(a, b)) {
      result = path_ + ": " + show(a) + " vs " + show(b);
    }
  }

  std::string path_;
};

}  // namespace

std::optional<std::string> firstDifference(const Bundle& a, const Bundle& b) {
  Differ d;
  visitSections(d, a, b);
  return d.result;
}

}  // namespace jcf::bundle
