#include "variants/stored_variants.h"

#include <bit>
#include <cstdio>
#include <variant>

#include "jcf/bundle/codec.h"

namespace jcf::variants {
namespace {

std::string specValueText(const spirv::SpecValue& value) {
  return std::visit(
      [](auto v) -> std::string {
        using T = decltype(v);
        if constexpr (std::is_same_v<T, bool>) return v ? "bool:1" : "bool:0";
        if constexpr (std::is_same_v<T, std::int32_t>) return "int:" + std::to_string(v);
        if constexpr (std::is_same_v<T, std::uint32_t>) return "uint:" + std::to_string(v);
        if constexpr (std::is_same_v<T, float>) {
          char bits[16];
          std::snprintf(bits, sizeof bits, "%08x", std::bit_cast<std::uint32_t>(v));
          return std::string("float:0x") + bits;
        }
      },
      value);
}

std::string definesText(const spirv::Defines& defines) {
  std::string out;
  for (const auto& [name, value] : defines) out += "define " + name + "=" + value + "\n";
  return out;
}

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// Reads u32 little-endian values from the front of `bytes`, advancing it; false past the end.
bool takeU32(std::span<const std::uint8_t>& bytes, std::uint32_t& v) {
  if (bytes.size() < 4) return false;
  v = 0;
  for (int i = 0; i < 4; ++i) v |= std::uint32_t{bytes[i]} << (8 * i);
  bytes = bytes.subspan(4);
  return true;
}

bool takeWords(std::span<const std::uint8_t>& bytes, spirv::Words& words) {
  std::uint32_t count = 0;
  if (!takeU32(bytes, count) || count > bytes.size() / 4) return false;
  words.resize(count);
  for (auto& w : words) takeU32(bytes, w);
  return true;
}

void putWords(std::vector<std::uint8_t>& out, const spirv::Words& words) {
  putU32(out, static_cast<std::uint32_t>(words.size()));
  for (std::uint32_t w : words) putU32(out, w);
}

}  // namespace

std::string programKey(const std::string& vertexShader, const std::string& fragmentShader,
                       const spirv::Defines& defines, const Constants& constants) {
  std::string key = "program\nvs " + vertexShader + "\nfs " + fragmentShader + "\n";
  key += definesText(defines);
  for (const auto& [name, value] : constants)
    key += "constant " + name + "=" + specValueText(value) + "\n";
  return key;
}

std::string compiledStageKey(spirv::Stage stage, const std::string& path,
                             const spirv::Defines& defines) {
  return std::string("compiled ") + spirv::stageName(stage) + "\n" + path + "\n" +
         definesText(defines);
}

std::string specializedStageKey(spirv::Stage stage, const std::string& path,
                                const spirv::Defines& defines,
                                const std::map<std::uint32_t, spirv::SpecValue>& values) {
  std::string key = std::string("specialized ") + spirv::stageName(stage) + "\n" + path + "\n" +
                    definesText(defines);
  for (const auto& [id, value] : values)
    key += "constant_id " + std::to_string(id) + "=" + specValueText(value) + "\n";
  return key;
}

std::string unspecializedStageKey(spirv::Stage stage, const std::string& path,
                                  const spirv::Defines& defines) {
  return std::string("unspecialized ") + spirv::stageName(stage) + "\n" + path + "\n" +
         definesText(defines);
}

std::vector<std::uint8_t> encodeWords(const spirv::Words& words) {
  std::vector<std::uint8_t> out;
  putWords(out, words);
  return out;
}

std::optional<spirv::Words> decodeWords(std::span<const std::uint8_t> bytes) {
  spirv::Words words;
  if (!takeWords(bytes, words) || !bytes.empty()) return std::nullopt;
  return words;
}

std::vector<std::uint8_t> encodeBuiltProgram(const BuiltProgram& built) {
  bundle::Program code = built.program;
  code.name.clear();
  code.variantKey.clear();
  code.values.clear();
  // The builder leaves meanings unset (0, which the bundle encoding refuses): the assembler
  // gives them from the request. Stored as a placeholder, unset again on decoding.
  for (auto& uniform : code.uniforms) uniform.meaning = bundle::UniformMeaning::ModelView;
  const std::vector<std::uint8_t> record = bundle::writeProgramRecord(code);
  if (record.empty()) return {};
  std::vector<std::uint8_t> out;
  putU32(out, static_cast<std::uint32_t>(record.size()));
  out.insert(out.end(), record.begin(), record.end());
  putWords(out, built.vertexSpirv);
  putWords(out, built.fragmentSpirv);
  return out;
}

std::optional<BuiltProgram> decodeBuiltProgram(std::span<const std::uint8_t> bytes) {
  std::uint32_t recordSize = 0;
  if (!takeU32(bytes, recordSize) || recordSize > bytes.size()) return std::nullopt;
  bundle::ProgramRecordResult record = bundle::readProgramRecord(bytes.first(recordSize));
  if (!record.program) return std::nullopt;
  bytes = bytes.subspan(recordSize);
  BuiltProgram built;
  built.program = std::move(*record.program);
  for (auto& uniform : built.program.uniforms) uniform.meaning = {};
  if (!takeWords(bytes, built.vertexSpirv) || !takeWords(bytes, built.fragmentSpirv) ||
      !bytes.empty())
    return std::nullopt;
  return built;
}

}  // namespace jcf::variants
