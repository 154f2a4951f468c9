// Round trip, determinism, golden header bytes, the comparison helper and file I/O.
#include "jcf/bundle/codec.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "jcf/bundle/compare.h"
#include "samples.h"
#include "support.h"

namespace {

using namespace jcf::bundle;
using jcf::bundle::testing::fullBundle;
using jcf::bundle::testing::smallBundle;

void expectRoundTrip(const Bundle& b) {
  std::vector<std::uint8_t> bytes = writeBundle(b);
  ASSERT_FALSE(bytes.empty());
  ReadResult r = readBundle(bytes);
  ASSERT_TRUE(r.bundle.has_value()) << r.error;
  EXPECT_EQ(r.error, "");
  std::optional<std::string> diff = firstDifference(b, *r.bundle);
  EXPECT_FALSE(diff.has_value()) << *diff;
}

TEST(BundleCodec, RoundTripFullBundle) { expectRoundTrip(fullBundle()); }
TEST(BundleCodec, RoundTripSmallBundle) { expectRoundTrip(smallBundle()); }
TEST(BundleCodec, RoundTripMinimalBundle) {
  // The least a valid bundle holds: its output target.
  Bundle b;
  b.targets.push_back({"output", TargetFormat::Rgba8, TargetRole::Output, 1, 0});
  expectRoundTrip(b);
}

TEST(BundleCodec, DefaultBundleWritesButHasNoOutput) {
  std::vector<std::uint8_t> bytes = writeBundle(Bundle{});
  ASSERT_FALSE(bytes.empty());
  EXPECT_EQ(readBundle(bytes).error, "no target has role output (exactly one must)");
}

TEST(BundleCodec, RoundTripKeepsFloatBitPatterns) {
  Bundle b = smallBundle();
  b.camera.fovDegrees = -0.0f;
  b.camera.margin = std::numeric_limits<float>::quiet_NaN();
  b.camera.background = {std::numeric_limits<float>::infinity(),
                         std::numeric_limits<float>::denorm_min(), 1e-38f};
  expectRoundTrip(b);
}

TEST(BundleCodec, FullBundleIsFullyPopulated) {
  // Guards the round-trip test: each field differs from its default somewhere.
  Bundle b = fullBundle();
  Bundle d;
  EXPECT_TRUE(firstDifference(b, d).has_value());
  EXPECT_NE(b.camera.orthographic, d.camera.orthographic);
  EXPECT_NE(b.camera.fovDegrees, d.camera.fovDegrees);
  EXPECT_NE(b.camera.margin, d.camera.margin);
  EXPECT_NE(b.camera.background, d.camera.background);
  EXPECT_NE(b.camera.direction, d.camera.direction);
  EXPECT_NE(b.camera.up, d.camera.up);
  EXPECT_NE(b.camera.hullReach, d.camera.hullReach);
  EXPECT_GE(b.passes.size(), 3u);
  EXPECT_GE(b.programs.size(), 3u);
  EXPECT_GE(b.targets.size(), 3u);
  EXPECT_TRUE(b.programs[0].attributes.empty());  // empty vectors round-trip too
  EXPECT_NE(b.programs[1].vertexSource.find("分子"), std::string::npos);
}

TEST(BundleCodec, FirstDifferenceFindsEachKindOfChange) {
  const Bundle base = fullBundle();
  auto differs = [&](auto mutate) {
    Bundle b = base;
    mutate(b);
    return firstDifference(base, b);
  };
  EXPECT_EQ(differs([](Bundle& b) { b.camera.up[2] = 0.25f; }).value_or(""),
            "camera.up[2]: 0.200000003 (0x3E4CCCCD) vs 0.25 (0x3E800000)");
  EXPECT_EQ(differs([](Bundle& b) { b.camera.hullReach = 1.0f; }).value_or(""),
            "camera.hullReach: 0.63639611 (0x3F22EADB) vs 1 (0x3F800000)");
  EXPECT_EQ(differs([](Bundle& b) { b.programs[2].values[1].data[3] = 7; }).value_or(""),
            "programs[2].values[1].data[3]: 0 (0x00000000) vs 7 (0x40E00000)");
  EXPECT_EQ(differs([](Bundle& b) { b.passes[4].inputs.clear(); }).value_or(""),
            "passes[4].inputs.size(): 2 vs 0");
  EXPECT_EQ(differs([](Bundle& b) { b.passes[2].inputs[0].target = 4; }).value_or(""),
            "passes[2].inputs[0].target: 0 vs 4");
  EXPECT_EQ(differs([](Bundle& b) {
              b.passes[2].inputs[1].state.compare = DepthCompare::None;
            }).value_or(""),
            "passes[2].inputs[1].state.compare: 1 (less-or-equal) vs 0 (none)");
  EXPECT_EQ(differs([](Bundle& b) { b.passes[5].depthTarget = 3; }).value_or(""),
            "passes[5].depthTarget: 4294967295 vs 3");
  EXPECT_EQ(differs([](Bundle& b) { b.targets[6].role = TargetRole::Rendered; }).value_or(""),
            "targets[6].role: 2 (output) vs 1 (rendered)");
  EXPECT_EQ(differs([](Bundle& b) { b.passes[0].depthTest = false; }).value_or(""),
            "passes[0].depthTest: true vs false");
  EXPECT_EQ(differs([](Bundle& b) { b.noiseTexture[63] ^= 1; }).value_or("").substr(0, 16),
            "noiseTexture[63]");
  EXPECT_EQ(
      differs([](Bundle& b) { b.lights[2].shadowStrength = 0.0f; }).value_or("").substr(0, 26),
      "lights[2].shadowStrength: ");  // -0.0 vs 0.0 differ by bits
  EXPECT_FALSE(differs([](Bundle&) {}).has_value());
}

TEST(BundleCodec, DeterministicBytes) {
  EXPECT_EQ(writeBundle(fullBundle()), writeBundle(fullBundle()));
  Bundle a = fullBundle();
  std::vector<std::uint8_t> first = writeBundle(a);
  ReadResult r = readBundle(first);
  ASSERT_TRUE(r.bundle) << r.error;
  EXPECT_EQ(writeBundle(*r.bundle), first);
}

TEST(BundleCodec, GoldenHeader) {
  // magic | version 7 | header size 72 | 7 sections | flags 0 | version length 8 | "jcfc 1.0"
  // | first 28 bytes of SHA-256("abc").
  std::vector<std::uint8_t> bytes = writeBundle(smallBundle());
  EXPECT_EQ(jcf::bundle::testing::hex(bytes, 64),
            "4a4346424e444c00"
            "07000000"
            "48000000"
            "07000000"
            "00000000"
            "08000000"
            "6a63666320312e30"
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61");
  // Section table: META first, at 72 + 7 * 16 = 184.
  EXPECT_EQ(jcf::bundle::testing::hex(
                std::vector<std::uint8_t>(bytes.begin() + 72, bytes.begin() + 80), 8),
            "4d455441b8000000");
}

// The payload bytes of a section, written out by hand from docs/bundle.md.
std::string sectionHex(const std::vector<std::uint8_t>& bytes, const char* tag) {
  auto s = jcf::bundle::testing::findSection(bytes, tag);
  if (!s) return "missing";
  return jcf::bundle::testing::hex(
      std::vector<std::uint8_t>(bytes.begin() + long(s->offset),
                                bytes.begin() + long(s->offset + s->size)),
      s->size);
}

TEST(BundleCodec, GoldenTargetsAndPasses) {
  std::vector<std::uint8_t> bytes = writeBundle(smallBundle());
  EXPECT_EQ(
      sectionHex(bytes, "TRGT"),
      "02000000"                                    // 2 targets
      "02000000616f"                                // "ao"
      "0400000001000000020000000000000001000000"    // r8, rendered, divisor 2, fixed 0, 1 sample
      "060000006f7574707574"                        // "output"
      "0100000002000000010000000000000001000000");  // rgba8, output, divisor 1, fixed 0, 1
  EXPECT_EQ(sectionHex(bytes, "PASS"),
            "01000000"                  // 1 pass
            "04000000706f7374"          // "post"
            "04000000"                  // kind fullscreen
            "00000000"                  // program 0
            "00000000"                  // object fullscreen triangle
            "010000000100000001000000"  // 1 colour target: target 1, background
            "ffffffff"                  // depthTarget kNoIndex
            "01000000"                  // 1 input:
            "0000000000000000"          //   sampler 0, target 0
            "010000000000000000000000"  //   linear, clamp-to-edge, no compare
            "000101"                    // clearDepth, depthTest, depthWrite
            "01000000"                  // cull back
            "ffffffff"                  // lightSlot -1
            "00"                        // no alpha to coverage
            "00000000"                  // no resolves
            "01000000"                  // 1 render pass:
            "0000000001000000"          //   from pass 0, 1 pass
            "00000000");                //   nothing invalidated
}

TEST(BundleCodec, GoldenCamera) {
  Bundle b = smallBundle();
  b.camera.hullReach = 1.5f;
  EXPECT_EQ(sectionHex(writeBundle(b), "CAMR"),
            "00"                        // perspective
            "000000000000000000000000"  // background 0, 0, 0
            "00002042"                  // fovDegrees 40
            "cdcc8c3f"                  // margin 1.1
            "0000000000000000000080bf"  // direction 0, 0, -1
            "000000000000803f00000000"  // up 0, 1, 0
            "0000c03f");                // hullReach 1.5
}

TEST(BundleCodec, SectionsAreAlignedAndPaddingIsZero) {
  std::vector<std::uint8_t> bytes = writeBundle(fullBundle());
  EXPECT_EQ(bytes.size() % 4, 0u);
  for (const char* tag : {"META", "CAMR", "LGHT", "TRGT", "PROG", "PASS", "NOIS"}) {
    auto s = jcf::bundle::testing::findSection(bytes, tag);
    ASSERT_TRUE(s) << tag;
    EXPECT_EQ(s->offset % 4, 0u) << tag;
    for (std::size_t i = s->offset + s->size; i % 4 != 0; ++i) EXPECT_EQ(bytes[i], 0) << tag;
  }
}

TEST(BundleCodec, ReadBundleFile) {
  auto path = std::filesystem::temp_directory_path() / "jcf_bundle_test_roundtrip.jcfb";
  std::vector<std::uint8_t> bytes = writeBundle(fullBundle());
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
  ReadResult r = readBundleFile(path.string());
  ASSERT_TRUE(r.bundle) << r.error;
  EXPECT_FALSE(firstDifference(fullBundle(), *r.bundle).has_value());
  std::filesystem::remove(path);

  ReadResult missing = readBundleFile(path.string());
  EXPECT_FALSE(missing.bundle);
  EXPECT_NE(missing.error.find("cannot open"), std::string::npos) << missing.error;
  EXPECT_EQ(missing.error.find(path.string()), std::string::npos) << "the caller names the path";
}

// The head is checked before the rest is read: a 3 GiB sparse file of zeros is refused for its
// magic (it took 11 s and 3.15 GB to say so before), and a good bundle with bytes appended is
// refused for its declared end without reading what follows.
TEST(BundleCodec, ReadBundleFileChecksTheHeadFirst) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto zeros = dir / ("jcf_zeros_" + std::to_string(::getpid()) + ".bundle");
  { std::ofstream out(zeros, std::ios::binary); }
  std::filesystem::resize_file(zeros, std::uint64_t{3} << 30);  // sparse: no disk used
  const ReadResult bad = readBundleFile(zeros.string());
  EXPECT_FALSE(bad.bundle);
  EXPECT_NE(bad.error.find("bad magic"), std::string::npos) << bad.error;
  std::filesystem::remove(zeros);

  const auto longer = dir / ("jcf_longer_" + std::to_string(::getpid()) + ".bundle");
  std::vector<std::uint8_t> bytes = writeBundle(smallBundle());
  const std::size_t good = bytes.size();
  bytes.resize(good + 4096, 0);
  {
    std::ofstream out(longer, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  }
  const ReadResult appended = readBundleFile(longer.string());
  EXPECT_FALSE(appended.bundle);
  EXPECT_NE(
      appended.error.find("the section table ends the bundle at byte " + std::to_string(good) +
                          ", but the file has " + std::to_string(good + 4096) + " bytes"),
      std::string::npos)
      << appended.error;
  std::filesystem::remove(longer);
}

}  // namespace
