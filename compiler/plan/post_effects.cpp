#include "plan/post_effects.h"

#include <map>

#include "jcf/effects/gaussian.hpp"
#include "jcf/effects/glsl_format.hpp"
#include "jcf/effects/ssao_kernel.hpp"

namespace jcf::plan {
namespace {

using bundle::CullMode;
using bundle::PassKind;
using bundle::TargetFormat;
using bundle::TargetRole;
using bundle::UniformMeaning;
using variants::FrameUniform;

constexpr const char* kFullscreen = "post/fullscreen.vert";

float f(double v) { return static_cast<float>(v); }
std::uint32_t divisorOf(Resolution r) { return r == Resolution::Half ? 2u : 1u; }

bool dofHasAnyLayer(const DofProperties& d) { return d.layers[1] > 0 || d.layers[2] < 1; }

// A full-screen pass writes every pixel of its targets, so it clears nothing.
PlanPass fullscreenPass(std::string name, std::string program,
                        const std::vector<std::string>& colorTargets,
                        std::vector<PlanInput> inputs) {
  PlanPass p;
  p.name = std::move(name);
  p.kind = PassKind::Fullscreen;
  p.program = std::move(program);
  for (const auto& t : colorTargets) p.colorTargets.push_back({t, bundle::ColorClear::Keep});
  p.inputs = std::move(inputs);
  p.depthTest = p.depthWrite = false;
  p.cull = CullMode::None;
  return p;
}

class PostPlanner {
 public:
  PostPlanner(const Config& config, const std::vector<const ShaderDef*>& active,
              std::string sceneColor, std::string sceneDepth, std::string normals, FramePlan& plan)
      : config_(config),
        active_(active),
        color_(std::move(sceneColor)),
        depth_(std::move(sceneDepth)),
        normals_(std::move(normals)),
        plan_(plan) {}

  void run() {
    for (std::size_t i = 0; i < active_.size(); ++i) {
      std::string next = i + 1 == active_.size() ? kOutputTarget : pingPong();
      current_ = active_[i]->name;
      ++uses_[current_];
      if (active_[i]->kind == ShaderKind::SsaoPost)
        planSsao(*active_[i], next);
      else
        planDof(*active_[i], next);
      color_ = next;
    }
  }

 private:
  // Pass names are unique: an effect listed again gets "#2", "#3", ... (its programs and
  // targets are shared, the passes run one after the other).
  std::string passPrefix() const {
    int use = uses_.at(current_);
    return use == 1 ? current_ : current_ + "#" + std::to_string(use);
  }

  std::string pingPong() {
    std::string name = usedA_ ? "post.b" : "post.a";
    usedA_ = !usedA_;
    addTarget({name, TargetFormat::Rgba8, TargetRole::Rendered, 1, 0});
    return name;
  }

  void addTarget(PlanTarget t) {
    for (const auto& existing : plan_.targets)
      if (existing.name == t.name) return;
    plan_.targets.push_back(std::move(t));
  }

  void addProgram(variants::ProgramRequest r) {
    for (const auto& p : plan_.programs)
      if (p.name == r.name) return;
    plan_.programs.push_back(std::move(r));
  }

