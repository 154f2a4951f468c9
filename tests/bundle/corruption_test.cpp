// Damaged and hostile inputs: every one is an error with a specific message, never a crash.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "jcf/bundle/codec.h"
#include "jcf/bundle/format.h"
#include "jcf/bundle/validate.h"
#include "samples.h"
#include "support.h"

namespace {

using namespace jcf::bundle;
using namespace jcf::bundle::testing;
using Bytes = std::vector<std::uint8_t>;

// The error readBundle gives for `bytes`; fails the test if it reads successfully.
std::string errorOf(const Bytes& bytes) {
  ReadResult r = readBundle(bytes);
  EXPECT_FALSE(r.bundle.has_value());
  EXPECT_FALSE(r.error.empty());
  return r.error;
}

#define EXPECT_ERROR(bytes, substring)                                       \
  do {                                                                       \
    std::string e_ = errorOf(bytes);                                         \
    EXPECT_NE(e_.find(substring), std::string::npos) << "error was: " << e_; \
  } while (0)

SectionSpan section(const Bytes& bytes, const char* tag) {
  auto s = findSection(bytes, tag);
  EXPECT_TRUE(s.has_value()) << tag;
  return s.value_or(SectionSpan{});
}

TEST(BundleCorruption, EveryByteFlipIsAnError) {
  const Bytes good = writeBundle(smallBundle());
  ASSERT_TRUE(readBundle(good).bundle);
  for (std::uint8_t mask : {std::uint8_t{0xFF}, std::uint8_t{0x01}, std::uint8_t{0x80}}) {
    for (std::size_t i = 0; i < good.size(); ++i) {
      Bytes bad = good;
      bad[i] ^= mask;
      ReadResult r = readBundle(bad);
      EXPECT_FALSE(r.bundle.has_value())
          << "flip 0x" << std::hex << int(mask) << " at " << std::dec << i;
      EXPECT_FALSE(r.error.empty()) << i;
    }
  }
}

TEST(BundleCorruption, EveryTruncationIsAnError) {
  const Bytes good = writeBundle(smallBundle());
  for (std::size_t n = 0; n < good.size(); ++n) {
    Bytes bad(good.begin(), good.begin() + long(n));
    ReadResult r = readBundle(bad);
    EXPECT_FALSE(r.bundle.has_value()) << "length " << n;
    EXPECT_FALSE(r.error.empty()) << n;
  }
  EXPECT_ERROR(Bytes{}, "truncated: magic needs 8 bytes at offset 0, file has 0");
  EXPECT_ERROR(Bytes(good.begin(), good.begin() + 20), "truncated: header needs 28 bytes");
}

TEST(BundleCorruption, WrongMagic) {
  Bytes bad = writeBundle(smallBundle());
  bad[3] = 'X';
  EXPECT_ERROR(bad, "bad magic: not a jcf bundle (expected \"JCFBNDL\\0\", got \"JCFXNDL\\x00\")");
}

TEST(BundleCorruption, OlderVersionIsRefusedWithTheFix) {
  Bytes old = writeBundle(smallBundle());
  storeU32(old, format::kHeaderFormatVersion, 1);
  EXPECT_EQ(errorOf(old),
            "bundle format version 1 (written by jcfc 1.0) is older than this runtime's version 7: "
            "recompile the JCF with jcfc " JCF_VERSION);
  // Version 2 had no camera.hullReach, version 3 no multisampling, version 4 no sRGB targets,
  // version 5 no drawn bounds:
  // refused the same way, never read with a guessed value.
  storeU32(old, format::kHeaderFormatVersion, 2);
  EXPECT_EQ(errorOf(old),
            "bundle format version 2 (written by jcfc 1.0) is older than this runtime's version 7: "
            "recompile the JCF with jcfc " JCF_VERSION);
  storeU32(old, format::kHeaderFormatVersion, 3);
  EXPECT_EQ(errorOf(old),
            "bundle format version 3 (written by jcfc 1.0) is older than this runtime's version 7: "
            "recompile the JCF with jcfc " JCF_VERSION);
  storeU32(old, format::kHeaderFormatVersion, 4);
  EXPECT_EQ(errorOf(old),
            "bundle format version 4 (written by jcfc 1.0) is older than this runtime's version 7: "
            "recompile the JCF with jcfc " JCF_VERSION);
  // Version 5 drew every post pass full screen: no drawn bounds, no connector quads.
  storeU32(old, format::kHeaderFormatVersion, 5);
  EXPECT_EQ(errorOf(old),
            "bundle format version 5 (written by jcfc 1.0) is older than this runtime's version 7: "
            "recompile the JCF with jcfc " JCF_VERSION);
  // Version 6 had no render passes: a framebuffer bind per pass, nothing invalidated.
  storeU32(old, format::kHeaderFormatVersion, 6);
  EXPECT_EQ(errorOf(old),
            "bundle format version 6 (written by jcfc 1.0) is older than this runtime's version 7: "
            "recompile the JCF with jcfc " JCF_VERSION);
}

TEST(BundleCorruption, NewerVersionIsRefusedWithTheFix) {
  Bytes newer = writeBundle(smallBundle());
  storeU32(newer, format::kHeaderFormatVersion, 8);
  EXPECT_EQ(errorOf(newer),
            "bundle format version 8 (written by jcfc 1.0) is newer than this runtime's version 7: "
            "update the runtime or compile with a jcfc that writes version 7");
}

TEST(BundleCorruption, RefusedVersionShowsOnlyPrintableCompilerText) {
  Bytes bad = writeBundle(smallBundle());
  storeU32(bad, format::kHeaderFormatVersion, 8);
  bad[format::kHeaderVersionText + 2] = 0x07;  // a control byte in "jcfc 1.0"
  EXPECT_EQ(errorOf(bad).substr(0, 34), "bundle format version 8 is newer t");
  storeU32(bad, format::kHeaderVersionLength, 0xFFFFFFFFu);  // and a length past the file
  EXPECT_EQ(errorOf(bad).substr(0, 34), "bundle format version 8 is newer t");
}

TEST(BundleCorruption, NonzeroFlags) {
  Bytes bad = writeBundle(smallBundle());
  storeU32(bad, format::kHeaderFlags, 4);
  EXPECT_ERROR(bad, "unsupported header flags 0x00000004 at offset 20");
}

TEST(BundleCorruption, HeaderCrc) {
  Bytes bad = writeBundle(smallBundle());
  bad[40] ^= 1;  // inside the source hash
  EXPECT_ERROR(bad, "header: CRC-32 mismatch (stored 0x");
}

TEST(BundleCorruption, SectionCrc) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan prog = section(bad, "PROG");
  bad[prog.offset + 5] ^= 0x20;
  EXPECT_ERROR(bad, "section PROG: CRC-32 mismatch (stored 0x");
}

