#include <algorithm>
#include <charconv>
#include <cmath>

#include "plan/depth_format.h"
#include "plan/frame_plan.h"
#include "plan/hull_reach.h"
#include "plan/post_effects.h"
#include "plan/surface_constants.h"

namespace jcf::plan {
namespace {

using bundle::ColorClear;
using bundle::CullMode;
using bundle::DrawObject;
using bundle::PassKind;
using bundle::TargetFormat;
using bundle::TargetRole;
using bundle::UniformMeaning;
using variants::FrameUniform;

std::string vertexShaderFor(std::string_view object) {
  return object == "connector" ? "surface/connector.vert" : "surface/atom.vert";
}

DrawObject drawObject(std::string_view object) {
  return object == "connector" ? DrawObject::Connectors : DrawObject::Atoms;
}

std::vector<FrameUniform> cameraUniforms() {
  return {{"uModelView", UniformMeaning::ModelView, "", 0},
          {"uProj", UniformMeaning::Projection, "", 0}};
}

std::string describeLights(const Config& config) {
  std::string out;
  for (std::size_t i = 0; i < config.lights.size(); ++i) {
    const Light& l = config.lights[i];
    out += " L" + std::to_string(i) + "=" + std::string(toString(l.type)) +
           (l.movable ? "/movable" : "/baked");
    if (castsShadow(l))
      out += "/shadow-" + std::string(toString(l.shadow)) + "/map" +
             std::to_string(shadowMapSize(l)) +
             (l.shadow == ShadowType::Soft ? "/taps" + std::to_string(l.shadow_taps) : "");
  }
  return out;
}

class Planner {
 public:
  explicit Planner(const Config& config) : config_(config) {}

  FramePlan run() {
    for (const auto& s : config_.shaders)
      if (!s.used)
        plan_.skipped.push_back("shader \"" + s.name + "\" (" + std::string(toString(s.kind)) +
                                ") is never used: not compiled");
    plan_.targets.push_back({kOutputTarget, TargetFormat::Rgba8, TargetRole::Output, 1, 0});
    activeEffects_ = activePostEffects(config_, plan_.skipped);
    planShadows();
    planSurfaces();
    planPostEffects(config_, activeEffects_, sceneColor_, sceneDepth_, normalTarget_, plan_);
    return std::move(plan_);
  }

 private:
  bool anyPost() const { return !activeEffects_.empty(); }

  bool postNeedsNormals() const {
    for (const ShaderDef* effect : activeEffects_)
      if (effect->kind == ShaderKind::SsaoPost) return true;
    return false;
  }

  std::string addProgram(variants::ProgramRequest request) {
    return plan::addProgram(plan_, std::move(request));
  }

  // One depth-only pass per shadow-casting light and drawn object, before everything else.
  void planShadows() {
    bool any = false;
    for (std::size_t slot = 0; slot < config_.lights.size(); ++slot) {
      const Light& light = config_.lights[slot];
      if (light.shadow != ShadowType::None && !castsShadow(light))
        plan_.skipped.push_back("light " + std::to_string(slot) +
                                ": shadow strength 0 darkens nothing: no shadow map, no pass");
      if (!castsShadow(light)) continue;
      any = true;
      std::string target = "shadow" + std::to_string(slot);
      plan_.targets.push_back(
          {target, shadowMapFormat(light), TargetRole::Rendered, 1, shadowMapSize(light)});
      bool orthographic = light.type == LightType::Directional;
      bool first = true;
      for (const auto& m : config_.mapping.objects) {
        std::string program = m.object + (orthographic ? ".shadow.ortho" : ".shadow.persp");
        // From an orthographic light a bond's outline is a rectangle: one quad covers it, two
        // triangles where the box sets up twelve (the pass is geometry-bound on llvmpipe).
        const bool quads = orthographic && m.object == "connector";
        spirv::Defines defines;
        if (quads) defines.push_back({"CONNECTOR_QUAD", "1"});
        const std::string programName =
            addProgram({program,
                        vertexShaderFor(m.object),
                        "surface/surface.frag",
                        depthConstants(m.object, orthographic),
                        defines,
                        {},
                        cameraUniforms(),
                        m.object + " depth only, " +
                            (orthographic ? "orthographic" : "perspective") + " light",
                        ""});
        PlanPass pass;
        pass.name = target + "." + m.object;
        pass.kind = PassKind::Shadow;
        pass.program = programName;
        pass.object = quads ? DrawObject::ConnectorQuads : drawObject(m.object);
        pass.depthTarget = target;
        pass.clearDepth = first;
        pass.cull = m.object == "connector" && !quads ? CullMode::Back : CullMode::None;
        pass.lightSlot = static_cast<std::int32_t>(slot);
        plan_.passes.push_back(pass);
        first = false;
      }
    }
    if (!any) plan_.skipped.push_back("no light casts a shadow: no shadow maps, no shadow code");
  }

