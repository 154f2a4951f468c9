// The one file writer (jcf/fileio): whole files or nothing, no predictable temporary, no input
// or device overwritten, concurrent writers never mixed.
#include "jcf/fileio/atomic_write.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace jcf::fileio {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicWrite : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("jcf_fileio_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

TEST_F(AtomicWrite, WritesAWholeFileAndLeavesNothingElse) {
  std::string out = dir_ / "a.bundle";
  ASSERT_EQ(writeFileAtomically(out, bytesOf("first, and longer")), "");
  ASSERT_EQ(writeFileAtomically(out, bytesOf("second")), "");
  EXPECT_EQ(contents(out), "second");  // no stale tail of the longer first version
  EXPECT_EQ(entries(), (std::vector<std::string>{"a.bundle"}));
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);  // like any file the user creates
}

// A private file replaced stays private (it came back 0644 before).
TEST_F(AtomicWrite, ReplacingAFileKeepsItsMode) {
  std::string out = dir_ / "private.md";
  ASSERT_EQ(writeFileAtomically(out, bytesOf("first")), "");
  ASSERT_EQ(::chmod(out.c_str(), 0600), 0);
  ASSERT_EQ(writeFileAtomically(out, bytesOf("second")), "");
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_EQ(contents(out), "second");
  ASSERT_EQ(::chmod(out.c_str(), 0640), 0);
  ASSERT_EQ(writeFileAtomically(out, bytesOf("third"), {}, Durability::Unflushed), "");
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST_F(AtomicWrite, ConcurrentWritersLeaveOneOfThemWhole) {
  std::string out = dir_ / "shared.bundle";
  constexpr int kWriters = 8, kRounds = 25;
  auto content = [](int writer) {
    return std::string(static_cast<std::size_t>(1000 + 3000 * writer),
                       static_cast<char>('a' + writer));
  };
  std::vector<pid_t> children;
  for (int w = 0; w < kWriters; ++w) {
    pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (int r = 0; r < kRounds; ++r)
        if (!writeFileAtomically(out, bytesOf(content(w))).empty()) ::_exit(1);
      ::_exit(0);
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  std::string final = contents(out);
  bool whole = false;
  for (int w = 0; w < kWriters; ++w) whole = whole || final == content(w);
  EXPECT_TRUE(whole) << final.size() << " bytes, not one writer's file";
  EXPECT_EQ(entries(), (std::vector<std::string>{"shared.bundle"}));
}

TEST_F(AtomicWrite, ALeftoverSymlinkAtTheOldTemporaryNameIsNotFollowed) {
  std::string victim = dir_ / "victim.txt";
  ASSERT_EQ(writeFileAtomically(victim, bytesOf("precious")), "");
  fs::create_symlink(victim, dir_ / "out.bundle.tmp");
  ASSERT_EQ(writeFileAtomically(dir_ / "out.bundle", bytesOf("bundle")), "");
  EXPECT_EQ(contents(victim), "precious");
  EXPECT_EQ(contents(dir_ / "out.bundle"), "bundle");
}

TEST_F(AtomicWrite, AnInputIsNeverTheOutput) {
  std::string config = dir_ / "a.json";
  ASSERT_EQ(writeFileAtomically(config, bytesOf("{}")), "");
  std::vector<std::string> inputs{config};
  fs::create_hard_link(config, dir_ / "hard.json");
  fs::create_symlink(config, dir_ / "soft.json");
  for (std::string out : {config, std::string(dir_ / "hard.json"), std::string(dir_ / "soft.json"),
                          std::string(dir_) + "/./a.json"}) {
    std::string e = writeFileAtomically(out, bytesOf("clobbered"), inputs);
    EXPECT_NE(e.find("is the input"), std::string::npos) << out << ": " << e;
  }
  EXPECT_EQ(contents(config), "{}");
}

TEST_F(AtomicWrite, DirectoriesDevicesAndFifosAreRefused) {
  EXPECT_NE(writeFileAtomically(dir_, bytesOf("x")).find("is a directory"), std::string::npos);
  EXPECT_NE(writeFileAtomically("/dev/null", bytesOf("x")).find("not a regular file"),
            std::string::npos);
  std::string fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(writeFileAtomically(fifo, bytesOf("x")).find("not a regular file"), std::string::npos);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));  // still the device
}

TEST_F(AtomicWrite, AMissingDirectoryIsAnErrorWithTheReason) {
  std::string out = dir_ / "no" / "such" / "a.bundle";
  std::string e = writeFileAtomically(out, bytesOf("x"));
  EXPECT_NE(e.find("No such file or directory"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

}  // namespace
}  // namespace jcf::fileio
