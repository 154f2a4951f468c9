// checkExecutable: walks the passes in order with what has been written so far.
#include "jcf/bundle/executable.h"

#include <map>
#include <set>
#include <string>

#include "jcf/bundle/pass_queries.h"
#include "jcf/bundle/vertex_layout.h"

namespace jcf::bundle {
namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }
std::string n(std::uint64_t v) { return std::to_string(v); }

const char* glslTypeOf(UniformMeaning m) {
  switch (m) {
    case UniformMeaning::ModelView:
    case UniformMeaning::Projection:
    case UniformMeaning::ShadowMatrix:
      return "mat4";
    case UniformMeaning::MoleculeFrame:
    case UniformMeaning::DrawnSphere:
      return "vec4";
    case UniformMeaning::NearFar:
    case UniformMeaning::ProjectionScale:
    case UniformMeaning::TexelSize:
      return "vec2";
    case UniformMeaning::LightPosition:
    case UniformMeaning::LightColor:
      return "vec3";
  }
  return "?";
}

class Checker {
 public:
  explicit Checker(const Bundle& b) : b_(b) {}

  std::string run() {
    for (std::size_t i = 0; i < b_.targets.size(); ++i)
      if (std::string e = checkTarget(b_.targets[i]); !e.empty())
        return "target " + n(i) + " " + q(b_.targets[i].name) + ": " + e;
    for (std::size_t i = 0; i < b_.programs.size(); ++i)
      if (std::string e = checkUniforms(b_.programs[i]); !e.empty())
        return "program " + n(i) + " " + q(b_.programs[i].name) + ": " + e;
    for (std::size_t i = 0; i < b_.targets.size(); ++i)
      if (b_.targets[i].role == TargetRole::NoiseData) written_.insert(i);
    if (std::string e = checkRenderPassCover(); !e.empty()) return e;
    for (std::size_t r = 0; r < b_.renderPasses.size(); ++r) {
      const RenderPass& group = b_.renderPasses[r];
      const std::string where = "render pass " + n(r);
      if (std::string e = checkGrouping(group); !e.empty()) return where + ": " + e;
      for (std::uint32_t i = group.firstPass; i < group.firstPass + group.passCount; ++i)
        if (std::string e = checkOnePass(i); !e.empty()) return e;
      if (std::string e = checkInvalidation(group, r); !e.empty()) return where + ": " + e;
    }
    for (std::size_t i = 0; i < b_.targets.size(); ++i)
      if (b_.targets[i].role == TargetRole::Output && !written_.count(i))
        return "no pass writes the output target " + q(b_.targets[i].name);
    return {};
  }

 private:
  std::string checkOnePass(std::size_t i) {
    const Pass& pass = b_.passes[i];
    std::string where = "pass " + n(i) + " " + q(pass.name);
    if (pass.kind == PassKind::Resolve) {
      if (std::string e = checkResolves(pass); !e.empty()) return where + ": " + e;
      return {};
    }
    if (pass.program >= b_.programs.size())
      return where + ": names program " + n(pass.program) + ", the bundle has " +
             n(b_.programs.size());
    const Program& program = b_.programs[pass.program];
    where += " (program " + q(program.name) + ")";
    if (std::string e = checkPass(pass, program); !e.empty()) return where + ": " + e;
    return {};
  }

  // Every pass in exactly one render pass, in order (readBundle checks this too; a bundle built
  // in memory may not have been read).
  std::string checkRenderPassCover() const {
    std::uint64_t next = 0;
    for (std::size_t i = 0; i < b_.renderPasses.size(); ++i) {
      const RenderPass& r = b_.renderPasses[i];
      if (r.passCount == 0 || r.firstPass != next || next + r.passCount > b_.passes.size())
        return "the render passes do not cover the passes in order, each once (render pass " +
               n(i) + " is not the one that starts at pass " + n(next) + ")";
      next += r.passCount;
    }
    if (next != b_.passes.size())
      return "the render passes do not cover the passes in order, each once (pass " + n(next) +
             " has none)";
    return {};
  }

  // One framebuffer for the whole render pass, cleared only by its first pass (a clear later
  // would be a load the plan does not show); a resolve is alone.
  std::string checkGrouping(const RenderPass& group) const {
    const Pass& first = b_.passes[group.firstPass];
    for (std::uint32_t i = group.firstPass + 1; i < group.firstPass + group.passCount; ++i) {
      const Pass& p = b_.passes[i];
      const std::string where = "pass " + n(i) + " " + q(p.name) + ": ";
      if (p.kind == PassKind::Resolve || first.kind == PassKind::Resolve)
        return where + "a resolve is a render pass of its own";
      if (!sameAttachments(first, p))
        return where + "draws into other attachments than " + q(first.name) +
               ", which opened the render pass";
      if (p.clearDepth) return where + "clears depth after the render pass began";
      for (const ColorAttachment& a : p.colorTargets)
        if (a.clear != ColorClear::Keep)
          return where + "clears " + q(b_.targets[a.target].name) + " after the render pass began";
    }
    return {};
  }