TEST(BundleCorruption, HugeVersionLengthInSmallFile) {
  Bytes bad = writeBundle(smallBundle());
  storeU32(bad, format::kHeaderVersionLength, 0xFFFFFFFFu);
  EXPECT_ERROR(bad,
               "truncated: compiler version string (length field at offset 24) needs "
               "4294967295 bytes at offset 28");
}

TEST(BundleCorruption, HeaderSizeMismatch) {
  Bytes bad = writeBundle(smallBundle());
  storeU32(bad, format::kHeaderSize, 76);
  EXPECT_ERROR(bad,
               "header size field at offset 12 says 76 bytes, but a compiler version of 8 "
               "bytes makes it 72");
}

TEST(BundleCorruption, SectionTablePastEnd) {
  Bytes bad = writeBundle(smallBundle());
  Bytes shortFile(bad.begin(), bad.begin() + 100);
  EXPECT_ERROR(shortFile, "truncated: section table needs 112 bytes at offset 72, file has 100");
  storeU32(bad, format::kHeaderSectionCount, 0x10000000u);
  EXPECT_ERROR(bad, "truncated: section table needs 4294967296 bytes at offset 72");
}

TEST(BundleCorruption, SectionOffsetPastEnd) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan prog = section(bad, "PROG");
  storeU32(bad, prog.entry + 4, 0x7FFFFFF0u);
  fixupChecksums(bad);
  EXPECT_ERROR(bad, "section 4 'PROG': offset 2147483632 is past the end of the file");
}

