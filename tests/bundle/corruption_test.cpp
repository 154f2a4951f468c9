// Damaged and hostile inputs: every one is an error with a specific message, never a crash.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "jcf/bundle/codec.h"
#include "jcf/bundle/format.h"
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

TEST(BundleCorruption, WrongVersion) {
  Bytes bad = writeBundle(smallBundle());
  storeU32(bad, format::kHeaderFormatVersion, 2);
  EXPECT_ERROR(bad, "unsupported format version 2; this runtime reads version 1");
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
  EXPECT_ERROR(bad, "section TRGT: target 0: 'ao': field 'format' at offset " +
                        std::to_string(formatAt) +
                        ": TargetFormat value 99 is out of range [1, 4]");
}

TEST(BundleCorruption, BoolByteOfTwo) {
  Bytes bad = writeBundle(smallBundle());
  SectionSpan camr = section(bad, "CAMR");
  bad[camr.offset] = 2;  // orthographic
  fixupChecksums(bad);
  EXPECT_ERROR(bad, "section CAMR: bool field 'orthographic' at offset " +
                        std::to_string(camr.offset) + " is 2 (must be 0 or 1)");
}

TEST(BundleCorruption, PassNamesMissingProgram) {
  Bundle b = smallBundle();
  b.passes[0].program = "x";
  EXPECT_ERROR(writeBundle(b), "pass 0 'post' names unknown program 'x'");
}

TEST(BundleCorruption, PassNamesMissingTargets) {
  Bundle b = smallBundle();
  b.passes[0].colorTargets = {"output", "nope"};
  EXPECT_ERROR(writeBundle(b), "pass 0 'post' names unknown color target 'nope'");
  b = smallBundle();
  b.passes[0].depthTarget = "deep";
  EXPECT_ERROR(writeBundle(b), "pass 0 'post' names unknown depth target 'deep'");
  b = smallBundle();
  b.passes[0].inputs[0].target = "output";
  EXPECT_ERROR(writeBundle(b), "pass 0 'post' reads unknown target 'output' (the output cannot");
  b = smallBundle();
  b.passes[0].inputs[0].sampler = "uOther";
  EXPECT_ERROR(writeBundle(b), "binds 'ao' to sampler 'uOther', which program 'post' does not");
}

TEST(BundleCorruption, SemanticErrors) {
  Bundle b = smallBundle();
  b.targets.push_back(b.targets[0]);
  EXPECT_ERROR(writeBundle(b), "target 1 'ao': duplicate target name");
  b = smallBundle();
  b.targets[0].name = "output";
  EXPECT_ERROR(writeBundle(b), "'output' is reserved");
  b = smallBundle();
  b.programs[0].values[0].data.pop_back();
  EXPECT_ERROR(writeBundle(b), "value 0 'uK': has 1 floats, arraySize 1 of its type needs 2");
  b = smallBundle();
  b.noiseSize = 2;
  EXPECT_ERROR(writeBundle(b), "noise texture has 4 bytes, noiseSize 2 needs 16");
  b = smallBundle();
  b.passes[0].kind = PassKind::Shadow;
  b.passes[0].lightSlot = 1;  // light 1 casts no shadow
  EXPECT_ERROR(writeBundle(b), "shadow pass for light slot 1, which no shadow-casting light has");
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
               "section CAMR: truncated: field 'background' needs 4 bytes");
}

TEST(BundleSections, HeaderAndMetaMustAgree) {
  const Bytes good = writeBundle(smallBundle());
  std::vector<RawSection> sections = splitSections(good);
  sections[0].payload[4] = 'J';  // "jcfc 1.0" -> "Jcfc 1.0" in META only
  EXPECT_ERROR(assemble(good, sections),
               "header compiler version 'jcfc 1.0' differs from section META's 'Jcfc 1.0'");
}

}  // namespace
