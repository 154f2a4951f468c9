#include "plan/post_effects.h"

#include <algorithm>
#include <map>
#include <set>

#include "jcf/effects/gaussian.hpp"
#include "jcf/effects/glsl_format.hpp"
#include "jcf/effects/ssao_kernel.hpp"

namespace jcf::plan {
namespace {

using bundle::TargetFormat;
using bundle::TargetRole;
using bundle::UniformMeaning;
using variants::FrameUniform;

float f(double v) { return static_cast<float>(v); }
std::uint32_t divisorOf(Resolution r) { return r == Resolution::Half ? 2u : 1u; }

bool dofHasAnyLayer(const DofProperties& d) { return d.layers[1] > 0 || d.layers[2] < 1; }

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
    measureReach();
    for (std::size_t i = 0; i < active_.size(); ++i) {
      const ShaderDef& effect = *active_[i];
      begin(effect);
      // DoF then SSAO: the occlusion reads only depth and normals, so it can run before the
      // DoF compose, and the compose darkens its own result (one full-screen pass less; the
      // same picture as the two passes, without the RGBA8 rounding between them).
      if (effect.kind == ShaderKind::DofPost && i + 1 < active_.size() &&
          active_[i + 1]->kind == ShaderKind::SsaoPost) {
        std::string next = i + 2 == active_.size() ? kOutputTarget : pingPong();
        DofLayers layers = planDofLayers(effect);
        begin(*active_[i + 1]);
        SsaoBuffer ao = planSsaoOcclusion(*active_[i + 1]);
        planDofCompose(layers, &ao, next);
        color_ = next;
        ++i;
        continue;
      }
      std::string next = i + 1 == active_.size() ? kOutputTarget : pingPong();
      if (effect.kind == ShaderKind::SsaoPost)
        planSsaoApply(planSsaoOcclusion(effect), next);
      else
        planDofCompose(planDofLayers(effect), nullptr, next);
      color_ = next;
    }
  }

 private:
  // Pass names are unique: an effect listed again gets "#2", "#3", ... (its programs and
  // targets are shared, the passes run one after the other).
  std::string passPrefix() const { return prefixOf(current_); }
  std::string prefixOf(const std::string& effect) const {
    int use = uses_.at(effect);
    return use == 1 ? effect : effect + "#" + std::to_string(use);
  }
  void begin(const ShaderDef& effect) {
    current_ = effect.name;
    ++uses_[current_];
  }

  // What the occlusion passes leave for the pass that darkens the colour.
  struct SsaoBuffer {
    std::string shader, prefix;  // JCF name, pass-name prefix
    std::string buffer;          // the (blurred) AO buffer the apply reads
    std::string texelOf;         // the AO buffer whose texel size the apply steps by
    std::int32_t applyTaps = 1;  // vertical taps left to the apply (1: one LINEAR fetch)
    float intensity = 1;
    float radius = 1;
  };
  // What the DoF layer passes leave for the compose.
  struct DofLayers {
    std::string shader, prefix, key;
    variants::Constants borders;
    spirv::Defines defines;
    std::vector<PlanInput> blurred;  // uNear, uBehind (with a near layer), uFar
    float reach = 0;                 // output pixels past the drawn sphere the layers spread
  };

  std::string pingPong() {
    std::string name = usedA_ ? "post.b" : "post.a";
    usedA_ = !usedA_;
    addTarget({name, TargetFormat::Srgba8, TargetRole::Rendered, 1, 0});
    return name;
  }

  // The first planned target of `target`'s size: the one whose texel size a bounded program
  // snaps to, so that programs alike but for the target they draw stay one program.
  std::string sizeTarget(const std::string& target) const {
    const PlanTarget* of = nullptr;
    for (const auto& t : plan_.targets)
      if (t.name == target) of = &t;
    if (!of || (of->sizeDivisor == 1 && of->fixedSize == 0)) return kOutputTarget;
    for (const auto& t : plan_.targets)
      if (t.sizeDivisor == of->sizeDivisor && t.fixedSize == of->fixedSize &&
          t.samples == of->samples)
        return t.name;
    return target;
  }

  void addTarget(PlanTarget t) {
    for (const auto& existing : plan_.targets)
      if (existing.name == t.name) return;
    plan_.targets.push_back(std::move(t));
  }

