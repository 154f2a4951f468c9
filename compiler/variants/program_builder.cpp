#include "variants/program_builder.h"

#include <algorithm>
#include <functional>
#include <regex>
#include <set>

#include "jcf/spirv/check_essl.hpp"
#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/emit.hpp"
#include "jcf/spirv/inspect.hpp"
#include "jcf/spirv/interface.hpp"
#include "jcf/spirv/reflect.hpp"
#include "jcf/spirv/specialize.hpp"
#include "shaders/embedded_shaders.h"
#include "variants/stored_variants.h"

namespace jcf::variants {
namespace {

using spirv::Diagnostic;
using spirv::Severity;
using spirv::Stage;

Diagnostic error(const std::string& file, std::string message) {
  return {Severity::Error, file, 0, 0, std::move(message)};
}

void append(std::vector<Diagnostic>& to, const std::vector<Diagnostic>& from,
            const std::string& context) {
  for (Diagnostic d : from) {
    if (d.file.empty()) d.file = context;
    to.push_back(std::move(d));
  }
}

// The constants of `all` that this stage declares, keyed by the constant_id it gives them.
std::map<std::uint32_t, spirv::SpecValue> constantsFor(const spirv::Words& words,
                                                       const Constants& all) {
  std::map<std::uint32_t, spirv::SpecValue> out;
  for (const auto& info : spirv::listSpecConstants(words))
    if (auto it = all.find(info.name); it != all.end()) out.emplace(info.specId, it->second);
  return out;
}

// `layout(constant_id = N) const T NAME = V;` -> `uniform highp T NAME;`. SPIR-V has no bool
// uniforms, so a bool becomes an int uniform and NAME a macro testing it.
std::string constantsAsUniforms(std::string_view source) {
  static const std::regex boolean(
      R"(layout\s*\(\s*constant_id\s*=\s*\d+\s*\)\s*const\s+bool\s+(\w+)\s*=[^;]*;)");
  static const std::regex other(
      R"(layout\s*\(\s*constant_id\s*=\s*\d+\s*\)\s*const\s+(\w+)\s+(\w+)\s*=[^;]*;)");
  std::string text = std::regex_replace(std::string(source), boolean,
                                        "uniform highp int $1_asInt;\n#define $1 ($1_asInt != 0)");
  return std::regex_replace(text, other, "uniform highp $1 $2;");
}

}  // namespace

spirv::SpirvResult ProgramBuilder::unspecialized(Stage stage, const std::string& path,
                                                 const spirv::Defines& defines) {
  return unspecialized_.get(std::make_tuple(static_cast<int>(stage), path, defines), [&] {
    return wordsThroughDisk(unspecializedStageKey(stage, path, defines), [&] {
      spirv::SpirvResult r;
      if (auto source = shaders::findShaderSource(path)) {
        r = spirv::compileToSpirv(stage, constantsAsUniforms(*source), "unspecialized/" + path,
                                  defines);
        if (r.ok()) r = spirv::optimize(r.value);
      } else {
        r.diagnostics.push_back(error(path, "no uber-shader named " + path));
      }
      return r;
    });
  });
}

spirv::SpirvResult ProgramBuilder::wordsThroughDisk(
    const std::string& key, const std::function<spirv::SpirvResult()>& compute) {
  if (disk_)
    if (auto bytes = disk_->load(key)) {
      if (auto words = decodeWords(*bytes)) return {std::move(*words), {}};
      disk_->reject(key, "not a SPIR-V word list");
    }
  spirv::SpirvResult r = compute();
  if (disk_ && r.diagnostics.empty()) disk_->store(key, encodeWords(r.value));
  return r;
}

spirv::Result<StagePair> ProgramBuilder::buildUnspecialized(const ProgramRequest& request) {
  spirv::Result<StagePair> out;
  auto stage = [&](Stage s, const std::string& path) {
    spirv::SpirvResult r = unspecialized(s, path, request.defines);
    append(out.diagnostics, r.diagnostics, path);
    return r.value;
  };
  out.value.vertex = stage(Stage::Vertex, request.vertexShader);
  out.value.fragment = stage(Stage::Fragment, request.fragmentShader);
  return out;
}

spirv::SpirvResult ProgramBuilder::compiled(Stage stage, const std::string& path,
                                            const spirv::Defines& defines) {
  return compiled_.get(std::make_tuple(static_cast<int>(stage), path, defines), [&] {
    // On disk too: a process that finds a program's stages there still needs their constant
    // ids, and glslang's start-up is most of a small compile.
    return wordsThroughDisk(compiledStageKey(stage, path, defines), [&] {
      spirv::SpirvResult result;
      if (auto source = shaders::findShaderSource(path))
        result = spirv::compileToSpirv(stage, *source, "shader_src/" + path, defines);
      else
        result.diagnostics.push_back(
            error(path, "no uber-shader named " + path + " in shader_src/"));
      return result;
    });
  });
}

spirv::SpirvResult ProgramBuilder::specialized(Stage stage, const std::string& path,
                                               const spirv::Defines& defines,
                                               const spirv::Words& words,
                                               const Constants& constants) {
  auto values = constantsFor(words, constants);
  return specialized_.get(std::make_tuple(static_cast<int>(stage), path, defines, values), [&] {
    // On disk too: a build system's one jcfc per config shares stages between processes.
    return wordsThroughDisk(specializedStageKey(stage, path, defines, values),
                            [&] { return spirv::specialize(words, values); });
  });
}

spirv::Result<BuiltProgram> ProgramBuilder::build(const ProgramRequest& request) {
  spirv::Result<BuiltProgram> out =
      built_.get(std::make_tuple(request.vertexShader, request.fragmentShader, request.defines,
                                 request.constants),
                 [&] { return buildThroughDisk(request); });
  // The memo's result may come from a twin request that differs only in these.
  out.value.program.name = request.name;
  out.value.program.variantKey = request.variantKey;
  out.value.program.values = request.values;
  return out;
}

spirv::Result<BuiltProgram> ProgramBuilder::buildThroughDisk(const ProgramRequest& request) {
  if (!disk_) return buildOnce(request);
  const std::string key =
      programKey(request.vertexShader, request.fragmentShader, request.defines, request.constants);
  if (auto bytes = disk_->load(key)) {
    if (auto built = decodeBuiltProgram(*bytes)) {
      spirv::Result<BuiltProgram> out;
      out.value = std::move(*built);
      out.value.fromCache = true;
      return out;
    }
    disk_->reject(key, "not a stored program");
  }
  spirv::Result<BuiltProgram> out = buildOnce(request);
  if (out.diagnostics.empty())
    if (auto payload = encodeBuiltProgram(out.value); !payload.empty()) disk_->store(key, payload);
  return out;
}

spirv::Result<BuiltProgram> ProgramBuilder::buildOnce(const ProgramRequest& request) {
  spirv::Result<BuiltProgram> out;
  auto& diags = out.diagnostics;
  const std::string context = "program " + request.name;

  spirv::SpirvResult vs = compiled(Stage::Vertex, request.vertexShader, request.defines);
  spirv::SpirvResult fs = compiled(Stage::Fragment, request.fragmentShader, request.defines);
  append(diags, vs.diagnostics, request.vertexShader);
  append(diags, fs.diagnostics, request.fragmentShader);
  if (!vs.ok() || !fs.ok()) return out;

  // Every constant the request sets must exist in at least one stage: a typo in a name would
  // otherwise silently leave the uber-shader's default in place. A name both stages declare
  // must have one id, or the two stages would be specialized differently.
  std::map<std::string, std::uint32_t> declared;
  for (const auto* words : {&vs.value, &fs.value})
    for (const auto& info : spirv::listSpecConstants(*words)) {
      auto [it, inserted] = declared.emplace(info.name, info.specId);
      if (!inserted && it->second != info.specId)
        diags.push_back(error(context, "constant " + info.name + " has constant_id " +
                                           std::to_string(it->second) + " in one stage and " +
                                           std::to_string(info.specId) + " in the other"));
    }
  for (const auto& [name, value] : request.constants)
    if (!declared.count(name))
      diags.push_back(error(context, "constant " + name + " is declared by neither " +
                                         request.vertexShader + " nor " + request.fragmentShader));
  if (!out.ok()) return out;

  spirv::SpirvResult fsSpecialized = specialized(Stage::Fragment, request.fragmentShader,
                                                 request.defines, fs.value, request.constants);
  spirv::SpirvResult vsSpecialized = specialized(Stage::Vertex, request.vertexShader,
                                                 request.defines, vs.value, request.constants);
  append(diags, fsSpecialized.diagnostics, request.fragmentShader);
  append(diags, vsSpecialized.diagnostics, request.vertexShader);
  if (!out.ok()) return out;

  spirv::SpirvResult vsPruned =
      spirv::removeUnusedVertexOutputs(vsSpecialized.value, fsSpecialized.value);
  append(diags, vsPruned.diagnostics, request.vertexShader);
  if (!out.ok()) return out;
  append(diags, spirv::checkStageInterfaces(vsPruned.value, fsSpecialized.value), context);
  if (!out.ok()) return out;

  spirv::TextResult vsText = spirv::emitEssl300(vsPruned.value, Stage::Vertex);
  spirv::TextResult fsText = spirv::emitEssl300(fsSpecialized.value, Stage::Fragment);
  append(diags, vsText.diagnostics, request.vertexShader);
  append(diags, fsText.diagnostics, request.fragmentShader);
  if (!out.ok()) return out;
  append(diags, spirv::checkEssl300(Stage::Vertex, vsText.value, request.name + ".vert"), context);
  append(diags, spirv::checkEssl300(Stage::Fragment, fsText.value, request.name + ".frag"),
         context);
  if (!out.ok()) return out;

  auto vsReflection = spirv::reflect(vsPruned.value);
  auto fsReflection = spirv::reflect(fsSpecialized.value);
  append(diags, vsReflection.diagnostics, request.vertexShader);
  append(diags, fsReflection.diagnostics, request.fragmentShader);
  if (!out.ok()) return out;

  bundle::Program& program = out.value.program;
  program.name = request.name;
  program.variantKey = request.variantKey;
  program.vertexSource = std::move(vsText.value);
  program.fragmentSource = std::move(fsText.value);
  for (const auto& input : vsReflection.value.inputs)
    program.attributes.push_back({input.name, input.location, input.type});
  // Samplers get consecutive units in name order (deterministic); both stages share them.
  std::map<std::string, std::string> samplerTypes;
  for (const auto* r : {&vsReflection.value, &fsReflection.value})
    for (const auto& s : r->samplers) samplerTypes[s.name] = s.type;
  std::uint32_t unit = 0;
  for (const auto& [name, type] : samplerTypes) program.samplers.push_back({name, type, unit++});
  std::map<std::string, bundle::UniformBlockBinding> blocks;
  for (const auto* r : {&vsReflection.value, &fsReflection.value})
    for (const auto& b : r->uniformBlocks) blocks[b.name] = {b.name, 0, b.size};
  std::uint32_t binding = 0;
  for (auto& [name, block] : blocks) {
    block.binding = binding++;
    program.uniformBlocks.push_back(block);
  }
  std::map<std::string, bundle::UniformSlot> uniforms;
  for (const auto* r : {&vsReflection.value, &fsReflection.value})
    for (const auto& u : r->uniforms) uniforms[u.name] = {u.name, u.type, u.arraySize, {}, 0};
  for (auto& [name, slot] : uniforms) program.uniforms.push_back(slot);
  program.values = request.values;
  out.value.vertexSpirv = std::move(vsPruned.value);
  out.value.fragmentSpirv = std::move(fsSpecialized.value);
  return out;
}

}  // namespace jcf::variants
