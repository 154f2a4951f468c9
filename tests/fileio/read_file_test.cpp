// Bounded reads of regular files only (jcf/fileio/read_file.h): no hang on a FIFO, no endless
// read of a device, no unbounded memory, a clear reason for each refusal.
#include "jcf/fileio/read_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace jcf::fileio {
namespace {

namespace fs = std::filesystem;

class ReadFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("jcf_read_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(ReadFile, ReadsARegularFileWhole) {
  std::string text(200000, 'x');
  text[199999] = 'y';
  std::string out;
  EXPECT_EQ(readFileLimited(write("a.json", text), 1 << 20, out), "");
  EXPECT_EQ(out, text);
}

TEST_F(ReadFile, TheLimitIsStatedAndHeld) {
  std::string out = "stale";
  std::string e = readFileLimited(write("big.json", std::string(1001, 'x')), 1000, out);
  EXPECT_NE(e.find("more than the 1000 allowed"), std::string::npos) << e;
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(readFileLimited(write("edge.json", std::string(1000, 'x')), 1000, out), "");
}

TEST_F(ReadFile, DevicesFifosAndDirectoriesAreRefusedAtOnce) {
  std::string out;
  EXPECT_NE(readFileLimited("/dev/zero", 1000, out).find("not a regular file"), std::string::npos);
  std::string fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening a FIFO with no writer must not block.
  EXPECT_NE(readFileLimited(fifo, 1000, out).find("not a regular file"), std::string::npos);
  EXPECT_NE(readFileLimited(dir_, 1000, out).find("is a directory"), std::string::npos);
  fs::create_symlink("/dev/zero", dir_ / "zero.glbin");
  EXPECT_NE(readFileLimited(dir_ / "zero.glbin", 1000, out).find("not a regular file"),
            std::string::npos);
}

TEST_F(ReadFile, AMissingFileSaysSo) {
  std::string out;
  std::string e = readFileLimited(dir_ / "missing.json", 1000, out);
  EXPECT_NE(e.find("No such file or directory"), std::string::npos) << e;
}

}  // namespace
}  // namespace jcf::fileio
