#include "post_test_util.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "jcf/spirv/check_essl.hpp"
#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/emit.hpp"
#include "jcf/spirv/interface.hpp"
#include "jcf/spirv/specialize.hpp"

namespace jcf::post::test {

using namespace jcf::spirv;

std::string readShader(std::string_view fileName) {
  const std::string path = std::string(JCF_POST_SHADER_DIR) + "/" + std::string(fileName);
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t countOccurrences(std::string_view text, std::string_view needle) {
  size_t n = 0;
  for (size_t pos = text.find(needle); pos != std::string_view::npos;
       pos = text.find(needle, pos + needle.size())) {
    ++n;
  }
  return n;
}

bool contains(std::string_view text, std::string_view needle) {
  return text.find(needle) != std::string_view::npos;
}

std::string linesWith(std::string_view essl, std::string_view needle) {
  std::istringstream lines{std::string(essl)};
  std::string out;
  for (std::string line; std::getline(lines, line);) {
    if (contains(line, needle)) out += line + "\n";
  }
  return out;
}

Variant buildVariant(std::string_view fragmentFile, const Defines& defines,
                     const std::map<uint32_t, SpecValue>& spec) {
  Variant v;
  const SpirvResult fs =
      compileToSpirv(Stage::Fragment, readShader(fragmentFile), fragmentFile, defines);
  if (!fs.ok()) {
    ADD_FAILURE() << fragmentFile << ": " << formatDiagnostics(fs.diagnostics);
    return v;
  }
  const SpirvResult fsSpec = specialize(fs.value, spec);
  if (!fsSpec.ok()) {
    ADD_FAILURE() << fragmentFile << " specialize: " << formatDiagnostics(fsSpec.diagnostics);
    return v;
  }
  const SpirvResult vs =
      compileToSpirv(Stage::Vertex, readShader("fullscreen.vert"), "fullscreen.vert");
  if (!vs.ok()) {
    ADD_FAILURE() << "fullscreen.vert: " << formatDiagnostics(vs.diagnostics);
    return v;
  }
  const SpirvResult vsSpec = specialize(vs.value, {});
  EXPECT_TRUE(vsSpec.ok()) << formatDiagnostics(vsSpec.diagnostics);
  const SpirvResult vsPruned = removeUnusedVertexOutputs(vsSpec.value, fsSpec.value);
  if (!vsPruned.ok()) {
    ADD_FAILURE() << "removeUnusedVertexOutputs: " << formatDiagnostics(vsPruned.diagnostics);
    return v;
  }
  const std::vector<Diagnostic> iface = checkStageInterfaces(vsPruned.value, fsSpec.value);
  EXPECT_TRUE(iface.empty()) << formatDiagnostics(iface);
  v.fragmentWords = fsSpec.value;
  v.vertexWords = vsPruned.value;

  const TextResult fe = emitEssl300(v.fragmentWords, Stage::Fragment);
  EXPECT_TRUE(fe.ok()) << formatDiagnostics(fe.diagnostics);
  v.fragmentEssl = fe.value;
  const std::vector<Diagnostic> fc = checkEssl300(Stage::Fragment, v.fragmentEssl, fragmentFile);
  EXPECT_FALSE(hasErrors(fc)) << formatDiagnostics(fc) << "\n" << v.fragmentEssl;
  const TextResult ve = emitEssl300(v.vertexWords, Stage::Vertex);
  EXPECT_TRUE(ve.ok()) << formatDiagnostics(ve.diagnostics);
  v.vertexEssl = ve.value;
  // JCF_POST_DUMP=dir writes the emitted ESSL of every variant (for reading, not checked).
  if (const char* dir = std::getenv("JCF_POST_DUMP")) {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    for (char& ch : name) {
      if (ch == '/') ch = '_';
    }
    std::ofstream(std::string(dir) + "/" + name + ".frag") << v.fragmentEssl;
    std::ofstream(std::string(dir) + "/" + name + ".vert") << v.vertexEssl;
  }
  const std::vector<Diagnostic> vc = checkEssl300(Stage::Vertex, v.vertexEssl, "fullscreen.vert");
  EXPECT_FALSE(hasErrors(vc)) << formatDiagnostics(vc) << "\n" << v.vertexEssl;
  return v;
}

}  // namespace jcf::post::test