TEST(BundleCorruption, SectionSizePastEnd) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan nois = section(bad, "NOIS");
  storeU32(bad, nois.entry + 8, 1000);
  fixupChecksums(bad);
  EXPECT_ERROR(bad,
               "truncated: section NOIS needs 1000 bytes at offset " + std::to_string(nois.offset));
}

TEST(BundleCorruption, SectionOffsetNotWhereExpected) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan camr = section(bad, "CAMR");
  storeU32(bad, camr.entry + 4, static_cast<std::uint32_t>(camr.offset + 4));
  fixupChecksums(bad);
  EXPECT_ERROR(bad, "section 1 'CAMR': offset " + std::to_string(camr.offset + 4) + ", expected " +
                        std::to_string(camr.offset));
}

TEST(BundleCorruption, NonzeroPadding) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan meta = section(bad, "META");
  ASSERT_NE(meta.size % 4, 0u);  // "jcfc 1.0", "a.json", hash: 54 bytes, 2 of padding
  bad[meta.offset + meta.size] = 7;
  EXPECT_ERROR(bad, "section 0 'META': nonzero padding byte at offset " +
                        std::to_string(meta.offset + meta.size));
}

TEST(BundleCorruption, TrailingBytes) {
  Bytes bad = writeBundle(smallBundle());
  bad.insert(bad.end(), {0, 0, 0, 0});
  EXPECT_ERROR(bad, "4 unexpected bytes at offset " + std::to_string(bad.size() - 4) +
                        " after the last section");
}

TEST(BundleCorruption, HugeCount) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan lght = section(bad, "LGHT");
  storeU32(bad, lght.offset, 0xFFFFFFFFu);
  fixupChecksums(bad);
  EXPECT_ERROR(bad, "section LGHT: count 4294967295 of 'lights' at offset " +
                        std::to_string(lght.offset) + " needs at least 163208757210 bytes");
}

TEST(BundleCorruption, HugeStringLength) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan meta = section(bad, "META");
  storeU32(bad, meta.offset, 0xFFFFFFF0u);
  fixupChecksums(bad);
  EXPECT_ERROR(bad, "section META: string 'compilerVersion' at offset " +
                        std::to_string(meta.offset) + " has length 4294967280");
}

TEST(BundleCorruption, BadEnumValue) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan trgt = section(bad, "TRGT");
  // count, then target 0: name "ao" (4 + 2 bytes), then its format.
  std::size_t formatAt = trgt.offset + 4 + 4 + 2;
  ASSERT_EQ(loadU32(bad, formatAt), 4u);  // R8
  storeU32(bad, formatAt, 99);
  fixupChecksums(bad);
  EXPECT_ERROR(
      bad, "section TRGT: targets[0] 'ao': field 'format' at offset " + std::to_string(formatAt) +
               ": TargetFormat value 99 is not one of 1 rgba8, 2 rgba16f, 3 depth24, 4 r8");
}

TEST(BundleCorruption, BoolByteOfTwo) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan camr = section(bad, "CAMR");
  bad[camr.offset] = 2;  // orthographic
  fixupChecksums(bad);
  EXPECT_ERROR(bad, "section CAMR: camera: bool field 'orthographic' at offset " +
                        std::to_string(camr.offset) + " is 2 (must be 0 or 1)");
}

TEST(BundleCorruption, HugeCountOfNestedElements) {
  // PASS: count, then pass 0: name "post", kind, program, object, then the colour target count.
  Bytes bad = writeBundle(smallBundle());
  SectionSpan pass = section(bad, "PASS");
  std::size_t countAt = pass.offset + 4 + 4 + 4 + 4 + 4 + 4;
  ASSERT_EQ(loadU32(bad, countAt), 1u);
  storeU32(bad, countAt, 1000000);
  fixupChecksums(bad);
  EXPECT_ERROR(bad, "section PASS: passes[0] 'post': count 1000000 of 'colorTargets' at offset " +
                        std::to_string(countAt) + " needs at least 8000000 bytes");
}