  // The attachments (a resolve: its sources) the render pass may discard at its end; never the
  // output, which the app reads.
  std::set<std::uint32_t> discardable(const RenderPass& group) const {
    const std::vector<std::uint32_t> targets = discardableTargets(b_.passes[group.firstPass]);
    return {targets.begin(), targets.end()};
  }

  std::string checkInvalidation(const RenderPass& group, std::size_t index) {
    const std::set<std::uint32_t> allowed = discardable(group);
    for (std::uint32_t t : group.invalidate) {
      if (t >= b_.targets.size()) return "invalidates target " + n(t) + ", which does not exist";
      const Target& target = b_.targets[t];
      if (!allowed.count(t))
        return "invalidates " + q(target.name) + ", which it does not draw into or resolve";
      if (target.role == TargetRole::Output) return "invalidates the output";
      written_.erase(t);
      invalidatedBy_[t] = index;
    }
    return {};
  }

  // Why a target holds nothing a pass may read or draw over.
  std::string undefined(std::uint32_t target) const {
    auto it = invalidatedBy_.find(target);
    return it == invalidatedBy_.end() ? "which nothing cleared or wrote"
                                      : "which render pass " + n(it->second) + " invalidated";
  }

  static std::string checkTarget(const Target& t) {
    if (t.fixedSize > kEs3MaxTextureSize)
      return "fixed size " + n(t.fixedSize) + " exceeds ES 3.0's guaranteed texture size " +
             n(kEs3MaxTextureSize);
    if (t.role == TargetRole::Output && t.format != TargetFormat::Rgba8)
      return "the output must be RGBA8";
    if (t.role == TargetRole::NoiseData && t.format != TargetFormat::Rgba8)
      return "uploaded noise must be RGBA8";
    if (t.samples > kEs3MaxSamples)
      return n(t.samples) + " samples, ES 3.0 guarantees " + n(kEs3MaxSamples);
    if (t.samples > 1 && (t.role != TargetRole::Rendered || t.format == TargetFormat::Rgba16F))
      return "only rendered RGBA8, sRGB8_ALPHA8, R8 and depth targets can be multisampled in "
             "core ES 3.0";
    return {};
  }

  // glBlitFramebuffer from a multisampled renderbuffer: ES 3.0 wants equal formats and sizes
  // and a single-sample destination; depth resolves with NEAREST (what the runtime uses).
  std::string checkResolves(const Pass& pass) {
    if (pass.program != kNoIndex || !pass.colorTargets.empty() || pass.depthTarget != kNoIndex ||
        !pass.inputs.empty() || pass.resolves.empty() || pass.alphaToCoverage)
      return "a resolve pass has only resolves: no program, attachments, inputs or coverage";
    std::set<std::uint32_t> sources;
    for (std::size_t k = 0; k < pass.resolves.size(); ++k) {
      const Resolve& r = pass.resolves[k];
      std::string where = "resolve " + n(k) + ": ";
      // The runtime may discard a source right after its blit.
      if (!sources.insert(r.source).second) return where + "resolves a source a second time";
      if (r.source >= b_.targets.size() || r.destination >= b_.targets.size())
        return where + "names a target that does not exist";
      const Target& from = b_.targets[r.source];
      const Target& to = b_.targets[r.destination];
      where += q(from.name) + " -> " + q(to.name) + ": ";
      if (from.samples < 2) return where + "the source is not multisampled";
      if (to.samples != 1) return where + "the destination must have one sample";
      if (to.role == TargetRole::NoiseData) return where + "resolves into uploaded data";
      if (from.format != to.format) return where + "formats differ";
      if (!sameSize(from, to)) return where + "sizes differ";
      if (!written_.count(r.source)) return where + "resolves a target " + undefined(r.source);
    }
    for (const Resolve& r : pass.resolves) written_.insert(r.destination);
    return {};
  }