  // Every post program covers the drawn bounds, `growth` output pixels past them: how far its
  // result can differ from the background there (plan/frame_plan.h boundedPass). An effect
  // listed again shares its programs (measureReach gave them the larger reach); a name another
  // part of the plan took is made unique (plan::addProgram). Returns the name to draw with.
  std::string addProgram(variants::ProgramRequest r, float growth, const std::string& target,
                         std::uint32_t divisor) {
    if (auto own = programNames_.find(r.name); own != programNames_.end()) return own->second;
    const std::string requested = r.name;
    makeBounded(r, kBoundsMargin + growth, config_.camera.orthographic, sizeTarget(target),
                divisor);
    return programNames_[requested] = plan::addProgram(plan_, std::move(r));
  }

  // How far past the drawn sphere, in output pixels, one direction of a DoF's blur moves a
  // colour: its Gaussian's radius in layer texels, plus the texel the half-resolution layers'
  // sampling adds.
  static float dofBlurReach(const DofProperties& d) {
    const std::uint32_t divisor = divisorOf(d.resolution);
    float texels = 0;
    auto reach = [&](double sigma) {
      auto w = effects::gaussianWeights(static_cast<float>(sigma / divisor));
      texels = std::max(texels, static_cast<float>(w.size()));  // radius + 1
    };
    if (d.layers[1] > 0) reach(d.near_blur);
    if (d.layers[2] < 1) reach(d.far_blur);
    return texels * static_cast<float>(divisor);
  }
  // The reach of the colour each effect reads: what the DoFs before it in the chain spread
  // (an effect listed twice shares its programs, so it takes the larger).
  void measureReach() {
    float reach = 0;
    for (const ShaderDef* effect : active_) {
      float& in = incomingReach_[effect->name];
      in = std::max(in, reach);
      if (effect->kind == ShaderKind::DofPost)
        reach += 2 * dofBlurReach(std::get<DofProperties>(effect->properties));
    }
  }

  // What each colour target holds where a bounded pass draws nothing: an AO buffer no surface
  // (packed depth 0, the far plane; no occlusion), a near layer nothing, the colours and the
  // other layers the background.
  bundle::ColorClear emptyValue(const std::string& target) const {
    return transparentWhenEmpty_.count(target) ? bundle::ColorClear::Transparent
                                               : bundle::ColorClear::Background;
  }
  PlanPass bounded(std::string name, std::string program, const std::vector<std::string>& targets,
                   std::vector<PlanInput> inputs) const {
    std::vector<PlanAttachment> attachments;
    for (const auto& t : targets) attachments.push_back({t, emptyValue(t)});
    return boundedPass(std::move(name), std::move(program), std::move(attachments),
                       std::move(inputs));
  }

