// Plain value types shared by every function of the spirv stage.
// No glslang / SPIRV-Tools / SPIRV-Cross types appear in the public headers.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace jcf::spirv {

enum class Stage { Vertex, Fragment };

const char* stageName(Stage stage);

enum class Severity { Error, Warning };

// One problem found by the stage. line/column are 1-based; 0 means "unknown"
// (glslang 12 reports no columns, SPIRV-Tools reports no source lines).
struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;
  int line = 0;
  int column = 0;
  std::string message;
};

// "file:line:column: error: message" (line/column omitted when unknown).
std::string formatDiagnostic(const Diagnostic& d);
std::string formatDiagnostics(const std::vector<Diagnostic>& ds);
bool hasErrors(const std::vector<Diagnostic>& ds);

// A value plus everything that was said while producing it. Errors are
// collected here; nothing of this stage throws across its API.
template <typename T>
struct Result {
  T value{};
  std::vector<Diagnostic> diagnostics;

  bool ok() const { return !hasErrors(diagnostics); }
};

using Words = std::vector<uint32_t>;
using SpirvResult = Result<Words>;
using TextResult = Result<std::string>;

// Value of one specialization constant (layout(constant_id = N)).
// The alternative held must match the constant's declared type.
using SpecValue = std::variant<bool, int32_t, uint32_t, float>;

using Defines = std::vector<std::pair<std::string, std::string>>;

}  // namespace jcf::spirv