  std::string checkUniforms(const Program& p) const {
    for (const UniformSlot& u : p.uniforms) {
      std::string where = "uniform " + q(u.name) + ": ";
      if (u.type != glslTypeOf(u.meaning) || u.arraySize > 1)
        return where + "declared " + u.type + (u.arraySize > 1 ? "[" + n(u.arraySize) + "]" : "") +
               ", its meaning needs " + glslTypeOf(u.meaning);
      switch (u.meaning) {
        case UniformMeaning::TexelSize:
          if (u.argument >= b_.targets.size())
            return where + "texel size of target " + n(u.argument) + ", which does not exist";
          break;
        case UniformMeaning::LightPosition:
        case UniformMeaning::LightColor:
          if (!hasLight(u.argument, true, false))
            return where + "light slot " + n(u.argument) + " is not a movable light";
          break;
        case UniformMeaning::ShadowMatrix:
          if (!hasLight(u.argument, false, true))
            return where + "light slot " + n(u.argument) + " casts no shadow";
          break;
        default:
          break;
      }
    }
    return {};
  }

  bool hasLight(std::uint32_t slot, bool movable, bool shadow) const {
    for (const RuntimeLight& l : b_.lights)
      if (l.slot == slot && (!movable || l.movable) && (!shadow || l.castsShadow)) return true;
    return false;
  }

  LightKind lightKind(std::uint32_t slot) const {
    for (const RuntimeLight& l : b_.lights)
      if (l.slot == slot) return l.kind;
    return LightKind::Point;
  }

  static bool sameSize(const Target& a, const Target& b) {
    return a.fixedSize == b.fixedSize && (a.fixedSize > 0 || a.sizeDivisor == b.sizeDivisor);
  }

  std::string checkAttachments(const Pass& pass) {
    if (pass.colorTargets.size() > kEs3MaxDrawBuffers)
      return n(pass.colorTargets.size()) + " colour attachments, ES 3.0 guarantees " +
             n(kEs3MaxDrawBuffers);
    const Target* first = nullptr;
    auto attach = [&](std::uint32_t index, bool depthSlot) -> std::string {
      if (index >= b_.targets.size())
        return "attaches target " + n(index) + ", which does not exist";
      const Target& t = b_.targets[index];
      if (t.role == TargetRole::NoiseData) return "draws into uploaded data " + q(t.name);
      if (isDepth(t.format) != depthSlot)
        return "attaches " + q(t.name) +
               (depthSlot ? " as depth, but it is a colour target"
                          : " as colour, but it is a depth target");
      if (t.format == TargetFormat::Rgba16F)
        return "draws into RGBA16F " + q(t.name) + ", not renderable in core ES 3.0";
      if (first && !sameSize(*first, t))
        return "attachments " + q(first->name) + " and " + q(t.name) + " differ in size";
      if (first && first->samples != t.samples)
        return "attachments " + q(first->name) + " and " + q(t.name) +
               " differ in samples per pixel (the framebuffer would be incomplete)";
      if (!first) first = &t;
      return {};
    };
    for (const ColorAttachment& a : pass.colorTargets)
      if (std::string e = attach(a.target, false); !e.empty()) return e;
    if (pass.depthTarget != kNoIndex)
      if (std::string e = attach(pass.depthTarget, true); !e.empty()) return e;
    if (!first) return "writes no target";
    if (pass.alphaToCoverage && first->samples < 2)
      return "alpha to coverage needs multisampled attachments";
    return {};
  }

  std::string checkGeometry(const Pass& pass, const Program& program) const {
    bool fullscreen = pass.kind == PassKind::Fullscreen;
    bool screenGeometry =
        pass.object == DrawObject::FullscreenTriangle || pass.object == DrawObject::DrawnBounds;
    if (fullscreen != screenGeometry)
      return fullscreen
                 ? "a full-screen pass must draw the full-screen triangle or the drawn bounds"
                 : "a draw pass must draw atoms or connectors";
    if (pass.object == DrawObject::ConnectorQuads &&
        (pass.kind != PassKind::Shadow || pass.lightSlot < 0 ||
         !hasLight(static_cast<std::uint32_t>(pass.lightSlot), false, true) ||
         lightKind(static_cast<std::uint32_t>(pass.lightSlot)) != LightKind::Directional))
      return "connector quads face an orthographic viewpoint: a directional light's shadow pass";
    if (pass.kind == PassKind::Shadow &&
        (pass.lightSlot < 0 || !pass.colorTargets.empty() || pass.depthTarget == kNoIndex))
      return "a shadow pass draws depth only, from a light";
    if (pass.lightSlot >= 0 && !hasLight(static_cast<std::uint32_t>(pass.lightSlot), false, true))
      return "views from light slot " + n(static_cast<std::uint32_t>(pass.lightSlot)) +
             ", which casts no shadow";
    auto layout = vertexLayout(pass.object);
    for (const Attribute& a : program.attributes) {
      bool fed = false;
      for (const VertexAttribute& v : layout)
        fed = fed || (v.location == a.location && a.type == v.glslType);
      if (!fed)
        return "attribute " + q(a.name) + " (" + a.type + " at location " + n(a.location) +
               ") is not fed for this object";
    }
    return {};
  }