  // Where the surfaces draw and what the post effects (or the output) then read. Without
  // MSAA they are the same targets; with it the surfaces draw into multisampled ones that a
  // resolve pass averages into the textures the post effects sample. Every colour target but
  // the output is sRGB storage, so the resolve, the blurs and the darkening average and
  // multiply light; the output is RGBA8 holding display values (what an app reads or blits):
  // single-sampled surfaces without post effects encode into it themselves, a multisampled
  // frame without post effects ends with a present pass that does (docs/accuracy.md "Colour
  // encoding").
  void planSceneTargets(bool post, bool normals) {
    const std::uint32_t samples = msaaSamples(config_);
    auto add = [&](const std::string& name, TargetFormat format, std::uint32_t n) {
      plan_.targets.push_back({name, format, TargetRole::Rendered, 1, 0, n});
    };
    if (linearScene()) {
      sceneColor_ = "scene.color";
      add(sceneColor_, TargetFormat::Srgba8, 1);
    }
    if (post) {
      sceneDepth_ = "scene.depth";
      add(sceneDepth_, sceneDepthFormat(config_.camera), 1);
      if (normals) {
        normalTarget_ = "scene.normal";
        add(normalTarget_, TargetFormat::Rgba8, 1);
      } else {
        plan_.skipped.push_back("no post effect reads normals: no normal buffer");
      }
    } else if (samples == 1) {
      sceneColor_ = kOutputTarget;
      plan_.skipped.push_back(
          "no post effect changes the picture: surfaces draw straight into the output, no extra "
          "render targets");
    } else {
      plan_.skipped.push_back(
          "no post effect changes the picture: the resolve averages light into scene.color and "
          "one present pass encodes it into the output");
    }
    drawColor_ = sceneColor_;
    // Multisampled, the surfaces draw colour only: the post effects' depth and normals come
    // from the single-sampled geometry prepass (planGeometry).
    drawNormal_ = samples == 1 ? normalTarget_ : "";
    drawDepth_ = post ? sceneDepth_ : kOutputDepthTarget;
    if (samples == 1) {
      if (!post) add(drawDepth_, TargetFormat::Depth24, 1);
      plan_.skipped.push_back("camera msaa 1: single-sampled surfaces, no resolve");
      return;
    }
    drawColor_ = "msaa.color";
    drawDepth_ = "msaa.depth";
    add(drawColor_, TargetFormat::Srgba8, samples);
    add(drawDepth_, TargetFormat::Depth24, samples);
  }

  // Post effects under MSAA read single-sampled depth (and normals): one prepass draws them
  // from the camera, with the surfaces' own ray casts and no lighting, where resolving them
  // would store every sample of a multisampled depth (and normal) buffer and read it all back.
  bool geometryPrepass() const { return anyPost() && msaaSamples(config_) > 1; }

  // The geometry prepass: every surface and hull draw of the frame, in the same order, into the
  // scene depth (and normal) textures; the first clears them.
  void planGeometry(bool normals) {
    bool first = true;
    for (const auto& m : config_.mapping.objects) {
      const ShaderDef& shader = *config_.findShader(m.shader);
      addGeometryPass(m.object, m.object, normals, 0.0, first);
      first = false;
      if (shader.kind != ShaderKind::Toon) continue;
      const double hullSize = std::get<ToonProperties>(shader.properties).hull_size;
      if (hullSize > 0)
        addGeometryPass(m.object, m.object + "." + shader.name, normals, hullSize, false);
    }
  }

