#include "plan/post_effects.h"

#include "jcf/effects/gaussian.hpp"
#include "jcf/effects/glsl_format.hpp"
#include "jcf/effects/ssao_kernel.hpp"

namespace jcf::plan {
namespace {

using bundle::CullMode;
using bundle::Pass;
using bundle::PassKind;
using bundle::TargetFormat;

constexpr const char* kFullscreen = "post/fullscreen.vert";

float f(double v) { return static_cast<float>(v); }
std::uint32_t divisorOf(Resolution r) { return r == Resolution::Half ? 2u : 1u; }

Pass fullscreenPass(std::string name, std::string program, std::vector<std::string> colorTargets,
                    std::vector<bundle::PassInput> inputs) {
  Pass p;
  p.name = std::move(name);
  p.kind = PassKind::Fullscreen;
  p.program = std::move(program);
  p.colorTargets = std::move(colorTargets);
  p.inputs = std::move(inputs);
  p.depthTest = p.depthWrite = false;
  p.cull = CullMode::None;
  return p;
}

class PostPlanner {
 public:
  PostPlanner(const Config& config, std::string sceneColor, std::string sceneDepth,
              std::string normals, FramePlan& plan)
      : config_(config),
        color_(std::move(sceneColor)),
        depth_(std::move(sceneDepth)),
        normals_(std::move(normals)),
        plan_(plan) {}

  void run() {
    const auto& effects = config_.mapping.post_effects;
    std::vector<const ShaderDef*> active;
    for (const auto& name : effects) {
      const ShaderDef* s = config_.findShader(name);
      if (s->kind == ShaderKind::DofPost &&
          !dofHasAnyLayer(std::get<DofProperties>(s->properties))) {
        plan_.skipped.push_back("\"" + s->name +
                                "\": TR1 = 0 and TR2 = 1 put the whole depth range in focus: no "
                                "DoF passes");
        continue;
      }
      active.push_back(s);
    }
    for (std::size_t i = 0; i < active.size(); ++i) {
      std::string next = i + 1 == active.size() ? "output" : pingPong();
      if (active[i]->kind == ShaderKind::SsaoPost)
        planSsao(*active[i], next);
      else
        planDof(*active[i], next);
      color_ = next;
    }
    // A chain whose every effect was skipped still has to put the scene on screen.
    if (active.empty() && !effects.empty()) {
      addProgram(
          {"copy", kFullscreen, "post/copy.frag", {}, {}, {}, {}, "copy scene to output", ""});
      plan_.passes.push_back(fullscreenPass("copy", "copy", {"output"}, {{"uColor", color_}}));
    }
  }

 private:
  static bool dofHasAnyLayer(const DofProperties& d) { return d.layers[1] > 0 || d.layers[2] < 1; }

  std::string pingPong() {
    std::string name = usedA_ ? "post.b" : "post.a";
    usedA_ = !usedA_;
    addTarget({name, TargetFormat::Rgba8, 1, 0});
    return name;
  }

  void addTarget(bundle::Target t) {
    for (const auto& existing : plan_.targets)
      if (existing.name == t.name) return;
    plan_.targets.push_back(std::move(t));
  }

  void addProgram(variants::ProgramRequest r) {
    for (const auto& p : plan_.programs)
      if (p.name == r.name) return;
    plan_.programs.push_back(std::move(r));
  }

