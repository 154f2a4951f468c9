// Golden tests: every bad input in tests/jcf/bad/ gets exactly the diagnostics in its
// .expected file (file:line:column, pointer, message and fix). Regenerate after an intended
// change with JCF_UPDATE_GOLDEN=1 and review the diff.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "jcf/validate.h"

namespace jcf {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> badInputs() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(JCF_GOLDEN_DIR))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Golden, EveryBadInputGetsItsExpectedDiagnostics) {
  const bool update = std::getenv("JCF_UPDATE_GOLDEN") != nullptr;
  auto files = badInputs();
  ASSERT_GE(files.size(), 15u);
  for (const auto& input : files) {
    LoadResult r = loadConfigText(readFile(input), input.filename().string());
    std::string actual = formatText(r.diagnostics);
    fs::path expectedPath = fs::path(input).replace_extension(".expected");
    if (update) {
      std::ofstream(expectedPath, std::ios::binary) << actual;
      continue;
    }
    ASSERT_TRUE(fs::exists(expectedPath)) << "missing " << expectedPath;
    EXPECT_EQ(actual, readFile(expectedPath)) << input;
    EXPECT_FALSE(r.config.has_value()) << input << " should be invalid";
    EXPECT_TRUE(r.diagnostics.hasErrors()) << input;
  }
}

}  // namespace
}  // namespace jcf