TEST(BundleCorruption, BadNestedEnumValue) {
  // The input's sampler state follows its sampler and target indices; filter comes first.
  Bytes bad = writeBundle(smallBundle());
  SectionSpan pass = section(bad, "PASS");
  std::size_t filterAt = pass.offset + 4 + 8 + 4 + 4 + 4 + 4 + 8 + 4 + 4 + 8;
  ASSERT_EQ(loadU32(bad, filterAt), 1u);  // linear
  storeU32(bad, filterAt, 5);
  fixupChecksums(bad);
  EXPECT_ERROR(bad, "section PASS: passes[0] 'post': inputs[0]: state: field 'filter' at offset " +
                        std::to_string(filterAt) +
                        ": Filter value 5 is not one of 0 nearest, 1 linear");
}

TEST(BundleValidation, IndicesOutOfRange) {
  Bundle b = smallBundle();
  b.passes[0].program = 1;
  EXPECT_ERROR(writeBundle(b), "pass 0 'post': names program 1, the bundle has 1");
  b = smallBundle();
  b.passes[0].colorTargets.push_back({2, ColorClear::Keep});
  EXPECT_ERROR(writeBundle(b),
               "pass 0 'post': colour attachment 1 names target 2, the bundle has 2");
  b = smallBundle();
  b.passes[0].depthTarget = 2;
  EXPECT_ERROR(writeBundle(b), "pass 0 'post': depth target 2, the bundle has 2 (4294967295 for");
  b = smallBundle();
  b.passes[0].inputs[0].target = 9;
  EXPECT_ERROR(writeBundle(b), "pass 0 'post': input 0 names target 9, the bundle has 2");
  b = smallBundle();
  b.passes[0].inputs.push_back({4, 0, {}});
  EXPECT_ERROR(writeBundle(b), "pass 0 'post': input 1 names sampler 4, program 'post' has 1");
}

TEST(BundleValidation, Names) {
  Bundle b = smallBundle();
  b.targets.push_back(b.targets[0]);
  EXPECT_ERROR(writeBundle(b), "target 2 'ao': duplicate target name");
  b = smallBundle();
  b.targets[0].name = "";
  EXPECT_ERROR(writeBundle(b), "target 0 '': empty name");
  b = smallBundle();
  b.programs.push_back(b.programs[0]);
  EXPECT_ERROR(writeBundle(b), "program 1 'post': duplicate program name");
  b = smallBundle();
  b.passes.push_back(b.passes[0]);
  EXPECT_ERROR(writeBundle(b), "pass 1 'post': duplicate pass name");
  b = smallBundle();
  b.passes[0].name = "";
  EXPECT_ERROR(writeBundle(b), "pass 0 '': empty name");
}

// A hostile bundle's program could hold megabytes of GLSL that the driver compiles for minutes
// (the campaign: 200,000 float declarations, 4.4 MB, 89 s to link on llvmpipe).
TEST(BundleValidation, StageSourcesAreBounded) {
  Bundle b = smallBundle();
  b.programs[0].fragmentSource.resize(kMaxStageSourceBytes, ' ');
  const Bytes atLimit = writeBundle(b);
  EXPECT_TRUE(readBundle(atLimit).bundle.has_value()) << readBundle(atLimit).error;
  b.programs[0].fragmentSource += ' ';
  EXPECT_ERROR(writeBundle(b),
               "program 0 'post': fragment source is 262145 bytes, more than the "
               "262144 a stage may have");
  b = smallBundle();
  b.programs[0].vertexSource.assign(4u << 20, 'x');
  EXPECT_ERROR(writeBundle(b), "program 0 'post': vertex source is 4194304 bytes");
}

