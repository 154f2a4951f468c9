#include "unspecialized_bundle.h"

#include <bit>
#include <map>
#include <set>

#include "jcf/spirv/compile.hpp"
#include "jcf/spirv/emit.hpp"
#include "jcf/spirv/inspect.hpp"
#include "jcf/spirv/reflect.hpp"
#include "shaders/embedded_shaders.h"
#include "variants/program_builder.h"

namespace jcf::translation {
namespace {

constexpr const char* kUnfedTarget = "translation.unfed-depth";

// A full-screen pass whose only job is to clear the 1x1 depth texture unfed samplers read.
bundle::Program clearProgram() {
  bundle::Program p;
  p.name = "translation.clear";
  p.vertexSource =
      "#version 300 es\nvoid main() { gl_Position = vec4(vec2(gl_VertexID == 1 ? 3.0 : -1.0, "
      "gl_VertexID == 2 ? 3.0 : -1.0), 1.0, 1.0); }\n";
  p.fragmentSource = "#version 300 es\nvoid main() {}\n";
  p.variantKey = "clears the depth texture unfed samplers read";
  return p;
}

// The value every spec constant of `path` takes: the request's, or the shader's default.
void addConstantValues(const std::string& path, const variants::ProgramRequest& request,
                       std::map<std::string, bundle::UniformValue>& values, std::string& error) {
  auto stage = path.ends_with(".vert") ? spirv::Stage::Vertex : spirv::Stage::Fragment;
  auto source = shaders::findShaderSource(path);
  auto compiled = spirv::compileToSpirv(stage, *source, path, request.defines);
  if (!compiled.ok()) {
    error = path + ": " + spirv::formatDiagnostics(compiled.diagnostics);
    return;
  }
  for (const auto& c : spirv::listSpecConstants(compiled.value)) {
    bundle::UniformValue v;
    auto set = request.constants.find(c.name);
    switch (c.type) {
      case spirv::SpecType::Bool: {
        bool b = set != request.constants.end() ? std::get<bool>(set->second) : c.defaultBits != 0;
        v = {c.name + "_asInt", bundle::ValueType::Int, 1, {b ? 1.0f : 0.0f}};
        break;
      }
      case spirv::SpecType::Int32:
      case spirv::SpecType::UInt32: {
        std::int64_t i = static_cast<std::int32_t>(c.defaultBits);
        if (set != request.constants.end())
          i = std::holds_alternative<std::int32_t>(set->second)
                  ? std::get<std::int32_t>(set->second)
                  : static_cast<std::int64_t>(std::get<std::uint32_t>(set->second));
        v = {c.name, bundle::ValueType::Int, 1, {static_cast<float>(i)}};
        break;
      }
      case spirv::SpecType::Float32: {
        float f = set != request.constants.end() ? std::get<float>(set->second)
                                                 : std::bit_cast<float>(c.defaultBits);
        v = {c.name, bundle::ValueType::Float, 1, {f}};
        break;
      }
      case spirv::SpecType::Other:
        error = path + ": constant " + c.name + " has a type the harness cannot feed";
        return;
    }
    values[v.name] = v;
  }
}

// The uber-shader's fragment stage declares every varying of both objects; the vertex stage of
// one object writes only its own. Declaring the others (unwritten: their branches are off)
// lets the two stages link; the values are never read.
std::string declareMissingOutputs(std::string vertex, const spirv::Reflection& vs,
                                  const spirv::Reflection& fs) {
  std::string declarations;
  for (const auto& in : fs.inputs) {
    bool present = false;
    for (const auto& out : vs.outputs) present = present || out.name == in.name;
    if (present) continue;
    declarations += std::string(in.flat ? "flat " : "") + "out " +
                    (in.relaxedPrecision ? "mediump " : "highp ") + in.type + " " + in.name + ";\n";
  }
  std::size_t afterVersion = vertex.find('\n') + 1;
  vertex.insert(afterVersion, declarations);
  return vertex;
}

}  // namespace

UnspecializedResult unspecializedBundle(const pipeline::CompileOutput& compiled) {
  UnspecializedResult out;
  bundle::Bundle& b = out.bundle;
  b = compiled.bundle;
  variants::ProgramBuilder builder;
  bool anyUnfed = false;
  const auto unfedIndex = static_cast<std::uint32_t>(b.targets.size());
  std::vector<std::set<std::string>> unfed(b.programs.size());
  for (std::size_t i = 0; i < b.programs.size(); ++i) {
    const bundle::Program& specialized = compiled.bundle.programs[i];
    const variants::ProgramRequest* request = nullptr;
    for (const auto& r : compiled.plan.programs)
      if (r.name == compiled.programs[i].name) request = &r;
    if (!request) {
      out.error = "no request for program " + specialized.name;
      return out;
    }
    auto stages = builder.buildUnspecialized(*request);
    if (!stages.ok()) {
      out.error = spirv::formatDiagnostics(stages.diagnostics);
      return out;
    }
    auto vs = spirv::emitEssl300(stages.value.vertex, spirv::Stage::Vertex);
    auto fs = spirv::emitEssl300(stages.value.fragment, spirv::Stage::Fragment);
    auto vsReflection = spirv::reflect(stages.value.vertex);
    auto fsReflection = spirv::reflect(stages.value.fragment);
    if (!vs.ok() || !fs.ok() || !vsReflection.ok() || !fsReflection.ok()) {
      out.error = specialized.name + ": emitting the unspecialized program failed";
      return out;
    }
    std::map<std::string, bundle::UniformValue> values;
    for (const auto& path : {request->vertexShader, request->fragmentShader})
      addConstantValues(path, *request, values, out.error);
    if (!out.error.empty()) return out;

    bundle::Program p = specialized;
    p.name += ".unspecialized";
    p.vertexSource = declareMissingOutputs(vs.value, vsReflection.value, fsReflection.value);
    p.fragmentSource = fs.value;
    p.values.clear();
    for (auto& [name, v] : values) p.values.push_back(v);
    for (const auto& v : specialized.values) p.values.push_back(v);
    // The specialized program's frame uniforms keep their meanings; uniforms only the uber-
    // shader has (other light slots) stay unset: the constants switch their code off.
    std::map<std::string, std::string> samplerTypes;
    for (const auto* r : {&vsReflection.value, &fsReflection.value})
      for (const auto& s : r->samplers) samplerTypes[s.name] = s.type;
    p.samplers.clear();
    std::uint32_t unit = 0;
    for (const auto& [name, type] : samplerTypes) p.samplers.push_back({name, type, unit++});
    std::set<std::string> fed;
    for (const auto& s : specialized.samplers) fed.insert(s.name);
    for (const auto& s : p.samplers)
      if (!fed.count(s.name)) unfed[i].insert(s.name);
    anyUnfed = anyUnfed || !unfed[i].empty();
    b.programs[i] = std::move(p);
  }
  // Passes index samplers of the specialized program: re-point them by name.
  for (auto& pass : b.passes) {
    if (pass.program == bundle::kNoIndex) continue;  // a resolve: no program, no inputs
    const bundle::Program& before = compiled.bundle.programs[pass.program];
    const bundle::Program& after = b.programs[pass.program];
    for (auto& in : pass.inputs) {
      const std::string& name = before.samplers.at(in.sampler).name;
      for (std::size_t k = 0; k < after.samplers.size(); ++k)
        if (after.samplers[k].name == name) in.sampler = static_cast<std::uint32_t>(k);
    }
    for (std::size_t k = 0; k < after.samplers.size(); ++k)
      if (unfed[pass.program].count(after.samplers[k].name)) {
        // A shadow map compares; any other sampler (the SSAO apply's uDepth, which its blurred
        // variant no longer reads) samples the same cleared depth texture plainly.
        const std::string& type = after.samplers[k].type;
        if (type != "sampler2DShadow" && type != "sampler2D") {
          out.error = "unfed sampler " + after.samplers[k].name + " of type " + type +
                      " cannot read the cleared depth texture";
          out.bundle = {};
          return out;
        }
        const bool shadow = type == "sampler2DShadow";
        pass.inputs.push_back(
            {static_cast<std::uint32_t>(k),
             unfedIndex,
             {shadow ? bundle::Filter::Linear : bundle::Filter::Nearest, bundle::Wrap::ClampToEdge,
              shadow ? bundle::DepthCompare::LessOrEqual : bundle::DepthCompare::None}});
      }
  }
  if (anyUnfed) {
    b.targets.push_back(
        {kUnfedTarget, bundle::TargetFormat::Depth24, bundle::TargetRole::Rendered, 1, 1});
    bundle::Pass clear;
    clear.name = "translation.clear";
    clear.kind = bundle::PassKind::Fullscreen;
    clear.program = static_cast<std::uint32_t>(b.programs.size());
    clear.depthTarget = unfedIndex;
    clear.clearDepth = true;
    clear.depthTest = false;
    clear.depthWrite = true;
    clear.cull = bundle::CullMode::None;
    b.programs.push_back(clearProgram());
    b.passes.insert(b.passes.begin(), clear);
    for (auto& group : b.renderPasses) ++group.firstPass;
    b.renderPasses.insert(b.renderPasses.begin(), bundle::RenderPass{0, 1, {}});
  }
  return out;
}

}  // namespace jcf::translation