  // SSAO: occlusion into an R8 buffer, then blur + multiply into the colour (paper 4.2).
  void planSsao(const ShaderDef& shader, const std::string& next) {
    const auto& s = std::get<SsaoProperties>(shader.properties);
    const std::string& n = shader.name;
    std::string ao = n + ".ao";
    addTarget({ao, TargetFormat::R8, divisorOf(s.resolution), 0});
    addTarget({"noise", TargetFormat::Rgba8, 1, static_cast<std::uint32_t>(s.noise_size)});
    spirv::Defines defines{{"SSAO_KERNEL", effects::glslVec3List(effects::ssaoKernel(
                                               static_cast<std::uint32_t>(s.samples)))}};
    addProgram({n + ".occlusion",
                kFullscreen,
                "post/ssao.frag",
                {{0, config_.camera.orthographic},
                 {10, f(s.radius)},
                 {11, f(s.bias)},
                 {12, std::int32_t{s.noise_size}}},
                defines,
                {},
                {"uNearFar", "uProjScale"},
                "ssao " + std::to_string(s.samples) + " samples" +
                    (config_.camera.orthographic ? " ortho" : " persp"),
                n});
    plan_.passes.push_back(
        fullscreenPass(n + ".occlusion", n + ".occlusion", {ao},
                       {{"uDepth", depth_}, {"uNormal", normals_}, {"uNoise", "noise"}}));
    addProgram({n + ".apply",
                kFullscreen,
                "post/ssao_apply.frag",
                {{13, std::int32_t{s.blur}}, {14, f(s.intensity)}},
                {},
                {},
                {"uAoTexelSize"},
                "ssao apply, blur " + std::to_string(s.blur) + "x" + std::to_string(s.blur),
                n});
    plan_.passes.push_back(
        fullscreenPass(n + ".apply", n + ".apply", {next}, {{"uColor", color_}, {"uAo", ao}}));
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
    std::map<std::uint32_t, spirv::SpecValue> borders{{0, config_.camera.orthographic}};
    std::vector<std::string> layers, blurred;
    std::string key = "dof [" + shortestNumber(d.layers[0]) + ", " + shortestNumber(d.layers[1]) +
                      ", " + shortestNumber(d.layers[2]) + ", " + shortestNumber(d.layers[3]) + "]";
    auto taps = [divisor](double sigma) {
      return effects::glslTapList(effects::gaussianTaps(static_cast<float>(sigma / divisor), true));
    };
    if (hasNear) {
      borders[20] = f(d.layers[0]);
      borders[21] = f(d.layers[1]);
      layers.push_back(n + ".near");
      blurred.push_back(n + ".near.h");
      defines.push_back({"DOF_NEAR_TAPS", taps(d.near_blur)});
    } else {
      plan_.skipped.push_back("\"" + n +
                              "\": near layer and near transition have zero width (TR0 = TR1 = 0): "
                              "no near-layer target, separation or blur");
    }
    if (hasFar) {
      borders[22] = f(d.layers[2]);
      borders[23] = f(d.layers[3]);
      layers.push_back(n + ".far");
      blurred.push_back(n + ".far.h");
      defines.push_back({"DOF_FAR_TAPS", taps(d.far_blur)});
    } else {
      plan_.skipped.push_back("\"" + n +
                              "\": far layer has zero width (TR2 = TR3 = 1): no far-layer work");
    }
    for (const auto& t : layers) addTarget({t, TargetFormat::Rgba8, divisor, 0});
    for (const auto& t : blurred) addTarget({t, TargetFormat::Rgba8, divisor, 0});

    auto samplersOf = [&](const std::vector<std::string>& targets) {
      std::vector<bundle::PassInput> in;
      for (const auto& t : targets)
        in.push_back({t.find(".near") != std::string::npos ? "uNear" : "uFar", t});
      return in;
    };
    addProgram({n + ".separate",
                kFullscreen,
                "post/dof_separate.frag",
                borders,
                defines,
                {},
                {"uNearFar"},
                key + " separate",
                n});
    plan_.passes.push_back(fullscreenPass(n + ".separate", n + ".separate", layers,
                                          {{"uColor", color_}, {"uDepth", depth_}}));
    addProgram({n + ".blur.h",
                kFullscreen,
                "post/dof_blur.frag",
                {{24, false}},
                defines,
                {},
                {"uTexelSize"},
                key + " horizontal blur",
                n});
    plan_.passes.push_back(
        fullscreenPass(n + ".blur.h", n + ".blur.h", blurred, samplersOf(layers)));
    addProgram({n + ".blur.v",
                kFullscreen,
                "post/dof_blur.frag",
                {{24, true}},
                defines,
                {},
                {"uTexelSize"},
                key + " vertical blur",
                n});
    plan_.passes.push_back(
        fullscreenPass(n + ".blur.v", n + ".blur.v", layers, samplersOf(blurred)));
    std::vector<bundle::PassInput> composeInputs{{"uColor", color_}, {"uDepth", depth_}};
    for (const auto& in : samplersOf(layers)) composeInputs.push_back(in);
    addProgram({n + ".compose",
                kFullscreen,
                "post/dof_compose.frag",
                borders,
                defines,
                {},
                {"uNearFar"},
                key + " compose",
                n});
    plan_.passes.push_back(fullscreenPass(n + ".compose", n + ".compose", {next}, composeInputs));
  }

  const Config& config_;
  std::string color_, depth_, normals_;
  FramePlan& plan_;
  bool usedA_ = false;
};

}  // namespace

void planPostEffects(const Config& config, const std::string& sceneColor,
                     const std::string& sceneDepth, const std::string& normals, FramePlan& plan) {
  if (config.mapping.post_effects.empty()) return;
  PostPlanner(config, sceneColor, sceneDepth, normals, plan).run();
}

}  // namespace jcf::plan
