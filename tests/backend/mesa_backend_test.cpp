// The Mesa backend with stand-in bifrost_compiler scripts (real processes, every CI machine):
// what it is given, figures read back, memoized by content, each way the tool can fail; and
// where the tool and its Mesa version are found.
#include "backend/mesa_backend.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "backend/source_digest.h"
#include "backend/tool_location.h"

namespace jcf::backend {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string readAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class MesaBackendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/jcf-backend-test-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // An executable script standing in for bifrost_compiler.
  std::string tool(const std::string& name, const std::string& body) {
    fs::path path = dir_ / name;
    std::ofstream(path) << "#!/bin/sh\n" << body;
    fs::permissions(path, fs::perms::owner_all);
    return path.string();
  }
  std::string statsTool() {
    const std::string stats =
        readAll(fs::path(JCF_BACKEND_TEST_DATA) / "shaderdb-future-atom-G57.txt");
    std::ofstream(dir_ / "stats.txt") << stats;
    // Records its arguments, environment, directory and inputs, then prints real statistics.
    return tool("bifrost_compiler",
                "echo \"$@\" > " + (dir_ / "args").string() + "\necho \"$BIFROST_MESA_DEBUG\" > " +
                    (dir_ / "env").string() + "\npwd > " + (dir_ / "cwd").string() +
                    "\ncat \"$3\" > " + (dir_ / "vert").string() + "\ncat \"$4\" > " +
                    (dir_ / "frag").string() + "\necho run >> " + (dir_ / "runs").string() +
                    "\necho shader_0.bin > shader_0.bin\ncat " + (dir_ / "stats.txt").string() +
                    " >&2\n");
  }
  fs::path dir_;
};

TEST_F(MesaBackendTest, CompilesInAPrivateDirectoryAndReadsTheFigures) {
  MesaBackend mesa(statsTool(), "Mali-G57");
  MesaProgramResult r = mesa.compile("VERTEX SOURCE\n", "FRAGMENT SOURCE\n");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(readAll(dir_ / "args"), "--gpu=Mali-G57 compile program.vert program.frag\n");
  EXPECT_EQ(readAll(dir_ / "env"), "shaderdb\n");
  EXPECT_EQ(readAll(dir_ / "vert"), "VERTEX SOURCE\n");
  EXPECT_EQ(readAll(dir_ / "frag"), "FRAGMENT SOURCE\n");
  std::string cwd = readAll(dir_ / "cwd");
  cwd.pop_back();
  EXPECT_NE(cwd.find("jcfc-mesa-"), std::string::npos) << cwd;
  EXPECT_FALSE(fs::exists(cwd)) << "the temporary directory is removed, with its shader_0.bin";
  ASSERT_EQ(r.stages.size(), 3u);
  ASSERT_NE(r.fragment(), nullptr);
  EXPECT_DOUBLE_EQ(r.fragment()->cycles, 1.640625);
  ASSERT_EQ(r.vertex().size(), 2u);
  EXPECT_EQ(r.vertex()[0]->stage, "MESA_SHADER_POSITION");
  EXPECT_EQ(r.vertex()[1]->stage, "MESA_SHADER_VARYING");
}

TEST_F(MesaBackendTest, MemoizedBySourceContent) {
  MesaBackend mesa(statsTool(), "G57");
  EXPECT_TRUE(mesa.compile("a", "b").ok());
  EXPECT_TRUE(mesa.compile("a", "b").ok());
  EXPECT_EQ(readAll(dir_ / "runs"), "run\n");
  EXPECT_TRUE(mesa.compile("a", "c").ok());
  EXPECT_EQ(readAll(dir_ / "runs"), "run\nrun\n");
}

TEST_F(MesaBackendTest, ACompileErrorCarriesTheInfoLog) {
  MesaBackend mesa(tool("bifrost_compiler",
                        "echo 'error: 0:4(24): undeclared variable foo'\necho 'Unknown GPU' >&2\n"
                        "exit 1\n"),
                   "G57");
  MesaProgramResult r = mesa.compile("v", "f");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error, "exit status 1: error: 0:4(24): undeclared variable foo / Unknown GPU");
}

TEST_F(MesaBackendTest, ACrashIsAFailureThatSaysSo) {
  MesaBackend mesa(tool("bifrost_compiler", "kill -SEGV $$\n"), "G57");
  EXPECT_EQ(mesa.compile("v", "f").error,
            "crashed, killed by signal 11 (SIGSEGV: Segmentation fault)");
}

TEST_F(MesaBackendTest, AHangingToolIsKilledAtTheTimeout) {
  MesaBackend mesa(tool("bifrost_compiler", "sleep 60\n"), "G57", 500ms);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(mesa.compile("v", "f").error, "timed out after 500 ms (killed)");
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
}

TEST_F(MesaBackendTest, StatisticsItCannotReadOrDoesNotPrint) {
  MesaBackend garbled(
      tool("garbled", "echo 'SHADER-DB: MESA_SHADER_FRAGMENT shader: 3 inst, x cycles' >&2\n"),
      "G57");
  EXPECT_NE(garbled.compile("v", "f").error.find("cannot read its statistics: line 1: 'x' is not"),
            std::string::npos);
  MesaBackend silent(tool("silent", "echo hello\n"), "G57");
  EXPECT_EQ(silent.compile("v", "f").error, "it printed no SHADER-DB statistics: hello");
  MesaBackend fragmentOnly(
      tool("fragment-only",
           "grep FRAGMENT " +
               (fs::path(JCF_BACKEND_TEST_DATA) / "shaderdb-future-atom-G57.txt").string() +
               " >&2\n"),
      "G57");
  EXPECT_EQ(fragmentOnly.compile("v", "f").error, "its statistics lack the vertex stage");
}

