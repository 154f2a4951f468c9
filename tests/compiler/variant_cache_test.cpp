// The disk variant cache: entries that survive only whole, corruption detected and rebuilt,
// concurrent writers, eviction, and programs read back equal to the ones compiled.
#include "cache/variant_cache.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "compile_test_support.h"
#include "jcf/bundle/compare.h"
#include "jcf/validate.h"
#include "variants/program_builder.h"
#include "variants/stored_variants.h"

namespace jcf::testing {
namespace {

namespace fs = std::filesystem;

class ScratchDir {
 public:
  ScratchDir() {
    path = fs::temp_directory_path() /
           ("jcf_cache_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
  }
  ~ScratchDir() { fs::remove_all(path); }
  fs::path path;
};

std::vector<std::uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

std::vector<fs::path> entriesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  return out;
}

TEST(VariantCacheEntry, RoundTripsAndRefusesEveryDamage) {
  const auto payload = bytes("payload bytes");
  const auto entry = cache::encodeEntry("key", payload);
  std::string problem;
  ASSERT_EQ(cache::decodeEntry(entry, "key", problem), payload) << problem;
  EXPECT_FALSE(cache::decodeEntry(entry, "other key", problem));
  // Every single flipped byte and every truncation is detected.
  for (std::size_t i = 0; i < entry.size(); ++i) {
    auto damaged = entry;
    damaged[i] ^= 0x40;
    EXPECT_FALSE(cache::decodeEntry(damaged, "key", problem)) << "byte " << i;
    EXPECT_FALSE(cache::decodeEntry(std::span(entry).first(i), "key", problem)) << "length " << i;
  }
}

TEST(VariantCache, StoresLoadsAndCountsMisses) {
  ScratchDir dir;
  cache::VariantCache c(dir.path, "compiler A");
  EXPECT_FALSE(c.load("k"));
  c.store("k", bytes("v"));
  EXPECT_EQ(c.load("k"), bytes("v"));
  cache::VariantCache otherCompiler(dir.path, "compiler B");
  EXPECT_FALSE(otherCompiler.load("k")) << "another compiler's entries are never read";
  const cache::CacheStats s = c.stats();
  EXPECT_EQ(s.hits, 1u);
  EXPECT_EQ(s.misses, 1u);
  EXPECT_EQ(s.stored, 1u);
  EXPECT_TRUE(c.warnings().empty());
}

TEST(VariantCache, CorruptEntryIsReportedAndReplaced) {
  ScratchDir dir;
  cache::VariantCache c(dir.path, "compiler");
  c.store("k", bytes("a value long enough to be torn"));
  const auto files = entriesIn(dir.path);
  ASSERT_EQ(files.size(), 1u);
  fs::resize_file(files[0], fs::file_size(files[0]) - 5);  // a torn write
  EXPECT_FALSE(c.load("k"));
  EXPECT_EQ(c.stats().corrupt, 1u);
  ASSERT_EQ(c.warnings().size(), 1u);
  EXPECT_NE(c.warnings()[0].find("corrupt"), std::string::npos) << c.warnings()[0];
  c.store("k", bytes("rebuilt"));
  EXPECT_EQ(c.load("k"), bytes("rebuilt"));
}

TEST(VariantCache, ConcurrentWritersLeaveOneWholeEntry) {
  ScratchDir dir;
  const std::vector<std::uint8_t> payload(200000, 0x5a);
  std::vector<std::thread> threads;
  std::atomic<int> torn{0};
  for (int t = 0; t < 8; ++t)
    threads.emplace_back([&] {
      cache::VariantCache c(dir.path, "compiler");
      for (int i = 0; i < 20; ++i) {
        c.store("k", payload);
        if (auto got = c.load("k"); got && *got != payload) ++torn;
      }
      if (c.stats().corrupt != 0) ++torn;
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(entriesIn(dir.path).size(), 1u) << "no temporary is left behind";
}

TEST(VariantCache, EvictsLeastRecentlyUsedBeyondItsLimit) {
  ScratchDir dir;
  const std::vector<std::uint8_t> payload(100000, 1);
  cache::VariantCache c(dir.path, "compiler", 1000000);  // room for about 10
  // Distinct, ordered use times an hour ago, whatever the file system's time resolution.
  const auto anHourAgo = fs::file_time_type::clock::now() - std::chrono::hours(1);
  std::set<fs::path> seen;
  for (int i = 0; i < 15; ++i) {
    c.store("entry " + std::to_string(i), payload);
    for (const auto& f : entriesIn(dir.path))
      if (seen.insert(f).second) fs::last_write_time(f, anHourAgo + std::chrono::seconds(i));
  }
  ASSERT_EQ(seen.size(), 15u);
  ASSERT_TRUE(c.load("entry 0"));  // used now: the most recent
  c.evictIfOverLimit();
  std::uintmax_t total = 0;
  for (const auto& f : entriesIn(dir.path)) total += fs::file_size(f);
  EXPECT_LE(total, 750000u);
  EXPECT_GE(c.stats().evicted, 5u);
  EXPECT_TRUE(c.load("entry 0")) << "the entry used last survives";
  EXPECT_TRUE(c.load("entry 14")) << "the entry written last survives";
  EXPECT_FALSE(c.load("entry 1")) << "the least recently used entry goes first";
}

TEST(VariantCache, UnwritableDirectoryOnlyWarnsOnce) {
  ScratchDir dir;
  fs::create_directories(dir.path.parent_path());
  std::ofstream(dir.path) << "a file where the cache directory should be";
  cache::VariantCache c(dir.path, "compiler");
  c.store("a", bytes("1"));
  c.store("b", bytes("2"));
  EXPECT_FALSE(c.load("a"));
  ASSERT_EQ(c.warnings().size(), 1u);
  EXPECT_NE(c.warnings()[0].find("--no-cache"), std::string::npos);
  fs::remove(dir.path);
}

// A whole config built through the disk cache by a second builder (a second jcfc run) is the
// same bundle, program for program, as one compiled without any cache.
TEST(VariantCache, ProgramsReadBackEqualTheCompiledOnes) {
  ScratchDir dir;
  LoadResult loaded = loadConfigFile(configPath("advertisement"));
  ASSERT_TRUE(loaded.config);
  pipeline::CompileOutput plain = compilePaperConfig("advertisement");
  for (int run = 0; run < 2; ++run) {
    cache::VariantCache c(dir.path, "compiler");
    variants::ProgramBuilder builder(&c);
    pipeline::CompileOutput cached =
        pipeline::compileConfig(*loaded.config, "", "advertisement.json", builder);
    ASSERT_TRUE(cached.ok());
    cached.bundle.sourceHash = plain.bundle.sourceHash;
    cached.bundle.sourceName = plain.bundle.sourceName;
    EXPECT_EQ(bundle::firstDifference(plain.bundle, cached.bundle), std::nullopt) << "run " << run;
    for (const auto& [name, fromCache] : cached.programsFromCache)
      EXPECT_EQ(fromCache, run == 1) << name << " in run " << run;
    ASSERT_EQ(plain.programs.size(), cached.programs.size());
    for (std::size_t i = 0; i < plain.programs.size(); ++i) {
      EXPECT_EQ(plain.programs[i].vertexSpirv, cached.programs[i].vertexSpirv);
      EXPECT_EQ(plain.programs[i].fragmentSpirv, cached.programs[i].fragmentSpirv);
    }
  }
}

TEST(StoredVariants, KeysSpellOutEveryInput) {
  const spirv::Defines defines{{"KERNEL", "1.0"}};
  const std::string a = variants::programKey("a.vert", "b.frag", defines, {{"uSteps", 3}});
  EXPECT_NE(a, variants::programKey("a.vert", "b.frag", defines, {{"uSteps", 4}}));
  EXPECT_NE(a, variants::programKey("a.vert", "b.frag", {}, {{"uSteps", 3}}));
  EXPECT_NE(a, variants::programKey("a.vert", "c.frag", defines, {{"uSteps", 3}}));
  // Floats by bit pattern: -0 and 0, or two values that print alike, are different keys.
  EXPECT_NE(variants::programKey("a", "b", {}, {{"f", 0.0f}}),
            variants::programKey("a", "b", {}, {{"f", -0.0f}}));
  EXPECT_NE(variants::programKey("a", "b", {}, {{"f", 1.0f}}),
            variants::programKey("a", "b", {}, {{"f", std::nextafter(1.0f, 2.0f)}}));
  EXPECT_NE(variants::programKey("a", "b", {}, {{"f", 1}}),
            variants::programKey("a", "b", {}, {{"f", 1u}}));
}

TEST(StoredVariants, DamagedPayloadsAreRefused) {
  variants::BuiltProgram built;
  built.program.vertexSource = "#version 300 es\nvoid main() {}\n";
  built.program.uniforms.push_back({"uFrame", "vec4", 0, {}, 0});
  built.vertexSpirv = {0x07230203, 1, 2};
  built.fragmentSpirv = {0x07230203, 3};
  const auto payload = variants::encodeBuiltProgram(built);
  auto back = variants::decodeBuiltProgram(payload);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->program.vertexSource, built.program.vertexSource);
  EXPECT_EQ(back->fragmentSpirv, built.fragmentSpirv);
  for (std::size_t n = 0; n < payload.size(); ++n)
    EXPECT_FALSE(variants::decodeBuiltProgram(std::span(payload).first(n))) << n;
}

}  // namespace
}  // namespace jcf::testing