  // SSAO: occlusion into an R8 buffer, then the box blur (horizontal pass, vertical in the
  // apply) and the multiply into the colour of the pixels that have a surface (paper 4.2).
  void planSsao(const ShaderDef& shader, const std::string& next) {
    const auto& s = std::get<SsaoProperties>(shader.properties);
    const std::string& n = shader.name;
    std::string ao = n + ".ao";
    addTarget({ao, TargetFormat::R8, TargetRole::Rendered, divisorOf(s.resolution), 0});
    addTarget({"noise", TargetFormat::Rgba8, TargetRole::NoiseData, 1,
               static_cast<std::uint32_t>(s.noise_size)});
    spirv::Defines defines{{"SSAO_KERNEL", effects::glslVec3List(effects::ssaoKernel(
                                               static_cast<std::uint32_t>(s.samples)))}};
    addProgram({n + ".occlusion",
                kFullscreen,
                "post/ssao.frag",
                {{"ORTHOGRAPHIC", config_.camera.orthographic},
                 {"SSAO_RADIUS", f(s.radius)},
                 {"SSAO_BIAS", f(s.bias)},
                 {"SSAO_NOISE_SIZE", std::int32_t{s.noise_size}}},
                defines,
                {},
                {{"uNearFar", UniformMeaning::NearFar, "", 0},
                 {"uProjScale", UniformMeaning::ProjectionScale, "", 0}},
                "ssao " + std::to_string(s.samples) + " samples" +
                    (config_.camera.orthographic ? " ortho" : " persp"),
                n});
    plan_.passes.push_back(fullscreenPass(passPrefix() + ".occlusion", n + ".occlusion", {ao},
                                          {{"uDepth", depth_, depthSampler()},
                                           {"uNormal", normals_, colorSampler()},
                                           {"uNoise", "noise", noiseSampler()}}));
    // The box is separable: a horizontal pass into an R8 buffer of the AO buffer's size, then
    // the vertical taps in the apply, 2B fetches per pixel instead of B^2.
    std::string blurred = ao;
    if (s.blur > 1) {
      blurred = n + ".ao.h";
      addTarget({blurred, TargetFormat::R8, TargetRole::Rendered, divisorOf(s.resolution), 0});
      addProgram({n + ".blur",
                  kFullscreen,
                  "post/ssao_blur.frag",
                  {{"SSAO_BLUR", std::int32_t{s.blur}}},
                  {},
                  {},
                  {{"uAoTexelSize", UniformMeaning::TexelSize, ao, 0}},
                  "ssao horizontal blur " + std::to_string(s.blur),
                  n});
      plan_.passes.push_back(fullscreenPass(passPrefix() + ".blur", n + ".blur", {blurred},
                                            {{"uAo", ao, colorSampler()}}));
    }
    addProgram({n + ".apply",
                kFullscreen,
                "post/ssao_apply.frag",
                {{"SSAO_BLUR", std::int32_t{s.blur}}, {"SSAO_INTENSITY", f(s.intensity)}},
                {},
                {},
                {{"uAoTexelSize", UniformMeaning::TexelSize, ao, 0}},
                "ssao apply, vertical blur " + std::to_string(s.blur),
                n});
    plan_.passes.push_back(fullscreenPass(passPrefix() + ".apply", n + ".apply", {next},
                                          {{"uColor", color_, colorSampler()},
                                           {"uDepth", depth_, depthSampler()},
                                           {"uAo", blurred, colorSampler()}}));
    if (s.blur <= 1)
      plan_.skipped.push_back("\"" + n + "\" blur " + std::to_string(s.blur) + ": no AO blur taps");
  }