TEST(SourceDigest, IsTheSha256OfBothStagesWithANulBetween) {
  // printf 'a\0b' | sha256sum
  EXPECT_EQ(sourceDigest("a", "b"),
            "59b271ae1bbcb1d31d41929817f4b16fb439eb4f31520b5ad1d5ce98920a7138");
}

TEST(SourceDigest, SpirvCrossTemporariesAreNumberedByAppearance) {
  const std::string a = "float _12 = x; mediump float mp_copy_12 = _12; y = _40 * _12;";
  const std::string b = "float _7 = x; mediump float mp_copy_7 = _7; y = _9 * _7;";
  EXPECT_EQ(sourceDigest("v", a), sourceDigest("v", b));
  // Another order of the same ids is other code, and names are not ids.
  EXPECT_NE(sourceDigest("v", a), sourceDigest("v", "float _12 = x; y = _12 * _40;"));
  EXPECT_NE(sourceDigest("v", "x_12 = 1;"), sourceDigest("v", "x_13 = 1;"));
  EXPECT_NE(sourceDigest("v", "uLight0Position;"), sourceDigest("v", "uLight1Position;"));
  // The two stages are numbered each on its own.
  EXPECT_EQ(sourceDigest("_5 = 1;", "_5 = 2;"), sourceDigest("_8 = 1;", "_9 = 2;"));
}

TEST_F(MesaBackendTest, FindsTheToolWhereItIsLookedFor) {
  EXPECT_FALSE(locateBifrostCompiler((dir_ / "missing").string()).found());
  EXPECT_EQ(locateBifrostCompiler((dir_ / "missing").string()).looked,
            std::vector<std::string>{(dir_ / "missing").string()});
  fs::create_directories(dir_ / "mesa" / "bin");
  fs::path placed = dir_ / "mesa" / "bin" / "bifrost_compiler";
  std::ofstream(placed) << "#!/bin/sh\n";
  fs::permissions(placed, fs::perms::owner_all);
  ::setenv("JCF_MESA_DIR", (dir_ / "mesa").c_str(), 1);
  ToolLocation found = locateBifrostCompiler("");
  ::unsetenv("JCF_MESA_DIR");
  EXPECT_EQ(found.path, placed.string());
  // Not executable: not found, and the places looked at are listed.
  fs::permissions(placed, fs::perms::owner_read | fs::perms::owner_write);
  ::setenv("JCF_MESA_DIR", (dir_ / "mesa").c_str(), 1);
  const std::string home = std::getenv("HOME") ? std::getenv("HOME") : "";
  ::setenv("HOME", (dir_ / "home").c_str(), 1);
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (dir_ / "empty").c_str(), 1);
  ToolLocation none = locateBifrostCompiler("");
  ::setenv("PATH", path.c_str(), 1);
  ::setenv("HOME", home.c_str(), 1);
  ::unsetenv("JCF_MESA_DIR");
  EXPECT_FALSE(none.found());
  ASSERT_GE(none.looked.size(), 3u);
  EXPECT_EQ(none.looked.front(), placed.string());
  EXPECT_EQ(none.looked.back(), (dir_ / "empty" / "bifrost_compiler").string());
}

TEST_F(MesaBackendTest, TheMesaVersionComesFromTheSourceTreeOfTheBuild) {
  // scripts/build-mesa-compilers' layout: DIR/bin/bifrost_compiler -> DIR/build/src/panfrost/,
  // the meson build directory records DIR/src, which holds VERSION.
  fs::create_directories(dir_ / "build" / "src" / "panfrost");
  fs::create_directories(dir_ / "build" / "meson-info");
  fs::create_directories(dir_ / "src");
  fs::create_directories(dir_ / "bin");
  std::ofstream(dir_ / "build" / "meson-info" / "meson-info.json")
      << R"({"directories": {"source": ")" << (dir_ / "src").string() << R"(", "build": "x"}})";
  std::ofstream(dir_ / "src" / "VERSION") << "22.3.6\n";
  fs::path built = dir_ / "build" / "src" / "panfrost" / "bifrost_compiler";
  std::ofstream(built) << "#!/bin/sh\n";
  fs::create_symlink(built, dir_ / "bin" / "bifrost_compiler");
  EXPECT_EQ(mesaVersionOf((dir_ / "bin" / "bifrost_compiler").string()), "22.3.6");
  // Without the build's record: a VERSION beside a meson.build above the tool.
  fs::remove_all(dir_ / "build" / "meson-info");
  EXPECT_EQ(mesaVersionOf(built.string()), "unknown");
  std::ofstream(dir_ / "src" / "meson.build") << "project('mesa')\n";
  EXPECT_EQ(mesaVersionOf(built.string()), "22.3.6");
  EXPECT_EQ(mesaVersionOf((dir_ / "nothing").string()), "unknown");
}

}  // namespace
}  // namespace jcf::backend
