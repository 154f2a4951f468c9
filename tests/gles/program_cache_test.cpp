// The glProgramBinary cache against the real driver: a second build loads the stored binary and
// draws the same pixels; corrupt, truncated or foreign entries are refused and replaced, never
// trusted. Run a second time by ctest with MESA_SHADER_CACHE_DISABLE=true, where Mesa offers no
// binary format and the cache must fall back to compiling (JCF_EXPECT_NO_BINARY_FORMATS=1);
// that run leaves out the two tests that need stored binaries.
#include "jcf/gles/program_cache.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "gles_fixture.h"

namespace jcf::gles::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kFragment = R"(#version 300 es
precision mediump float;
uniform vec4 uTint;
out vec4 fragColor;
void main() { fragColor = uTint * vec4(1.0, 0.5, 0.25, 1.0); }
)";

class ProgramCacheTest : public GlesTest {
 protected:
  void SetUp() override {
    GlesTest::SetUp();
    dir_ =
        fs::temp_directory_path() /
        ("jcf-program-cache-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override {
    fs::remove_all(dir_);
    GlesTest::TearDown();
  }
  bool expectBinaries() const { return std::getenv("JCF_EXPECT_NO_BINARY_FORMATS") == nullptr; }

  // Draws with `program` (uTint = white) into a small framebuffer; returns the centre pixel.
  Rgba draw(GLuint program) {
    std::string error;
    auto fb = Framebuffer::create(8, 8, error);
    EXPECT_TRUE(fb) << error;
    if (!fb) return {};
    fb->bind();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glUseProgram(program);
    glUniform4f(glGetUniformLocation(program, "uTint"), 1, 1, 1, 1);
    drawFullScreen();
    EXPECT_EQ(checkGlError("draw"), "");
    return pixelAt(fb->readPixelsRgba8(), 8, 4, 4);
  }

  GLuint keep(const ProgramBuild& b) {
    EXPECT_TRUE(b.ok) << b.log;
    if (b.ok) programs_.push_back(b.program);
    return b.program;
  }

  fs::path dir_;
};

TEST_F(ProgramCacheTest, SecondBuildLoadsTheBinaryAndDrawsTheSame) {
  ProgramBinaryCache first(dir_.string());
  ASSERT_EQ(first.driverOffersBinaries(), expectBinaries());
  const Rgba compiled = draw(keep(first.build(kFullScreenVertex, kFragment)));
  EXPECT_EQ(compiled.r, 255);
  EXPECT_NEAR(compiled.g, 128, 1);
  EXPECT_NEAR(compiled.b, 64, 1);
  EXPECT_EQ(first.stats().compiled, 1);
  EXPECT_EQ(first.stats().loaded, 0);
  EXPECT_EQ(first.stats().stored, expectBinaries() ? 1 : 0) << first.stats().lastWriteError;
  EXPECT_EQ(fs::exists(first.entryPath(kFullScreenVertex, kFragment)), expectBinaries());

  ProgramBinaryCache second(dir_.string());  // as the next start of the app would
  const GLuint loaded = keep(second.build(kFullScreenVertex, kFragment));
  EXPECT_EQ(second.stats().loaded, expectBinaries() ? 1 : 0);
  EXPECT_EQ(second.stats().compiled, expectBinaries() ? 0 : 1);
  const Rgba fromCache = draw(loaded);
  EXPECT_EQ(fromCache.r, compiled.r);
  EXPECT_EQ(fromCache.g, compiled.g);
  EXPECT_EQ(fromCache.b, compiled.b);
  // Uniform locations are queried on the loaded program like on a compiled one.
  EXPECT_GE(glGetUniformLocation(loaded, "uTint"), 0);
}

TEST_F(ProgramCacheTest, OtherSourcesGetTheirOwnEntry) {
  ProgramBinaryCache cache(dir_.string());
  const std::string other = std::string(kFragment) + "// another variant\n";
  EXPECT_NE(cache.entryPath(kFullScreenVertex, kFragment),
            cache.entryPath(kFullScreenVertex, other));
  keep(cache.build(kFullScreenVertex, kFragment));
  keep(cache.build(kFullScreenVertex, other));
  EXPECT_EQ(cache.stats().compiled, 2);
  EXPECT_EQ(cache.stats().loaded, 0);
}

// Each damage is written over a good entry; the next start must refuse it, compile, draw the
// right colour, and store a good entry again.
TEST_F(ProgramCacheTest, DamagedEntriesAreRefusedAndReplaced) {
  // Needs binaries: the run without them (MESA_SHADER_CACHE_DISABLE) filters this test out.
  ASSERT_TRUE(ProgramBinaryCache(dir_.string()).driverOffersBinaries());
  const std::string path =
      ProgramBinaryCache(dir_.string()).entryPath(kFullScreenVertex, kFragment);
  {
    ProgramBinaryCache seed(dir_.string());
    keep(seed.build(kFullScreenVertex, kFragment));
  }
  std::ifstream in(path, std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(good.size(), 64u);
  struct Damage {
    const char* what;
    std::string bytes;
  };
  std::string flippedBinary = good, foreignMagic = good, wrongKey = good, wrongFormat = good;
  flippedBinary[good.size() / 2] = static_cast<char>(flippedBinary[good.size() / 2] ^ 0x5a);
  foreignMagic[0] = 'X';
  wrongKey[9] = static_cast<char>(wrongKey[9] ^ 1);
  wrongFormat[16] = static_cast<char>(wrongFormat[16] ^ 0x7f);
  const Damage damages[] = {{"empty", ""},
                            {"truncated header", good.substr(0, 10)},
                            {"truncated binary", good.substr(0, good.size() - 7)},
                            {"flipped binary byte", flippedBinary},
                            {"foreign magic", foreignMagic},
                            {"key of other sources", wrongKey},
                            {"unknown binary format", wrongFormat}};
  for (const Damage& d : damages) {
    SCOPED_TRACE(d.what);
    std::ofstream(path, std::ios::binary | std::ios::trunc) << d.bytes;
    ProgramBinaryCache cache(dir_.string());
    const ProgramBuild b = cache.build(kFullScreenVertex, kFragment);
    ASSERT_TRUE(b.ok) << b.log;
    programs_.push_back(b.program);
    const Rgba pixel = draw(b.program);
    EXPECT_EQ(pixel.r, 255);
    EXPECT_NEAR(pixel.g, 128, 1);
    // A flipped byte inside the driver's blob may pass the driver's own checks only if it
    // still draws correctly (checked above); everything else must be refused.
    if (std::string(d.what) != "flipped binary byte") {
      EXPECT_EQ(cache.stats().refused, 1);
      EXPECT_EQ(cache.stats().compiled, 1);
    }
    EXPECT_EQ(checkGlError(d.what), "");
    ProgramBinaryCache next(dir_.string());
    keep(next.build(kFullScreenVertex, kFragment));
    EXPECT_EQ(next.stats().loaded, 1) << "a good entry was stored again";
  }
}

// An entry that is not a regular file is a miss: no exception (a directory), no hang (a FIFO),
// no endless read (a symlink to /dev/zero). The program is compiled and drawn; a regular entry
// cannot replace such a path, which the stats say.
TEST_F(ProgramCacheTest, EntriesThatAreNotFilesAreMisses) {
  ASSERT_TRUE(ProgramBinaryCache(dir_.string()).driverOffersBinaries());
  const std::string path =
      ProgramBinaryCache(dir_.string()).entryPath(kFullScreenVertex, kFragment);
  fs::create_directories(dir_);
  for (const char* what : {"directory", "fifo", "symlink to /dev/zero"}) {
    SCOPED_TRACE(what);
    fs::remove_all(path);
    if (std::string(what) == "directory")
      fs::create_directories(path);
    else if (std::string(what) == "fifo")
      ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
    else
      fs::create_symlink("/dev/zero", path);
    ProgramBinaryCache cache(dir_.string());
    const ProgramBuild b = cache.build(kFullScreenVertex, kFragment);
    ASSERT_TRUE(b.ok) << b.log;
    programs_.push_back(b.program);
    EXPECT_EQ(draw(b.program).r, 255);
    EXPECT_EQ(cache.stats().loaded, 0);
    EXPECT_EQ(cache.stats().compiled, 1);
    EXPECT_EQ(cache.stats().stored, 0);
    EXPECT_NE(cache.stats().lastWriteError.find(path), std::string::npos)
        << cache.stats().lastWriteError;
  }
  fs::remove_all(path);
}

TEST_F(ProgramCacheTest, SourceErrorsAreReportedNotCached) {
  ProgramBinaryCache cache(dir_.string());
  const ProgramBuild b = cache.build(kFullScreenVertex, "#version 300 es\nvoid main() { x; }\n");
  EXPECT_FALSE(b.ok);
  EXPECT_NE(b.log.find("fragment shader: "), std::string::npos) << b.log;
  EXPECT_EQ(cache.stats().stored, 0);
}

TEST_F(ProgramCacheTest, UnwritableDirectoryStillBuilds) {
  // Needs binaries (nothing is written without them): filtered out of the run without.
  ASSERT_TRUE(ProgramBinaryCache(dir_.string()).driverOffersBinaries());
  fs::create_directories(dir_.parent_path());
  std::ofstream(dir_.string()) << "a file where the directory should be";
  ProgramBinaryCache cache((dir_ / "sub").string());
  keep(cache.build(kFullScreenVertex, kFragment));
  EXPECT_EQ(cache.stats().stored, 0);
  EXPECT_NE(cache.stats().lastWriteError, "");
  fs::remove(dir_);
}

}  // namespace
}  // namespace jcf::gles::test
