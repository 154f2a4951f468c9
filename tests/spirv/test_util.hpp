// Helpers shared by the spirv stage tests.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <string_view>

#include "jcf/spirv/check_essl.hpp"
#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/emit.hpp"
#include "jcf/spirv/types.hpp"

namespace jcf::spirv::test {

inline size_t countOccurrences(std::string_view text, std::string_view needle) {
  size_t n = 0;
  for (size_t pos = text.find(needle); pos != std::string_view::npos;
       pos = text.find(needle, pos + needle.size())) {
    ++n;
  }
  return n;
}

inline bool contains(std::string_view text, std::string_view needle) {
  return text.find(needle) != std::string_view::npos;
}

// Compiles and fails the test (returns empty) on any error.
inline Words compileOk(Stage stage, std::string_view source, const Defines& defines = {}) {
  SpirvResult r = compileToSpirv(stage, source, "test.glsl", defines);
  EXPECT_TRUE(r.ok()) << formatDiagnostics(r.diagnostics);
  EXPECT_FALSE(r.value.empty());
  return r.value;
}

// Emits ESSL 300 and proves it parses as ESSL 300 (requirement 7: every
// emitted string goes through checkEssl300).
inline std::string emitChecked(const Words& words, Stage stage) {
  TextResult e = emitEssl300(words, stage);
  EXPECT_TRUE(e.ok()) << formatDiagnostics(e.diagnostics);
  const std::vector<Diagnostic> check = checkEssl300(stage, e.value);
  EXPECT_FALSE(hasErrors(check)) << formatDiagnostics(check) << "\n" << e.value;
  return e.value;
}

}  // namespace jcf::spirv::test
