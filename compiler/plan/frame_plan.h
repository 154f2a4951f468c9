#pragma once
// The frame plan: the ordered passes, their render targets and the programs they need,
// derived from a validated Config. Everything the JCF does not call for is left out here.
// Passes refer to targets, programs and samplers by name; pipeline/assemble_bundle.cpp turns
// the names into the bundle's indices once reconciling (pipeline/reconcile.cpp) is done.

#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/model.h"
#include "jcf/number_text.h"
#include "plan/soft_shadow.h"
#include "variants/program_request.h"

namespace jcf::plan {

inline constexpr const char* kOutputTarget = "output";
inline constexpr const char* kOutputDepthTarget = "output.depth";

struct PlanTarget {
  std::string name;
  bundle::TargetFormat format = bundle::TargetFormat::Rgba8;
  bundle::TargetRole role = bundle::TargetRole::Rendered;
  std::uint32_t sizeDivisor = 1;
  std::uint32_t fixedSize = 0;
  std::uint32_t samples = 1;  // > 1: a multisampled renderbuffer (resolved, never sampled)
};

struct PlanInput {
  std::string sampler;  // sampler uniform of the pass's program
  std::string target;
  bundle::SamplerState state;
};

struct PlanAttachment {
  std::string target;
  bundle::ColorClear clear = bundle::ColorClear::Keep;
};

struct PlanResolve {
  std::string source;       // multisampled
  std::string destination;  // its single-sample texture
};

struct PlanPass {
  std::string name;
  bundle::PassKind kind = bundle::PassKind::Surface;
  std::string program;
  bundle::DrawObject object = bundle::DrawObject::FullscreenTriangle;
  std::vector<PlanAttachment> colorTargets;
  std::string depthTarget;  // "" for none
  std::vector<PlanInput> inputs;
  bool clearDepth = false;
  bool depthTest = true;
  bool depthWrite = true;
  bundle::CullMode cull = bundle::CullMode::Back;
  std::int32_t lightSlot = -1;
  // How far the pass draws outside its objects' own surfaces, as a multiple of each object's
  // radius (hull_reach.h); the bundle's camera.hullReach is the largest over the final passes.
  float outsideReach = 0.0f;
  bool alphaToCoverage = false;       // multisampled surface and hull draws (EDGE_COVERAGE)
  std::vector<PlanResolve> resolves;  // PassKind::Resolve: no program, no attachments
};

struct FramePlan {
  std::vector<PlanTarget> targets;  // the output and its depth included
  std::vector<PlanPass> passes;     // in execution order
  std::vector<variants::ProgramRequest> programs;
  std::vector<std::string> skipped;  // what was left out and why (for the report)
};

FramePlan planFrame(const Config& config);

// Adds `request` to the plan's programs unless the same program (same stages and variant key)
// is there already, and returns the name its passes must use. Program names are built from JCF
// shader names, which may be any string, so two different programs can meet under one name (a
// surface shader called "shadow.ortho" on atoms and the atoms' shadow program): the later one
// becomes "NAME#2", "NAME#3", ... and nothing is drawn with the wrong program.
std::string addProgram(FramePlan& plan, variants::ProgramRequest request);

// The vertex stage of a pass that covers only the drawn bounds (post/bounds.vert): an octagon
// around the projection of the sphere that holds all the frame draws.
inline constexpr const char* kBoundsVertex = "post/bounds.vert";
// How far every bounded pass reaches past that sphere, in output pixels: the impostors'
// anti-aliased rims (half a pixel) and the rasterization of half-resolution texels.
inline constexpr float kBoundsMargin = 4.0f;
// A full-screen pass (every post pass and the present pass) that draws only the drawn bounds
// (bundle::DrawObject::DrawnBounds); no depth, no culling. Each attachment clears to what the
// pass would write where nothing is drawn, so the result is a full-screen pass's everywhere.
PlanPass boundedPass(std::string name, std::string program,
                     std::vector<PlanAttachment> colorTargets, std::vector<PlanInput> inputs);
// Turns a full-screen program into one for boundedPass: the bounds vertex stage, grown by
// `growth` output pixels past the drawn sphere (kBoundsMargin included by the caller). The
// program draws `target` (every pass running it draws a target of that size), whose pixels are
// `divisor` output pixels wide.
void makeBounded(variants::ProgramRequest& program, float growth, bool orthographic,
                 const std::string& target, std::uint32_t divisor);

// The sampler states the planner gives each kind of texture it reads.
bundle::SamplerState colorSampler();  // LINEAR, CLAMP_TO_EDGE
bundle::SamplerState depthSampler();  // NEAREST (depth is not filterable without compare)
// NEAREST, CLAMP_TO_EDGE: a read at the texel's own centre, where filtering would change nothing
// but the cost (llvmpipe decodes four sRGB texels for a LINEAR fetch), or of packed codes that
// must not be blended.
bundle::SamplerState pixelSampler();
bundle::SamplerState shadowSampler();  // LINEAR + LEQUAL compare: hardware 2x2 PCF
bundle::SamplerState noiseSampler();   // NEAREST, REPEAT: tiled over the screen

}  // namespace jcf::plan