  void addGeometryPass(const std::string& object, const std::string& stem, bool normals,
                       double hullSize, bool first) {
    const bool hull = hullSize > 0;
    const std::string program = stem + (hull ? ".hull" : "") + (normals ? ".geometry" : ".depth") +
                                (config_.camera.orthographic ? ".ortho" : ".persp");
    const std::string programName =
        addProgram({program,
                    vertexShaderFor(object),
                    "surface/surface.frag",
                    geometryConstants(config_, object, normals, hullSize),
                    {},
                    {},
                    cameraUniforms(),
                    object + (hull ? " inverted hull " + shortestNumber(hullSize) : std::string()) +
                        (normals ? " depth + normal" : " depth only") + " from the camera",
                    ""});
    PlanPass pass;
    pass.name = object + (hull ? ".hull" : "") + ".geometry";
    pass.kind = hull ? PassKind::Hull : PassKind::Surface;
    pass.program = programName;
    pass.object = drawObject(object);
    if (normals)
      pass.colorTargets = {{normalTarget_, first ? ColorClear::Transparent : ColorClear::Keep}};
    pass.depthTarget = sceneDepth_;
    pass.clearDepth = first;
    pass.cull = object == "connector" ? (hull ? CullMode::Front : CullMode::Back) : CullMode::None;
    if (hull) pass.outsideReach = hullReach(pass.object, hullSize);
    plan_.passes.push_back(pass);
  }

  // After the last surface draw: the multisampled colour into the texture read next (the post
  // effects' depth and normals come from the geometry prepass). Its alpha is averaged
  // coverage: every pass that reads it writes alpha 1 (present, the post effects' last pass).
  void planResolve() {
    if (msaaSamples(config_) == 1) return;
    PlanPass pass;
    pass.name = "msaa.resolve";
    pass.kind = PassKind::Resolve;
    pass.resolves.push_back({drawColor_, sceneColor_});
    plan_.passes.push_back(pass);
  }

  // Surfaces write light into sRGB storage, or display values straight into the output.
  bool linearScene() const { return anyPost() || msaaSamples(config_) > 1; }

  // A multisampled frame without post effects: its resolved light encoded into the output.
  void planPresent() {
    if (anyPost() || !linearScene()) return;
    variants::ProgramRequest present{
        "present", kBoundsVertex, "post/present.frag", {}, {}, {}, {}, "present (sRGB encode)", ""};
    // Past the drawn sphere the resolved light is the background, which the clear encodes.
    makeBounded(present, kBoundsMargin, config_.camera.orthographic, kOutputTarget, 1);
    const std::string program = addProgram(std::move(present));
    plan_.passes.push_back(boundedPass("present", program,
                                       {{kOutputTarget, bundle::ColorClear::Background}},
                                       {{"uColor", sceneColor_, pixelSampler()}}));
  }

