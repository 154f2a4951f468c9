#include "jcf/spirv/interface.hpp"

#include <map>
#include <spirv-tools/optimizer.hpp>
#include <string>
#include <unordered_set>

#include "jcf/spirv/reflect.hpp"
#include "optimizer_run.hpp"
#include "precision_fixup.hpp"
#include "spirv_header.hpp"

namespace jcf::spirv {
namespace {

// SPIR-V BuiltIn values the rasterizer consumes whatever the fragment reads.
constexpr uint32_t kBuiltInPosition = 0;
constexpr uint32_t kBuiltInPointSize = 1;
constexpr uint32_t kBuiltInClipDistance = 3;
constexpr uint32_t kBuiltInCullDistance = 4;

Diagnostic interfaceError(std::string message, Severity severity = Severity::Error) {
  return Diagnostic{severity, "<interface>", 0, 0, std::move(message)};
}

std::string describe(const InterfaceVariable& v) {
  std::string s = v.type;
  if (v.arraySize != 0) s += "[" + std::to_string(v.arraySize) + "]";
  s += " " + v.name;
  if (v.hasLocation) s += " (location " + std::to_string(v.location) + ")";
  return s;
}

bool reflectStage(const Words& words, Stage stage, const char* what, Reflection& out,
                  std::vector<Diagnostic>& diags) {
  if (!detail::checkModuleStage(words, stage, what, diags)) return false;
  Result<Reflection> r = reflect(words);
  for (Diagnostic& d : r.diagnostics) diags.push_back(std::move(d));
  if (!r.ok()) return false;
  out = std::move(r.value);
  return true;
}

}  // namespace

std::vector<Diagnostic> checkStageInterfaces(const Words& vertexWords, const Words& fragmentWords) {
  std::vector<Diagnostic> diags;
  Reflection vs;
  Reflection fs;
  if (!reflectStage(vertexWords, Stage::Vertex, "checkStageInterfaces(vertex)", vs, diags) ||
      !reflectStage(fragmentWords, Stage::Fragment, "checkStageInterfaces(fragment)", fs, diags)) {
    return diags;
  }
  std::map<std::string, const InterfaceVariable*> outputs;
  for (const InterfaceVariable& o : vs.outputs) outputs[o.name] = &o;
  std::unordered_set<std::string> read;
  for (const InterfaceVariable& in : fs.inputs) {
    auto it = outputs.find(in.name);
    if (it == outputs.end()) {
      diags.push_back(
          interfaceError("fragment input " + describe(in) + " has no vertex output of that name"));
      continue;
    }
    read.insert(in.name);
    const InterfaceVariable& out = *it->second;
    if (out.type != in.type || out.arraySize != in.arraySize) {
      diags.push_back(interfaceError("type mismatch: vertex output " + describe(out) +
                                     ", fragment input " + describe(in)));
    }
    if (out.hasLocation != in.hasLocation || out.location != in.location) {
      diags.push_back(interfaceError("location mismatch: vertex output " + describe(out) +
                                     ", fragment input " + describe(in)));
    }
    if (out.flat != in.flat) {
      diags.push_back(interfaceError("interpolation mismatch (flat) for '" + in.name + "'"));
    }
  }
  for (const InterfaceVariable& o : vs.outputs) {
    if (read.count(o.name) == 0) {
      diags.push_back(
          interfaceError("vertex output " + describe(o) + " is not read by the fragment stage",
                         Severity::Warning));
    }
  }
  return diags;
}

SpirvResult removeUnusedVertexOutputs(const Words& vertexWords, const Words& fragmentWords) {
  SpirvResult result;
  auto& diags = result.diagnostics;
  Reflection vs;
  Reflection fs;
  if (!reflectStage(vertexWords, Stage::Vertex, "removeUnusedVertexOutputs(vertex)", vs, diags) ||
      !reflectStage(fragmentWords, Stage::Fragment, "removeUnusedVertexOutputs(fragment)", fs,
                    diags)) {
    return result;
  }
  std::unordered_set<std::string> readNames;
  for (const InterfaceVariable& in : fs.inputs) readNames.insert(in.name);
  // Live locations are the *vertex* locations of outputs the fragment reads
  // by name: matching by name is what ES 3.0 does, and a location mismatch is
  // reported by checkStageInterfaces below rather than silently pruned.
  std::unordered_set<uint32_t> liveLocations;
  for (const InterfaceVariable& out : vs.outputs) {
    if (readNames.count(out.name) == 0 || !out.hasLocation) continue;
    for (uint32_t i = 0; i < out.locationCount; ++i) liveLocations.insert(out.location + i);
  }
  // EliminateDeadOutputStores would drop gl_PointSize/ClipDistance stores
  // when the fragment does not read them: they feed the rasterizer, keep them.
  std::unordered_set<uint32_t> liveBuiltins{kBuiltInPosition, kBuiltInPointSize,
                                            kBuiltInClipDistance, kBuiltInCullDistance};
  Words w = vertexWords;
  if (!detail::runPasses(
          w,
          [&](spvtools::Optimizer& o) {
            o.RegisterPass(
                spvtools::CreateEliminateDeadOutputStoresPass(&liveLocations, &liveBuiltins));
            // remove_outputs: output variables without stores leave the
            // interface (safe: the fragment stage does not read them).
            o.RegisterPass(spvtools::CreateAggressiveDCEPass(false, true));
            o.RegisterPerformancePasses();
            o.RegisterPass(spvtools::CreateAggressiveDCEPass(false, true));
          },
          "removeUnusedVertexOutputs", diags)) {
    return result;
  }
  detail::restoreRelaxedPrecision(w, vertexWords[3]);
  if (!detail::validateModule(w, "removeUnusedVertexOutputs", diags)) return result;
  for (Diagnostic& d : checkStageInterfaces(w, fragmentWords)) diags.push_back(std::move(d));
  if (result.ok()) result.value = std::move(w);
  return result;
}

}  // namespace jcf::spirv
