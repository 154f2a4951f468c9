// The field lists (fields.h) against the structs they describe: every member is listed, every
// listed field reaches the bytes and the comparison, and the derived sizes and section order.
#include "jcf/bundle/fields.h"

#include <gtest/gtest.h>

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "jcf/bundle/codec.h"
#include "jcf/bundle/compare.h"
#include "samples.h"

namespace {

using namespace jcf::bundle;

// ---- Every member is in its field list (compile time) ----

// Converts to any member type: counting how many of these an aggregate accepts counts its
// members, independently of the field list.
struct AnyMember {
  template <class T>
  operator T() const;  // never defined: only used in unevaluated requires-expressions
};

template <class T, class... A>
constexpr std::size_t memberCount() {
  if constexpr (requires { T{std::declval<A>()..., std::declval<AnyMember>()}; }) {
    return memberCount<T, A..., AnyMember>();
  } else {
    return sizeof...(A);
  }
}

struct FieldCounter {
  std::size_t n = 0;
  template <class T>
  constexpr void operator()(std::string_view, const T&) {
    ++n;
  }
  template <class F>
  constexpr void section(const format::Tag&, F&& fields) {
    fields(*this);
  }
};

// Counted at run time: clang 14 cannot evaluate libstdc++ 12's std::string in a constant
// expression, so the member count is compile-time and the comparison a test.
template <class T>
std::size_t listedFields() {
  FieldCounter c;
  T value{};
  if constexpr (std::same_as<T, Bundle>) {
    visitSections(c, value);
  } else {
    visitFields(c, value);
  }
  return c.n;
}

template <class T>
void expectEveryMemberListed(const char* name) {
  EXPECT_EQ(memberCount<T>(), listedFields<T>()) << name << ": a member missing from fields.h";
}

static_assert(memberCount<Target>() == 6);  // the counter itself works

TEST(BundleFields, ListEveryMember) {
  expectEveryMemberListed<Bundle>("Bundle");
  expectEveryMemberListed<CameraData>("CameraData");
  expectEveryMemberListed<RuntimeLight>("RuntimeLight");
  expectEveryMemberListed<Target>("Target");
  expectEveryMemberListed<SamplerState>("SamplerState");
  expectEveryMemberListed<PassInput>("PassInput");
  expectEveryMemberListed<ColorAttachment>("ColorAttachment");
  expectEveryMemberListed<Pass>("Pass");
  expectEveryMemberListed<Resolve>("Resolve");
  expectEveryMemberListed<UniformValue>("UniformValue");
  expectEveryMemberListed<Attribute>("Attribute");
  expectEveryMemberListed<SamplerBinding>("SamplerBinding");
  expectEveryMemberListed<UniformBlockBinding>("UniformBlockBinding");
  expectEveryMemberListed<UniformSlot>("UniformSlot");
  expectEveryMemberListed<Program>("Program");
}

// Minimum sizes follow from the lists: Target is name + 5 u32; a pass has 4 bools and 3 lists.
TEST(BundleFields, MinimumSizesFollowFromTheLists) {
  EXPECT_EQ(minEncodedSize<Target>(), 4u + 5 * 4);
  EXPECT_EQ(minEncodedSize<PassInput>(), 4u + 4 + 3 * 4);
  EXPECT_EQ(minEncodedSize<Resolve>(), 4u + 4);
  EXPECT_EQ(minEncodedSize<RenderPass>(), 4u + 4 + 4);
  EXPECT_EQ(minEncodedSize<Pass>(), 4u + 4 + 4 + 4 + 4 + 4 + 4 + 3 * 1 + 4 + 4 + 1 + 4);
  EXPECT_EQ(minEncodedSize<RuntimeLight>(), 4u + 4 + 12 + 12 + 1 + 1 + 4);
  EXPECT_EQ(minEncodedSize<CameraData>(), 1u + 12 + 4 + 4 + 12 + 12 + 4);
}

struct TagCollector {
  std::vector<format::Tag> tags;
  template <class F>
  void section(const format::Tag& tag, F&&) {
    tags.push_back(tag);
  }
};

TEST(BundleFields, SectionsInTheOrderTheFormatLists) {
  TagCollector collect;
  const Bundle b;
  visitSections(collect, b);
  EXPECT_EQ(collect.tags, std::vector<format::Tag>(format::kRequiredSections.begin(),
                                                   format::kRequiredSections.end()));
}

TEST(BundleFields, EnumTraitsSpellAndRejectValues) {
  EXPECT_EQ(spelling(TargetFormat::Rgba16F), "rgba16f");
  EXPECT_EQ(spelling(static_cast<TargetFormat>(0)), "");
  EXPECT_FALSE(isValid(static_cast<UniformMeaning>(11)));
  EXPECT_TRUE(isValid(UniformMeaning::ShadowMatrix));
  EXPECT_EQ(validValues<Wrap>(), "0 clamp-to-edge, 1 repeat");
}

// ---- Every field is populated in the full sample and reaches bytes and comparison ----

// Walks one bundle's leaves (scalars, strings, enums; the first element of scalar vectors and
// every element of fixed arrays) with their firstDifference paths. With `target` set, changes
// the leaf with that number instead and records its path.
class Leaves {
 public:
  explicit Leaves(std::optional<std::size_t> target = std::nullopt) : target_(target) {}