  void planSurfaces() {
    bool post = anyPost();
    bool normals = post && postNeedsNormals();
    planSceneTargets(post, normals);
    if (geometryPrepass()) planGeometry(normals);
    // Under MSAA the prepass writes the normals; single-sampled surfaces write their own.
    surfaceNormals_ = normals && !geometryPrepass();
    const bool surfaceNormals = surfaceNormals_;
    bool first = true;
    for (const auto& m : config_.mapping.objects) {
      const ShaderDef& shader = *config_.findShader(m.shader);
      std::string program = m.object + "." + shader.name;
      const std::string programName =
          addProgram({program,
                      vertexShaderFor(m.object),
                      "surface/surface.frag",
                      surfaceConstants(config_, m.object, shader, SurfacePassMode::Colour,
                                       surfaceNormals, linearScene()),
                      {},
                      {},
                      frameUniforms(),
                      surfaceKey(m.object, shader, surfaceNormals),
                      shader.name});
      PlanPass pass;
      pass.name = m.object;
      pass.kind = PassKind::Surface;
      pass.program = programName;
      pass.object = drawObject(m.object);
      // The first draw clears: the colour to the background, the normal to alpha 0, which
      // marks "no surface" for the post passes (shader_src/post/README.md).
      pass.colorTargets = {{drawColor_, first ? ColorClear::Background : ColorClear::Keep}};
      if (surfaceNormals)
        pass.colorTargets.push_back(
            {drawNormal_, first ? ColorClear::Transparent : ColorClear::Keep});
      pass.depthTarget = drawDepth_;
      pass.clearDepth = first;
      pass.cull = m.object == "connector" ? CullMode::Back : CullMode::None;
      pass.alphaToCoverage = msaaSamples(config_) > 1;
      addShadowInputs(pass);
      plan_.passes.push_back(pass);
      first = false;
      planHull(m.object, shader);
    }
    planResolve();
    planPresent();
  }

  void addShadowInputs(PlanPass& pass) const {
    for (std::size_t slot = 0; slot < config_.lights.size(); ++slot)
      if (castsShadow(config_.lights[slot]))
        pass.inputs.push_back({"uShadowMap" + std::to_string(slot), "shadow" + std::to_string(slot),
                               shadowSampler()});
  }

  // The inverted hull: the object's enlarged back faces in the outline colour, depth-tested
  // against the surfaces so only the rim shows.
  void planHull(const std::string& object, const ShaderDef& shader) {
    if (shader.kind != ShaderKind::Toon) return;
    const auto& toon = std::get<ToonProperties>(shader.properties);
    if (toon.hull_size == 0.0) {
      plan_.skipped.push_back("\"" + shader.name + "\" hull_size 0: no hull pass for " + object);
      return;
    }
    std::string program = object + "." + shader.name + ".hull";
    const std::string programName = addProgram(
        {program,
         vertexShaderFor(object),
         "surface/surface.frag",
         surfaceConstants(config_, object, shader, SurfacePassMode::Hull, surfaceNormals_,
                          linearScene()),
         {},
         {},
         cameraUniforms(),
         object + " inverted hull, size " + shortestNumber(toon.hull_size) +
             (surfaceNormals_ ? " +normals" : "") + (msaaSamples(config_) > 1 ? " +coverage" : "") +
             (linearScene() ? " linear" : ""),
         shader.name});
    PlanPass pass;
    pass.name = object + ".hull";
    pass.kind = PassKind::Hull;
    pass.program = programName;
    pass.object = drawObject(object);
    pass.colorTargets = {{drawColor_, ColorClear::Keep}};
    // With the surfaces' normals attached too: one framebuffer, one render pass for all draws.
    if (surfaceNormals_) pass.colorTargets.push_back({drawNormal_, ColorClear::Keep});
    pass.depthTarget = drawDepth_;
    pass.alphaToCoverage = msaaSamples(config_) > 1;
    // Front faces culled, back faces drawn (the paper's hull method); sphere impostor quads
    // face the camera, so for atoms the "back face" is chosen in the fragment shader instead.
    pass.cull = object == "connector" ? CullMode::Front : CullMode::None;
    pass.outsideReach = hullReach(pass.object, toon.hull_size);
    plan_.passes.push_back(pass);
  }

  std::vector<FrameUniform> frameUniforms() const {
    std::vector<FrameUniform> u = cameraUniforms();
    u.push_back({"uFrame", UniformMeaning::MoleculeFrame, "", 0});
    for (std::size_t slot = 0; slot < config_.lights.size(); ++slot) {
      std::string i = std::to_string(slot);
      auto s = static_cast<std::uint32_t>(slot);
      if (config_.lights[slot].movable) {
        u.push_back({"uLight" + i + "Position", UniformMeaning::LightPosition, "", s});
        u.push_back({"uLight" + i + "Color", UniformMeaning::LightColor, "", s});
      }
      if (castsShadow(config_.lights[slot]))
        u.push_back({"uShadowMatrix" + i, UniformMeaning::ShadowMatrix, "", s});
    }
    return u;
  }

