#pragma once
// Turns a parsed JSON document into the typed Config, reporting every problem at once.

#include <optional>
#include <string>
#include <string_view>

#include "jcf/diagnostic.h"
#include "jcf/json_document.h"
#include "jcf/model.h"

namespace jcf {

inline constexpr std::size_t kMaxLights = 4;  // light slots of the uber-shaders
// Bounds on the work one config asks of the compiler (and its budget fixes); the paper's styles
// use at most 3 definitions and 2 post effects.
inline constexpr std::size_t kMaxShaderDefinitions = 64;
inline constexpr std::size_t kMaxPostEffects = 8;
// Vectors (camera direction and up, light positions) are floats on the device and normalized
// there; these bounds keep that finite and exact enough. Far beyond any real config.
inline constexpr double kMaxVectorComponent = 1e9;
inline constexpr double kMinVectorLength = 1e-9;

// Returns the Config when the document has no errors (warnings allowed).
std::optional<Config> validateConfig(const JsonDocument& document, const std::string& fileName,
                                     Diagnostics& diagnostics);

struct LoadResult {
  std::optional<Config> config;  // set when valid
  Diagnostics diagnostics;       // sorted by position
};

// Parse + validate JCF text; `fileName` is only used in diagnostics.
LoadResult loadConfigText(std::string_view text, const std::string& fileName);
// Reads the file first; an unreadable file is an error diagnostic, never an exception.
LoadResult loadConfigFile(const std::string& path);

}  // namespace jcf