  // DoF: separate near/far layers, separable Gaussian (two passes), compose (paper 4.3).
  void planDof(const ShaderDef& shader, const std::string& next) {
    const auto& d = std::get<DofProperties>(shader.properties);
    const std::string& n = shader.name;
    bool hasNear = d.layers[1] > 0;
    bool hasFar = d.layers[2] < 1;
    std::uint32_t divisor = divisorOf(d.resolution);
    spirv::Defines defines{{"DOF_HAS_NEAR", hasNear ? "1" : "0"},
                           {"DOF_HAS_FAR", hasFar ? "1" : "0"}};
    variants::Constants borders{{"ORTHOGRAPHIC", config_.camera.orthographic}};
    std::vector<std::string> layers, blurred;
    std::string key = "dof [" + shortestNumber(d.layers[0]) + ", " + shortestNumber(d.layers[1]) +
                      ", " + shortestNumber(d.layers[2]) + ", " + shortestNumber(d.layers[3]) + "]";
    auto taps = [divisor](double sigma) {
      return effects::glslTapList(effects::gaussianTaps(static_cast<float>(sigma / divisor), true));
    };
    if (hasNear) {
      borders["DOF_TR0"] = f(d.layers[0]);
      borders["DOF_TR1"] = f(d.layers[1]);
      layers.push_back(n + ".near");
      blurred.push_back(n + ".near.h");
      defines.push_back({"DOF_NEAR_TAPS", taps(d.near_blur)});
    } else {
      plan_.skipped.push_back("\"" + n +
                              "\": near layer and near transition have zero width (TR0 = TR1 = 0): "
                              "no near-layer target, separation or blur");
    }
    if (hasFar) {
      borders["DOF_TR2"] = f(d.layers[2]);
      borders["DOF_TR3"] = f(d.layers[3]);
      layers.push_back(n + ".far");
      blurred.push_back(n + ".far.h");
      defines.push_back({"DOF_FAR_TAPS", taps(d.far_blur)});
    } else {
      plan_.skipped.push_back("\"" + n +
                              "\": far layer has zero width (TR2 = TR3 = 1): no far-layer work");
    }
    for (const auto& t : layers)
      addTarget({t, TargetFormat::Rgba8, TargetRole::Rendered, divisor, 0});
    for (const auto& t : blurred)
      addTarget({t, TargetFormat::Rgba8, TargetRole::Rendered, divisor, 0});

    // Layers are listed near first (when present), then far.
    auto samplersOf = [&](const std::vector<std::string>& targets) {
      std::vector<PlanInput> in;
      for (std::size_t k = 0; k < targets.size(); ++k) {
        bool near = hasNear && k == 0;
        in.push_back({near ? "uNear" : "uFar", targets[k], colorSampler()});
      }
      return in;
    };
    const std::vector<FrameUniform> nearFar{{"uNearFar", UniformMeaning::NearFar, "", 0}};
    // Both blur directions step by the texels of the layer buffers they write.
    const std::vector<FrameUniform> texel{
        {"uTexelSize", UniformMeaning::TexelSize, blurred.front(), 0}};
    addProgram({n + ".separate",
                kFullscreen,
                "post/dof_separate.frag",
                borders,
                defines,
                {},
                nearFar,
                key + " separate",
                n});
    plan_.passes.push_back(
        fullscreenPass(passPrefix() + ".separate", n + ".separate", layers,
                       {{"uColor", color_, colorSampler()}, {"uDepth", depth_, depthSampler()}}));
    addProgram({n + ".blur.h",
                kFullscreen,
                "post/dof_blur.frag",
                {{"DOF_VERTICAL", false}},
                defines,
                {},
                texel,
                key + " horizontal blur",
                n});
    plan_.passes.push_back(
        fullscreenPass(passPrefix() + ".blur.h", n + ".blur.h", blurred, samplersOf(layers)));
    addProgram({n + ".blur.v",
                kFullscreen,
                "post/dof_blur.frag",
                {{"DOF_VERTICAL", true}},
                defines,
                {},
                texel,
                key + " vertical blur",
                n});
    plan_.passes.push_back(
        fullscreenPass(passPrefix() + ".blur.v", n + ".blur.v", layers, samplersOf(blurred)));
    std::vector<PlanInput> composeInputs{{"uColor", color_, colorSampler()},
                                         {"uDepth", depth_, depthSampler()}};
    for (const auto& in : samplersOf(layers)) composeInputs.push_back(in);
    addProgram({n + ".compose",
                kFullscreen,
                "post/dof_compose.frag",
                borders,
                defines,
                {},
                nearFar,
                key + " compose",
                n});
    plan_.passes.push_back(
        fullscreenPass(passPrefix() + ".compose", n + ".compose", {next}, composeInputs));
  }

  const Config& config_;
  const std::vector<const ShaderDef*>& active_;
  std::string color_, depth_, normals_;
  FramePlan& plan_;
  bool usedA_ = false;
  std::string current_;
  std::map<std::string, int> uses_;
};

}  // namespace

std::vector<const ShaderDef*> activePostEffects(const Config& config,
                                                std::vector<std::string>& skipped) {
  std::vector<const ShaderDef*> active;
  for (const auto& name : config.mapping.post_effects) {
    const ShaderDef* s = config.findShader(name);
    if (s->kind == ShaderKind::DofPost && !dofHasAnyLayer(std::get<DofProperties>(s->properties))) {
      skipped.push_back("\"" + s->name +
                        "\": TR1 = 0 and TR2 = 1 put the whole depth range in focus: no DoF "
                        "passes");
      continue;
    }
    if (s->kind == ShaderKind::SsaoPost && std::get<SsaoProperties>(s->properties).intensity == 0) {
      skipped.push_back("\"" + s->name +
                        "\": intensity 0 darkens nothing: no SSAO passes, no normal buffer");
      continue;
    }
    active.push_back(s);
  }
  return active;
}

void planPostEffects(const Config& config, const std::vector<const ShaderDef*>& active,
                     const std::string& sceneColor, const std::string& sceneDepth,
                     const std::string& normals, FramePlan& plan) {
  if (active.empty()) return;
  PostPlanner(config, active, sceneColor, sceneDepth, normals, plan).run();
}

}  // namespace jcf::plan