  static std::string checkSampling(const SamplerBinding& s, const Target& t,
                                   const SamplerState& st) {
    bool shadowSampler = s.type == "sampler2DShadow";
    if (s.type != "sampler2D" && !shadowSampler)
      return "sampler type " + s.type + " is not supported";
    if (shadowSampler != (st.compare != DepthCompare::None))
      return shadowSampler ? "a sampler2DShadow needs a depth comparison"
                           : "a depth comparison needs a sampler2DShadow";
    if (shadowSampler && !isDepth(t.format)) return "a depth comparison reads a depth target";
    if (isDepth(t.format) && !shadowSampler && st.filter != Filter::Nearest)
      return "depth is not filterable in ES 3.0 without a comparison: use NEAREST";
    return {};
  }

  std::string checkInputs(const Pass& pass, const Program& program) const {
    if (program.samplers.size() > kEs3MaxTextureUnits)
      return n(program.samplers.size()) + " samplers, ES 3.0 guarantees " + n(kEs3MaxTextureUnits);
    std::set<std::uint32_t> units, fed;
    for (const SamplerBinding& s : program.samplers)
      if (s.unit >= kEs3MaxTextureUnits || !units.insert(s.unit).second)
        return "sampler " + q(s.name) + " has unit " + n(s.unit) + ", taken or out of range";
    for (std::size_t k = 0; k < pass.inputs.size(); ++k) {
      const PassInput& in = pass.inputs[k];
      std::string where = "input " + n(k) + ": ";
      if (in.sampler >= program.samplers.size())
        return where + "sampler " + n(in.sampler) + ", the program declares " +
               n(program.samplers.size());
      if (in.target >= b_.targets.size())
        return where + "target " + n(in.target) + " does not exist";
      const SamplerBinding& s = program.samplers[in.sampler];
      const Target& t = b_.targets[in.target];
      where += q(s.name) + " <- " + q(t.name) + ": ";
      if (!fed.insert(in.sampler).second) return where + "the sampler is fed twice";
      if (t.role == TargetRole::Output) return where + "the output cannot be sampled";
      if (t.samples > 1) return where + "a multisampled target cannot be sampled: resolve it";
      if (!written_.count(in.target)) return where + "reads a target " + undefined(in.target);
      bool attached = pass.depthTarget == in.target;
      for (const ColorAttachment& a : pass.colorTargets)
        attached = attached || a.target == in.target;
      if (attached) return where + "the pass reads a target it draws into";
      if (std::string e = checkSampling(s, t, in.state); !e.empty()) return where + e;
    }
    for (std::size_t k = 0; k < program.samplers.size(); ++k)
      if (!fed.count(static_cast<std::uint32_t>(k)))
        return "sampler " + q(program.samplers[k].name) + " is never fed a texture";
    return {};
  }

  // Draws cover part of the target (objects, or only the drawn bounds): what they keep must be
  // there already.
  std::string checkInitialized(const Pass& pass) const {
    bool partial = pass.object != DrawObject::FullscreenTriangle;
    for (const ColorAttachment& a : pass.colorTargets)
      if (partial && a.clear == ColorClear::Keep && !written_.count(a.target))
        return "draws over " + q(b_.targets[a.target].name) + ", " + undefined(a.target);
    if (pass.depthTarget != kNoIndex && (pass.depthTest || partial) && !pass.clearDepth &&
        !written_.count(pass.depthTarget))
      return "depth-tests against " + q(b_.targets[pass.depthTarget].name) + ", " +
             undefined(pass.depthTarget);
    return {};
  }

  std::string checkPass(const Pass& pass, const Program& program) {
    if (std::string e = checkAttachments(pass); !e.empty()) return e;
    if (std::string e = checkGeometry(pass, program); !e.empty()) return e;
    if (std::string e = checkInputs(pass, program); !e.empty()) return e;
    if (std::string e = checkInitialized(pass); !e.empty()) return e;
    for (std::uint32_t t : attachmentsOf(pass))
      if (writes(pass, t)) written_.insert(t);
    return {};
  }

  const Bundle& b_;
  std::set<std::size_t> written_;
  std::map<std::uint32_t, std::size_t> invalidatedBy_;  // target -> render pass
};

}  // namespace

std::string checkExecutable(const Bundle& bundle) { return Checker(bundle).run(); }

}  // namespace jcf::bundle