TEST(BundleValidation, OutputAndNoiseTargets) {
  Bundle b = smallBundle();
  b.targets[1].role = TargetRole::Rendered;
  EXPECT_ERROR(writeBundle(b), "no target has role output (exactly one must)");
  b = smallBundle();
  b.targets[0] = {"second", TargetFormat::Rgba8, TargetRole::Output, 1, 0};
  EXPECT_ERROR(writeBundle(b), "target 1 'output': a second target with role output");
  b = smallBundle();
  b.targets[1].sizeDivisor = 2;
  EXPECT_ERROR(writeBundle(b), "target 1 'output': the output must be rgba8 at sizeDivisor 1");
  b = smallBundle();
  b.targets[1].format = TargetFormat::Rgba16F;
  EXPECT_ERROR(writeBundle(b), "target 1 'output': the output must be rgba8");
  b = smallBundle();
  b.targets.push_back({"noise", TargetFormat::Rgba8, TargetRole::NoiseData, 1, 1});
  EXPECT_EQ(readBundle(writeBundle(b)).error, "");
  b.targets[2].fixedSize = 4;
  EXPECT_ERROR(writeBundle(b),
               "target 2 'noise': a noise target must be rgba8 with fixedSize 1 "
               "(noiseSize), not rgba8 with fixedSize 4");
  b = smallBundle();
  b.noiseSize = 2;
  EXPECT_ERROR(writeBundle(b), "noise texture has 4 bytes, noiseSize 2 needs 16");
}

TEST(BundleValidation, UniformMeaningArguments) {
  Bundle b = smallBundle();  // light slot 1 is movable and casts no shadow
  b.programs[0].uniforms[0].argument = 2;
  EXPECT_ERROR(writeBundle(b),
               "program 0 'post' uniform 0 'uTexel': texel-size of target 2, the bundle has 2");
  b = smallBundle();
  b.programs[0].uniforms[0] = {"uLight", "vec3", 0, UniformMeaning::LightPosition, 1};
  EXPECT_EQ(readBundle(writeBundle(b)).error, "");
  b.programs[0].uniforms[0].argument = 0;
  EXPECT_ERROR(writeBundle(b),
               "uniform 0 'uLight': light-position of light slot 0, which no "
               "movable light has");
  b.lights[0].movable = false;
  b.programs[0].uniforms[0] = {"uLight", "vec3", 0, UniformMeaning::LightColor, 1};
  EXPECT_ERROR(writeBundle(b), "light-color of light slot 1, which no movable light has");
  b = smallBundle();
  b.programs[0].uniforms[0] = {"uShadow", "mat4", 0, UniformMeaning::ShadowMatrix, 1};
  EXPECT_ERROR(writeBundle(b), "shadow-matrix of light slot 1, which no shadow-casting light has");
  b.lights[0].castsShadow = true;
  EXPECT_EQ(readBundle(writeBundle(b)).error, "");
  b.programs[0].uniforms[0] = {"uNearFar", "vec2", 0, UniformMeaning::NearFar, 3};
  EXPECT_ERROR(writeBundle(b), "'uNearFar': near-far takes no argument, has 3");
}

TEST(BundleValidation, EnumValuesInMemory) {
  Bundle b = smallBundle();
  b.passes[0].colorTargets[0].clear = static_cast<ColorClear>(7);
  EXPECT_EQ(validateBundle(b),
            "passes[0].colorTargets[0].clear: ColorClear value 7 is not one of 0 keep, "
            "1 background, 2 transparent");
  b = smallBundle();
  b.programs[0].uniforms[0].meaning = static_cast<UniformMeaning>(0);
  EXPECT_NE(validateBundle(b).find("programs[0].uniforms[0].meaning: UniformMeaning value 0"),
            std::string::npos);
}

TEST(BundleValidation, HullReachIsFiniteAndNotNegative) {
  Bundle b = smallBundle();
  b.camera.hullReach = -0.5f;
  EXPECT_ERROR(writeBundle(b), "camera.hullReach -0.500000 must be finite and at least 0");
  b.camera.hullReach = std::numeric_limits<float>::infinity();
  EXPECT_ERROR(writeBundle(b), "camera.hullReach inf must be finite and at least 0");
  b.camera.hullReach = std::numeric_limits<float>::quiet_NaN();
  EXPECT_ERROR(writeBundle(b), "must be finite and at least 0");
  b.camera.hullReach = 0.0f;
  EXPECT_EQ(validateBundle(b), "");
}

