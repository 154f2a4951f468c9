#include "pipeline/assemble_bundle.h"

#include <algorithm>
#include <set>

#include "jcf/effects/noise.hpp"
#include "plan/surface_constants.h"

namespace jcf::pipeline {
namespace {

spirv::Diagnostic internalError(std::string message) {
  return {spirv::Severity::Error, "", 0, 0, std::move(message)};
}

std::array<float, 3> linear(const Rgb8& c) {
  return {plan::toLinear(c.r), plan::toLinear(c.g), plan::toLinear(c.b)};
}

std::array<float, 3> toFloats(const Vec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

bundle::CameraData cameraData(const Camera& c) {
  bundle::CameraData out;
  out.orthographic = c.orthographic;
  out.background = linear(c.bgcolor);
  out.fovDegrees = static_cast<float>(c.fov);
  out.margin = static_cast<float>(c.margin);
  out.direction = toFloats(c.direction);
  out.up = toFloats(c.up);
  return out;
}

// Movable lights and the lights whose shadow map a pass still draws: the runtime needs their
// data; the rest is baked into the programs.
std::vector<bundle::RuntimeLight> runtimeLights(const Config& config, const plan::FramePlan& plan) {
  std::set<std::int32_t> shadowSlots;
  for (const auto& pass : plan.passes)
    if (pass.kind == bundle::PassKind::Shadow) shadowSlots.insert(pass.lightSlot);
  std::vector<bundle::RuntimeLight> out;
  for (std::size_t slot = 0; slot < config.lights.size(); ++slot) {
    const Light& l = config.lights[slot];
    bool shadow = shadowSlots.count(static_cast<std::int32_t>(slot)) != 0;
    if (!l.movable && !shadow) continue;
    bundle::RuntimeLight r;
    r.slot = static_cast<std::uint32_t>(slot);
    r.kind = l.type == LightType::Point ? bundle::LightKind::Point : bundle::LightKind::Directional;
    r.position = toFloats(l.position);
    auto c = linear(l.color);
    float k = static_cast<float>(l.intensity);
    r.color = {c[0] * k, c[1] * k, c[2] * k};
    r.movable = l.movable;
    r.castsShadow = shadow;
    r.shadowStrength = shadow ? static_cast<float>(l.strength) : 0.0f;
    out.push_back(r);
  }
  return out;
}

bool sameProgram(const bundle::Program& a, const bundle::Program& b) {
  auto sameValue = [](const bundle::UniformValue& x, const bundle::UniformValue& y) {
    return x.name == y.name && x.data == y.data;
  };
  auto sameUniform = [](const bundle::UniformSlot& x, const bundle::UniformSlot& y) {
    return x.name == y.name && x.meaning == y.meaning && x.argument == y.argument;
  };
  return a.vertexSource == b.vertexSource && a.fragmentSource == b.fragmentSource &&
         std::equal(a.values.begin(), a.values.end(), b.values.begin(), b.values.end(),
                    sameValue) &&
         std::equal(a.uniforms.begin(), a.uniforms.end(), b.uniforms.begin(), b.uniforms.end(),
                    sameUniform);
}

class Assembler {
 public:
  Assembler(const Config& config, const plan::FramePlan& plan) : config_(config), plan_(plan) {}

  AssembledBundle run(std::map<std::string, variants::BuiltProgram> built) {
    bundle::Bundle& b = out_.bundle;
    b.camera = cameraData(config_.camera);
    // The runtime frames the atoms grown by the farthest any remaining pass draws outside them.
    for (const auto& pass : plan_.passes)
      b.camera.hullReach = std::max(b.camera.hullReach, pass.outsideReach);
    b.lights = runtimeLights(config_, plan_);
    for (const auto& t : plan_.targets) {
      targetIndex_[t.name] = static_cast<std::uint32_t>(b.targets.size());
      b.targets.push_back({t.name, t.format, t.role, t.sizeDivisor, t.fixedSize, t.samples});
      if (t.role == bundle::TargetRole::NoiseData) {
        b.noiseSize = t.fixedSize;
        b.noiseTexture = effects::noiseTextureRgba8(t.fixedSize);
      }
    }
    for (const auto& request : plan_.programs) addProgram(request, built.at(request.name));
    for (const auto& pass : plan_.passes) addPass(pass);
    return std::move(out_);
  }

 private:
  std::uint32_t target(const std::string& name) {
    auto it = targetIndex_.find(name);
    if (it != targetIndex_.end()) return it->second;
    out_.diagnostics.push_back(internalError("the plan names unknown target " + name));
    return bundle::kNoIndex;
  }

  // Each reflected uniform gets the meaning the planner declared; a set-once value is not fed
  // per frame; anything else is a uniform nobody would set.
  void giveMeanings(const variants::ProgramRequest& request, bundle::Program& program) {
    std::vector<bundle::UniformSlot> fed;
    for (bundle::UniformSlot u : program.uniforms) {
      bool isValue = std::any_of(request.values.begin(), request.values.end(),
                                 [&](const bundle::UniformValue& v) { return v.name == u.name; });
      if (isValue) continue;
      auto declared =
          std::find_if(request.frameUniforms.begin(), request.frameUniforms.end(),
                       [&](const variants::FrameUniform& f) { return f.name == u.name; });
      if (declared == request.frameUniforms.end()) {
        out_.diagnostics.push_back(internalError("program " + request.name + " reads uniform " +
                                                 u.name + ", which has no declared meaning"));
        continue;
      }
      u.meaning = declared->meaning;
      u.argument = declared->meaning == bundle::UniformMeaning::TexelSize ? target(declared->target)
                                                                          : declared->lightSlot;
      fed.push_back(std::move(u));
    }
    program.uniforms = std::move(fed);
  }

  void addProgram(const variants::ProgramRequest& request, variants::BuiltProgram& built) {
    bundle::Program& program = built.program;
    giveMeanings(request, program);
    auto& programs = out_.bundle.programs;
    auto same = std::find_if(programs.begin(), programs.end(),
                             [&](const bundle::Program& p) { return sameProgram(p, program); });
    if (same != programs.end()) {
      auto index = static_cast<std::size_t>(same - programs.begin());
      programIndex_[request.name] = static_cast<std::uint32_t>(index);
      out_.programs[index].aliases.push_back(request.name);
      return;
    }
    programIndex_[request.name] = static_cast<std::uint32_t>(programs.size());
    out_.programs.push_back(
        {request.name, std::move(built.vertexSpirv), std::move(built.fragmentSpirv), {}});
    programs.push_back(std::move(program));
  }

  std::uint32_t sampler(const bundle::Program& program, const plan::PlanInput& in,
                        const plan::PlanPass& pass) {
    for (std::size_t i = 0; i < program.samplers.size(); ++i)
      if (program.samplers[i].name == in.sampler) return static_cast<std::uint32_t>(i);
    out_.diagnostics.push_back(internalError("pass " + pass.name + ": program " + program.name +
                                             " has no sampler " + in.sampler));
    return bundle::kNoIndex;
  }

  void addResolvePass(const plan::PlanPass& p) {
    bundle::Pass pass;
    pass.name = p.name;
    pass.kind = p.kind;
    pass.program = bundle::kNoIndex;
    pass.depthTest = false;
    pass.depthWrite = false;
    pass.cull = bundle::CullMode::None;
    for (const auto& r : p.resolves)
      pass.resolves.push_back({target(r.source), target(r.destination)});
    out_.bundle.passes.push_back(std::move(pass));
  }

  void addPass(const plan::PlanPass& p) {
    if (p.kind == bundle::PassKind::Resolve) return addResolvePass(p);
    bundle::Pass pass;
    pass.name = p.name;
    pass.kind = p.kind;
    pass.program = programIndex_.at(p.program);
    pass.object = p.object;
    for (const auto& a : p.colorTargets) pass.colorTargets.push_back({target(a.target), a.clear});
    pass.depthTarget = p.depthTarget.empty() ? bundle::kNoIndex : target(p.depthTarget);
    const bundle::Program& program = out_.bundle.programs[pass.program];
    for (const auto& in : p.inputs)
      pass.inputs.push_back({sampler(program, in, p), target(in.target), in.state});
    pass.clearDepth = p.clearDepth;
    pass.depthTest = p.depthTest;
    pass.depthWrite = p.depthWrite;
    pass.cull = p.cull;
    pass.lightSlot = p.lightSlot;
    pass.alphaToCoverage = p.alphaToCoverage;
    out_.bundle.passes.push_back(std::move(pass));
  }

  const Config& config_;
  const plan::FramePlan& plan_;
  AssembledBundle out_;
  std::map<std::string, std::uint32_t> targetIndex_, programIndex_;
};

}  // namespace

AssembledBundle assembleBundle(const Config& config, const plan::FramePlan& plan,
                               std::map<std::string, variants::BuiltProgram> built) {
  return Assembler(config, plan).run(std::move(built));
}

}  // namespace jcf::pipeline