  // SSAO: occlusion into the AO buffer, then the blur and the multiply into the colour of the
  // pixels that have a surface (paper 4.2). With a blur the AO buffer is RGBA8 and carries the
  // packed depth and normal the depth- and normal-aware blur compares (NEAREST: packed values do
  // not filter); without one it is R8. The blur is separable: a horizontal pass into an RGBA8
  // buffer of the AO buffer's size, then the vertical taps, 2B fetches per pixel instead of
  // B^2. At full resolution the apply takes the vertical taps (and reads the background from
  // the packed depth, not uDepth); at half resolution a second half-resolution pass does (a
  // quarter of the fetches, into R8) and the apply upsamples with one LINEAR fetch.
  SsaoBuffer planSsaoOcclusion(const ShaderDef& shader) {
    const auto& s = std::get<SsaoProperties>(shader.properties);
    const std::string& n = shader.name;
    const std::uint32_t divisor = divisorOf(s.resolution);
    SsaoBuffer out{n, passPrefix(), n + ".ao", n + ".ao", 1, f(s.intensity), f(s.radius)};
    std::string ao = n + ".ao";
    transparentWhenEmpty_.insert({ao, n + ".ao.h", n + ".ao.hv"});
    const bool blurred = s.blur > 1;
    addTarget(
        {ao, blurred ? TargetFormat::Rgba8 : TargetFormat::R8, TargetRole::Rendered, divisor, 0});
    addTarget({"noise", TargetFormat::Rgba8, TargetRole::NoiseData, 1,
               static_cast<std::uint32_t>(s.noise_size)});
    spirv::Defines defines{{"SSAO_KERNEL", effects::glslVec3List(effects::ssaoKernel(
                                               static_cast<std::uint32_t>(s.samples)))}};
    const std::string occlusion =
        addProgram({n + ".occlusion",
                    kBoundsVertex,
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
                    n},
                   0, ao, divisor);
    plan_.passes.push_back(bounded(passPrefix() + ".occlusion", occlusion, {ao},
                                   {{"uDepth", depth_, depthSampler()},
                                    {"uNormal", normals_, colorSampler()},
                                    {"uNoise", "noise", noiseSampler()}}));
    if (s.blur <= 1) {
      plan_.skipped.push_back("\"" + n + "\" blur " + std::to_string(s.blur) + ": no AO blur taps");
      return out;
    }
    auto blurPass = [&](bool vertical, const std::string& from, const std::string& to) {
      // Along x the depth and normal codes go on to the vertical taps; the half-resolution
      // vertical pass leaves the apply only the AO to upsample.
      addTarget({to, vertical ? TargetFormat::R8 : TargetFormat::Rgba8, TargetRole::Rendered,
                 divisor, 0});
      const std::string program =
          addProgram({n + (vertical ? ".blur.v" : ".blur"),
                      kBoundsVertex,
                      "post/ssao_blur.frag",
                      {{"SSAO_RADIUS", f(s.radius)},
                       {"SSAO_BLUR", std::int32_t{s.blur}},
                       {"SSAO_BLUR_VERTICAL", vertical}},
                      {},
                      {},
                      {{"uAoTexelSize", UniformMeaning::TexelSize, ao, 0},
                       {"uNearFar", UniformMeaning::NearFar, "", 0}},
                      std::string("ssao ") + (vertical ? "vertical" : "horizontal") + " blur " +
                          std::to_string(s.blur),
                      n},
                     0, to, divisor);
      plan_.passes.push_back(bounded(passPrefix() + (vertical ? ".blur.v" : ".blur"), program, {to},
                                     {{"uAo", from, pixelSampler()}}));
    };
    blurPass(false, ao, n + ".ao.h");
    out.buffer = n + ".ao.h";
    if (s.resolution == Resolution::Half) {
      blurPass(true, n + ".ao.h", n + ".ao.hv");
      out.buffer = n + ".ao.hv";
    } else {
      out.applyTaps = s.blur;
    }
    return out;
  }

  // The apply's constants, uniforms and AO input (ssao_apply.frag, or dof_compose.frag with
  // DOF_SSAO_APPLY).
  static variants::Constants applyConstants(const SsaoBuffer& ao) {
    return {
        {"SSAO_RADIUS", ao.radius}, {"SSAO_BLUR", ao.applyTaps}, {"SSAO_INTENSITY", ao.intensity}};
  }
  static std::string applyKey(const SsaoBuffer& ao) {
    return ao.applyTaps > 1 ? "ssao apply, vertical blur " + std::to_string(ao.applyTaps)
                            : std::string("ssao apply");
  }
  // The apply's vertical taps read packed depth: NEAREST; the half-resolution upsample LINEAR.
  static bundle::SamplerState aoSampler(const SsaoBuffer& ao) {
    return ao.applyTaps > 1 ? pixelSampler() : colorSampler();
  }
  static FrameUniform applyTexel(const SsaoBuffer& ao) {
    return {"uAoTexelSize", UniformMeaning::TexelSize, ao.texelOf, 0};
  }
  // ssao_apply.frag's uniforms: the texel size, and near/far for the taps' depth.
  static std::vector<FrameUniform> applyUniforms(const SsaoBuffer& ao) {
    std::vector<FrameUniform> u{applyTexel(ao)};
    if (ao.applyTaps > 1) u.push_back({"uNearFar", UniformMeaning::NearFar, "", 0});
    return u;
  }

  // A pass that writes the colour: into the output (RGBA8, display values) it encodes; into an
  // intermediate (sRGB storage) it writes light and the target encodes.
  static void setOutputEncoding(const std::string& next, std::string& program,
                                variants::Constants& constants, std::string& key) {
    if (next == kOutputTarget) return;
    program += ".linear";
    constants["LINEAR_OUTPUT"] = true;
    key += " linear";
  }