  std::size_t count = 0;
  std::string changedPath;
  // Paths with indices removed ("passes.inputs.state.compare") of leaves that hold a
  // non-default value somewhere, and of all leaves.
  std::vector<std::string> populated, all;

  template <class F>
  void section(const format::Tag&, F&& fields) {
    fields(*this);
  }

  template <class T>
  void operator()(std::string_view name, T& value) {
    const std::string saved = path_, savedKind = kind_;
    path_ = path_.empty() ? std::string(name) : path_ + "." + std::string(name);
    kind_ = kind_.empty() ? std::string(name) : kind_ + "." + std::string(name);
    walk(value);
    path_ = saved;
    kind_ = savedKind;
  }

 private:
  template <class T>
  void walk(T& v) {
    using jcf::bundle::Record;
    if constexpr (Record<T>) {
      visitFields(*this, v);
    } else if constexpr (FixedArray<T>) {
      const std::string base = path_;
      for (std::size_t i = 0; i < v.size(); ++i) {
        path_ = base + "[" + std::to_string(i) + "]";
        leaf(v[i], typename T::value_type{});
      }
      path_ = base;
    } else if constexpr (Vector<T>) {
      using E = typename T::value_type;
      const std::string base = path_;
      for (std::size_t i = 0; i < v.size(); ++i) {
        path_ = base + "[" + std::to_string(i) + "]";
        if constexpr (Record<E>) {
          walk(v[i]);
        } else if (i == 0) {
          leaf(v[i], E{});
        }
      }
      path_ = base;
    } else {
      leaf(v, T{});
    }
  }

  template <class T>
  void leaf(T& v, const T& defaultValue) {
    note(kind_, all);
    if (!(v == defaultValue)) note(kind_, populated);
    if (target_ && *target_ == count) {
      change(v);
      changedPath = path_;
    }
    ++count;
  }

  static void note(const std::string& kind, std::vector<std::string>& into) {
    for (const std::string& k : into) {
      if (k == kind) return;
    }
    into.push_back(kind);
  }

  template <class T>
  static void change(T& v) {
    if constexpr (std::same_as<T, bool>) {
      v = !v;
    } else if constexpr (std::same_as<T, std::string>) {
      v += "x";
    } else if constexpr (std::same_as<T, float>) {
      v = v + 1.0f;
    } else if constexpr (BundleEnum<T>) {
      // Another valid value, so the change is not also an error.
      for (const auto& e : EnumTraits<T>::values) {
        if (e.value != v) {
          v = e.value;
          return;
        }
      }
    } else {
      v = static_cast<T>(v + 1);
    }
  }

  std::optional<std::size_t> target_;
  std::string path_, kind_;
};

TEST(BundleFields, FullBundleSetsEveryFieldToANonDefaultValue) {
  Bundle b = jcf::bundle::testing::fullBundle();
  Leaves walk;
  visitSections(walk, b);
  std::vector<std::string> unset;
  for (const std::string& k : walk.all) {
    bool found = false;
    for (const std::string& p : walk.populated) found = found || p == k;
    if (!found) unset.push_back(k);
  }
  EXPECT_TRUE(unset.empty()) << "fields at their default in every element, e.g. " << unset[0];
  EXPECT_GT(walk.all.size(), 60u);
}

TEST(BundleFields, EveryFieldReachesTheBytesAndTheComparison) {
  const Bundle base = jcf::bundle::testing::fullBundle();
  const std::vector<std::uint8_t> baseBytes = writeBundle(base);
  Bundle scratch = base;
  Leaves counting;
  visitSections(counting, scratch);
  ASSERT_GT(counting.count, 100u);
  for (std::size_t k = 0; k < counting.count; ++k) {
    Bundle changed = base;
    Leaves change(k);
    visitSections(change, changed);
    std::optional<std::string> diff = firstDifference(base, changed);
    ASSERT_TRUE(diff.has_value()) << change.changedPath;
    EXPECT_EQ(diff->substr(0, change.changedPath.size() + 2), change.changedPath + ": ");
    EXPECT_NE(writeBundle(changed), baseBytes) << change.changedPath << " is not written";
  }
}

}  // namespace
