#pragma once
// What the variant builder keeps in the disk cache: entry keys that spell out everything an
// entry depends on besides the compiler itself, and the payloads' encodings. A program is
// stored in the bundle's own program encoding (bundle::writeProgramRecord) plus its stages'
// final SPIR-V, which the budget model costs.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "jcf/spirv/types.hpp"
#include "variants/program_builder.h"
#include "variants/program_request.h"

namespace jcf::variants {

// "program\nvs ...\nfs ...\ndefine NAME=VALUE\n...\nconstant NAME=bool:1\n...": readable in
// the entry file, canonical (maps and defines are ordered), floats by their bit pattern.
std::string programKey(const std::string& vertexShader, const std::string& fragmentShader,
                       const spirv::Defines& defines, const Constants& constants);
// One stage as glslang compiles it, before specialization.
std::string compiledStageKey(spirv::Stage stage, const std::string& path,
                             const spirv::Defines& defines);
// One stage specialized with the values of the constants it declares (by constant_id).
std::string specializedStageKey(spirv::Stage stage, const std::string& path,
                                const spirv::Defines& defines,
                                const std::map<std::uint32_t, spirv::SpecValue>& values);
// An unspecialized stage of the budget report's baseline.
std::string unspecializedStageKey(spirv::Stage stage, const std::string& path,
                                  const spirv::Defines& defines);

std::vector<std::uint8_t> encodeWords(const spirv::Words& words);
std::optional<spirv::Words> decodeWords(std::span<const std::uint8_t> bytes);

// The program's code and reflection (not its name, variant key or values: those come from the
// request) and both stages' SPIR-V.
std::vector<std::uint8_t> encodeBuiltProgram(const BuiltProgram& built);
std::optional<BuiltProgram> decodeBuiltProgram(std::span<const std::uint8_t> bytes);

}  // namespace jcf::variants