  void planSsaoApply(const SsaoBuffer& ao, const std::string& next) {
    std::string program = ao.shader + ".apply", key = applyKey(ao);
    variants::Constants constants = applyConstants(ao);
    setOutputEncoding(next, program, constants, key);
    program = addProgram({program,
                          kBoundsVertex,
                          "post/ssao_apply.frag",
                          constants,
                          {},
                          {},
                          applyUniforms(ao),
                          key,
                          ao.shader},
                         incomingReach_.at(ao.shader), next, 1);
    // With the vertical taps the AO buffer's depth tells the background: no uDepth.
    std::vector<PlanInput> inputs{{"uColor", color_, pixelSampler()}};
    if (ao.applyTaps <= 1) inputs.push_back({"uDepth", depth_, depthSampler()});
    inputs.push_back({"uAo", ao.buffer, aoSampler(ao)});
    plan_.passes.push_back(bounded(ao.prefix + ".apply", program, {next}, std::move(inputs)));
  }

  // DoF: separate near/far layers, separable Gaussian (two passes), compose (paper 4.3). With
  // a near layer, its complement ("behind") is separated and blurred with the near kernel too:
  // the compose shows it through the blurred near layer's rim, where the pinhole image has
  // the near layer itself.
  DofLayers planDofLayers(const ShaderDef& shader) {
    const auto& d = std::get<DofProperties>(shader.properties);
    const std::string& n = shader.name;
    bool hasNear = d.layers[1] > 0;
    bool hasFar = d.layers[2] < 1;
    std::uint32_t divisor = divisorOf(d.resolution);
    const float reach = dofBlurReach(d);  // each blur direction's
    transparentWhenEmpty_.insert({n + ".near", n + ".near.h"});
    spirv::Defines defines{{"DOF_HAS_NEAR", hasNear ? "1" : "0"},
                           {"DOF_HAS_FAR", hasFar ? "1" : "0"}};
    variants::Constants borders{{"ORTHOGRAPHIC", config_.camera.orthographic}};
    // One blurred layer: its sampler, the target separate and blur.v write, blur.h's target.
    struct Layer {
      std::string sampler, target, horizontal;
    };
    std::vector<Layer> layers;  // in the shaders' output locations: near, behind, far
    std::string key = "dof [" + shortestNumber(d.layers[0]) + ", " + shortestNumber(d.layers[1]) +
                      ", " + shortestNumber(d.layers[2]) + ", " + shortestNumber(d.layers[3]) + "]";
    auto taps = [divisor](double sigma) {
      return effects::glslTapList(effects::gaussianTaps(static_cast<float>(sigma / divisor), true));
    };
    if (hasNear) {
      borders["DOF_TR0"] = f(d.layers[0]);
      borders["DOF_TR1"] = f(d.layers[1]);
      layers.push_back({"uNear", n + ".near", n + ".near.h"});
      layers.push_back({"uBehind", n + ".behind", n + ".behind.h"});
      defines.push_back({"DOF_NEAR_TAPS", taps(d.near_blur)});
    } else {
      plan_.skipped.push_back("\"" + n +
                              "\": near layer and near transition have zero width (TR0 = TR1 = 0): "
                              "no near-layer target, separation or blur");
    }
    if (hasFar) {
      borders["DOF_TR2"] = f(d.layers[2]);
      borders["DOF_TR3"] = f(d.layers[3]);
      layers.push_back({"uFar", n + ".far", n + ".far.h"});
      defines.push_back({"DOF_FAR_TAPS", taps(d.far_blur)});
    } else {
      plan_.skipped.push_back("\"" + n +
                              "\": far layer has zero width (TR2 = TR3 = 1): no far-layer work");
    }
    std::vector<std::string> targets, horizontal;
    std::vector<PlanInput> fromTargets, fromHorizontal;
    for (const auto& l : layers) {
      targets.push_back(l.target);
      horizontal.push_back(l.horizontal);
      fromTargets.push_back({l.sampler, l.target, colorSampler()});
      fromHorizontal.push_back({l.sampler, l.horizontal, colorSampler()});
    }
    // sRGB storage: the blurs fetch light and average it, as a lens does.
    for (const auto& t : targets)
      addTarget({t, TargetFormat::Srgba8, TargetRole::Rendered, divisor, 0});
    for (const auto& t : horizontal)
      addTarget({t, TargetFormat::Srgba8, TargetRole::Rendered, divisor, 0});

    const std::vector<FrameUniform> nearFar{{"uNearFar", UniformMeaning::NearFar, "", 0}};
    // Both blur directions step by the texels of the layer buffers they write.
    const std::vector<FrameUniform> texel{
        {"uTexelSize", UniformMeaning::TexelSize, horizontal.front(), 0}};
    const std::string separate = addProgram({n + ".separate",
                                             kBoundsVertex,
                                             "post/dof_separate.frag",
                                             borders,
                                             defines,
                                             {},
                                             nearFar,
                                             key + " separate",
                                             n},
                                            incomingReach_.at(n), targets.front(), divisor);
    plan_.passes.push_back(
        bounded(passPrefix() + ".separate", separate, targets,
                {{"uColor", color_, colorSampler()}, {"uDepth", depth_, depthSampler()}}));
    const std::string blurH = addProgram({n + ".blur.h",
                                          kBoundsVertex,
                                          "post/dof_blur.frag",
                                          {{"DOF_VERTICAL", false}},
                                          defines,
                                          {},
                                          texel,
                                          key + " horizontal blur",
                                          n},
                                         incomingReach_.at(n) + reach, horizontal.front(), divisor);
    plan_.passes.push_back(bounded(passPrefix() + ".blur.h", blurH, horizontal, fromTargets));
    const std::string blurV =
        addProgram({n + ".blur.v",
                    kBoundsVertex,
                    "post/dof_blur.frag",
                    {{"DOF_VERTICAL", true}},
                    defines,
                    {},
                    texel,
                    key + " vertical blur",
                    n},
                   incomingReach_.at(n) + 2 * reach, targets.front(), divisor);
    plan_.passes.push_back(bounded(passPrefix() + ".blur.v", blurV, targets, fromHorizontal));
    return {n, passPrefix(), key, borders, defines, fromTargets, incomingReach_.at(n) + 2 * reach};
  }