TEST(BundleValidation, ValuesLightsAndShadowPasses) {
  Bundle b = smallBundle();
  b.programs[0].values[0].data.pop_back();
  EXPECT_ERROR(writeBundle(b), "value 0 'uK': has 1 floats, arraySize 1 of its type needs 2");
  b = smallBundle();
  b.lights.push_back(b.lights[0]);
  EXPECT_ERROR(writeBundle(b), "light 1: slot 1 is used by an earlier light");
  b = smallBundle();
  b.passes[0].kind = PassKind::Shadow;
  b.passes[0].lightSlot = 1;  // light 1 casts no shadow
  EXPECT_ERROR(writeBundle(b),
               "pass 0 'post': shadow pass for light slot 1, which no shadow-casting light has");
  b = smallBundle();
  b.passes[0].lightSlot = -2;
  EXPECT_ERROR(writeBundle(b), "pass 0 'post': lightSlot -2 < -1");
  b = smallBundle();
  b.sourceName = "dir/a.json";
  EXPECT_ERROR(writeBundle(b), "without directories");
}

TEST(BundleSections, UnknownSectionIsSkippedButChecksummed) {
  const Bytes good = writeBundle(fullBundle());
  std::vector<RawSection> sections = splitSections(good);
  ASSERT_EQ(sections.size(), 7u);
  sections.insert(sections.begin() + 2, RawSection{{'X', 'T', 'R', 'A'}, {1, 2, 3}});
  Bytes extra = assemble(good, sections);
  ReadResult r = readBundle(extra);
  ASSERT_TRUE(r.bundle) << r.error;

  SectionSpan xtra = section(extra, "XTRA");
  extra[xtra.offset + 1] ^= 1;
  EXPECT_ERROR(extra, "section XTRA: CRC-32 mismatch");
}

TEST(BundleSections, OrderDoesNotMatter) {
  const Bytes good = writeBundle(fullBundle());
  std::vector<RawSection> sections = splitSections(good);
  std::reverse(sections.begin(), sections.end());
  ReadResult r = readBundle(assemble(good, sections));
  ASSERT_TRUE(r.bundle) << r.error;
}

TEST(BundleSections, MissingAndDuplicateSections) {
  const Bytes good = writeBundle(smallBundle());
  std::vector<RawSection> sections = splitSections(good);
  std::vector<RawSection> missing(sections.begin(), sections.end() - 1);
  EXPECT_ERROR(assemble(good, missing), "required section NOIS is missing");
  std::vector<RawSection> twice = sections;
  twice.push_back(sections[1]);
  EXPECT_ERROR(assemble(good, twice), "section CAMR appears twice");
}

TEST(BundleSections, TrailingBytesInsideASection) {
  const Bytes good = writeBundle(smallBundle());
  std::vector<RawSection> sections = splitSections(good);
  sections[1].payload.push_back(0);
  EXPECT_ERROR(assemble(good, sections), "section CAMR: 1 unexpected bytes after the last field");
}

TEST(BundleSections, ShortSectionPayload) {
  const Bytes good = writeBundle(smallBundle());
  std::vector<RawSection> sections = splitSections(good);
  sections[1].payload.resize(10);
  EXPECT_ERROR(assemble(good, sections),
               "section CAMR: camera: truncated: field 'background' needs 4 bytes");
}

TEST(BundleSections, HeaderAndMetaMustAgree) {
  const Bytes good = writeBundle(smallBundle());
  std::vector<RawSection> sections = splitSections(good);
  sections[0].payload[4] = 'J';  // "jcfc 1.0" -> "Jcfc 1.0" in META only
  EXPECT_ERROR(assemble(good, sections),
               "header compiler version 'jcfc 1.0' differs from section META's 'Jcfc 1.0'");
}

}  // namespace