  std::string surfaceKey(const std::string& object, const ShaderDef& shader, bool normals) const {
    std::string key = object + " " + std::string(toString(shader.kind)) + " \"" + shader.name +
                      "\"" + (config_.camera.orthographic ? " ortho" : " persp");
    if (normals) key += " +normals";
    if (msaaSamples(config_) > 1) key += " +coverage";
    if (linearScene()) key += " linear";
    return key + describeLights(config_);
  }

  const Config& config_;
  FramePlan plan_;
  std::vector<const ShaderDef*> activeEffects_;
  // What the post effects read, and what the surfaces draw into (differ with MSAA).
  std::string sceneColor_, sceneDepth_, normalTarget_;
  std::string drawColor_, drawDepth_, drawNormal_;
  bool surfaceNormals_ = false;  // the surface (and hull) draws write the normal target
};

}  // namespace

PlanPass boundedPass(std::string name, std::string program,
                     std::vector<PlanAttachment> colorTargets, std::vector<PlanInput> inputs) {
  PlanPass p;
  p.name = std::move(name);
  p.kind = PassKind::Fullscreen;
  p.program = std::move(program);
  p.object = bundle::DrawObject::DrawnBounds;
  p.colorTargets = std::move(colorTargets);
  p.inputs = std::move(inputs);
  p.depthTest = p.depthWrite = false;
  p.cull = CullMode::None;
  return p;
}

void makeBounded(variants::ProgramRequest& program, float growth, bool orthographic,
                 const std::string& target, std::uint32_t divisor) {
  // In the target's own pixels, rounded up.
  const float texels = std::ceil(growth / static_cast<float>(divisor));
  program.vertexShader = kBoundsVertex;
  program.constants["BOUNDS_GROWTH"] = texels;
  program.constants["ORTHOGRAPHIC"] = orthographic;
  program.frameUniforms.push_back({"uDrawnSphere", bundle::UniformMeaning::DrawnSphere, "", 0});
  program.frameUniforms.push_back({"uProj", bundle::UniformMeaning::Projection, "", 0});
  program.frameUniforms.push_back({"uTargetTexel", bundle::UniformMeaning::TexelSize, target, 0});
  program.variantKey += ", drawn bounds + " + shortestNumber(texels) + " texels";
}

bundle::SamplerState colorSampler() {
  return {bundle::Filter::Linear, bundle::Wrap::ClampToEdge, bundle::DepthCompare::None};
}
bundle::SamplerState depthSampler() {
  return {bundle::Filter::Nearest, bundle::Wrap::ClampToEdge, bundle::DepthCompare::None};
}
bundle::SamplerState pixelSampler() {
  return {bundle::Filter::Nearest, bundle::Wrap::ClampToEdge, bundle::DepthCompare::None};
}
bundle::SamplerState shadowSampler() {
  return {bundle::Filter::Linear, bundle::Wrap::ClampToEdge, bundle::DepthCompare::LessOrEqual};
}
bundle::SamplerState noiseSampler() {
  return {bundle::Filter::Nearest, bundle::Wrap::Repeat, bundle::DepthCompare::None};
}

FramePlan planFrame(const Config& config) { return Planner(config).run(); }

std::string addProgram(FramePlan& plan, variants::ProgramRequest request) {
  auto same = [&](const variants::ProgramRequest& p) {
    return p.vertexShader == request.vertexShader && p.fragmentShader == request.fragmentShader &&
           p.variantKey == request.variantKey;
  };
  const std::string base = request.name;
  for (int use = 2;; ++use) {
    auto it =
        std::find_if(plan.programs.begin(), plan.programs.end(),
                     [&](const variants::ProgramRequest& p) { return p.name == request.name; });
    if (it == plan.programs.end()) break;
    if (same(*it)) return request.name;
    request.name = base + "#" + std::to_string(use);
  }
  plan.programs.push_back(std::move(request));
  return plan.programs.back().name;
}

}  // namespace jcf::plan