  // The compose (dof_compose.frag) writes the frame colour; with `ao` it also darkens it.
  void planDofCompose(const DofLayers& dof, const SsaoBuffer* ao, const std::string& next) {
    std::vector<PlanInput> inputs{{"uColor", color_, pixelSampler()},
                                  {"uDepth", depth_, depthSampler()}};
    for (const auto& in : dof.blurred) inputs.push_back(in);
    std::vector<FrameUniform> uniforms{{"uNearFar", UniformMeaning::NearFar, "", 0}};
    variants::Constants constants = dof.borders;
    spirv::Defines defines = dof.defines;
    std::string program = dof.shader + ".compose", pass = dof.prefix + ".compose";
    std::string key = dof.key + " compose", owner = dof.shader;
    const float growth = dof.reach;
    if (ao) {
      program += "+" + ao->shader + ".apply";
      pass += "+" + ao->prefix + ".apply";
      key += " + " + applyKey(*ao);
      owner = ao->shader;  // the occlusion taps are most of its cost
      defines.push_back({"DOF_SSAO_APPLY", "1"});
      for (const auto& [name, value] : applyConstants(*ao)) constants[name] = value;
      uniforms.push_back(applyTexel(*ao));
      inputs.push_back({"uAo", ao->buffer, aoSampler(*ao)});
    }
    setOutputEncoding(next, program, constants, key);
    program = addProgram({program,
                          kBoundsVertex,
                          "post/dof_compose.frag",
                          constants,
                          defines,
                          {},
                          uniforms,
                          key,
                          owner},
                         growth, next, 1);
    plan_.passes.push_back(bounded(pass, program, {next}, inputs));
  }

  const Config& config_;
  const std::vector<const ShaderDef*>& active_;
  std::string color_, depth_, normals_;
  FramePlan& plan_;
  bool usedA_ = false;
  std::string current_;
  std::map<std::string, int> uses_;
  std::map<std::string, float> incomingReach_;       // by effect name (measureReach)
  std::map<std::string, std::string> programNames_;  // requested -> the plan's name
  std::set<std::string> transparentWhenEmpty_;       // targets whose empty value is (0, 0, 0, 0)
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
