#pragma once
// The bundle: what jcfc writes and the runtime reads (the project's "filabridge"). Plain value
// types only, no dependencies beyond the standard library, so the device runtime can link it.
// The byte layout is documented in docs/bundle.md; bump kFormatVersion on any change.
//
// The bundle is the contract: everything the runtime does is written here as a value. Passes
// refer to programs, targets and samplers by index, uniforms carry their meaning, targets their
// role and size, inputs their sampler state. Names are for people (inspect, messages) and for
// the GL calls that need them (glGetUniformLocation); the runtime never compares them.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace jcf::bundle {

inline constexpr std::array<char, 8> kMagic{'J', 'C', 'F', 'B', 'N', 'D', 'L', '\0'};
inline constexpr std::uint32_t kFormatVersion = 7;

// An index field that refers to nothing (a pass without a depth attachment).
inline constexpr std::uint32_t kNoIndex = 0xFFFFFFFFu;

enum class TargetFormat : std::uint32_t {
  Rgba8 = 1,    // colour, 8-bit sRGB-encoded values stored linearly (no sRGB decode)
  Rgba16F = 2,  // needs EXT_color_buffer_half_float to render to: not in core ES 3.0
  Depth24 = 3,  // depth attachment; sampled with NEAREST, or through a depth comparison
  R8 = 4,       // single-channel (e.g. ambient occlusion)
  Srgba8 = 5,   // colour, linear values stored sRGB-encoded (SRGB8_ALPHA8): the GPU decodes on
                // every fetch and encodes on every write and blit, so filters average light
  Depth16 = 6,  // depth in 16 bits (DEPTH_COMPONENT16): shadow maps, half the bytes of Depth24
};

constexpr bool isDepth(TargetFormat f) {
  return f == TargetFormat::Depth24 || f == TargetFormat::Depth16;
}

// Bytes one texel (or one sample) of a target takes in memory.
constexpr std::uint32_t bytesPerTexel(TargetFormat f) {
  switch (f) {
    case TargetFormat::Rgba16F:
      return 8;
    case TargetFormat::R8:
      return 1;
    case TargetFormat::Depth16:
      return 2;
    case TargetFormat::Rgba8:
    case TargetFormat::Srgba8:
    case TargetFormat::Depth24:  // stored as D24X8 (D24S8 on most GPUs)
      break;
  }
  return 4;
}

enum class TargetRole : std::uint32_t {
  Rendered = 1,   // allocated by the runtime, drawn into by passes
  Output = 2,     // the final image the runtime presents or reads back; exactly one, Rgba8
  NoiseData = 3,  // not drawn into: uploaded once from Bundle::noiseTexture
};

// A render target or texture. Sized relative to the output (sizeDivisor), or fixed.
struct Target {
  std::string name;
  TargetFormat format = TargetFormat::Rgba8;
  TargetRole role = TargetRole::Rendered;
  std::uint32_t sizeDivisor = 1;  // 1 = output resolution, 2 = half in each axis, ...
  std::uint32_t fixedSize = 0;    // > 0: a square fixedSize x fixedSize texture (shadow maps)
  // 1: a texture. > 1: a multisampled renderbuffer of that many samples per pixel, which passes
  // draw into but never sample; a Resolve pass turns it into a texture.
  std::uint32_t samples = 1;
};

enum class PassKind : std::uint32_t {
  Shadow = 1,      // depth-only draw of one scene object from a light
  Surface = 2,     // draw of one scene object (instanced impostors)
  Hull = 3,        // inverted-hull outline draw of one scene object
  Fullscreen = 4,  // a full-screen triangle, or the drawn bounds (post effects)
  Resolve = 5,     // no draw, no program: each of `resolves` averages a multisampled target
};

// What a pass draws: the runtime's instance data for it (vertex_layout.h), or vertices the
// program's vertex stage places from gl_VertexID.
enum class DrawObject : std::uint32_t {
  FullscreenTriangle = 0,  // three vertices, no attributes
  Atoms = 1,               // one impostor quad per atom
  Connectors = 2,          // one box per bond
  // 18 vertices (six triangles), no attributes: an octagon the vertex stage puts around the
  // projection of the DrawnSphere (post/bounds.vert). A full-screen pass whose result differs
  // from the cleared value only near what the frame draws covers no more than that.
  DrawnBounds = 3,
  // One quad per bond (a four-vertex strip, the atoms' corners), which the vertex stage lays
  // over the bond's outline as an orthographic viewpoint sees it: two triangles where the box
  // has twelve (depth passes from a directional light, connector.vert CONNECTOR_QUAD).
  ConnectorQuads = 4,
};
inline constexpr std::uint32_t kDrawnBoundsVertices = 18;

enum class CullMode : std::uint32_t { None = 0, Back = 1, Front = 2 };

enum class Filter : std::uint32_t { Nearest = 0, Linear = 1 };
enum class Wrap : std::uint32_t { ClampToEdge = 0, Repeat = 1 };
enum class DepthCompare : std::uint32_t { None = 0, LessOrEqual = 1 };

// How a pass samples a texture (an ES 3.0 sampler object).
struct SamplerState {
  Filter filter = Filter::Linear;
  Wrap wrap = Wrap::ClampToEdge;
  DepthCompare compare = DepthCompare::None;  // LessOrEqual: a sampler2DShadow read
};

struct PassInput {
  std::uint32_t sampler = 0;  // index into the pass program's samplers
  std::uint32_t target = 0;   // index into Bundle::targets
  SamplerState state;
};

// What a colour attachment is cleared to before the pass draws.
enum class ColorClear : std::uint32_t {
  Keep = 0,         // no clear
  Background = 1,   // the camera background, display-encoded (gamma 2), alpha 1
  Transparent = 2,  // (0, 0, 0, 0): alpha 0 marks "no surface" (the SSAO normal target)
};

struct ColorAttachment {
  std::uint32_t target = 0;  // index into Bundle::targets
  ColorClear clear = ColorClear::Keep;
};

// One multisample resolve (glBlitFramebuffer): `source` (samples > 1) into `destination` (a
// texture of the same format and size). The destination's alpha is the surfaces' edge coverage
// averaged; every pass that reads a resolved colour writes alpha 1 itself.
struct Resolve {
  std::uint32_t source = 0;       // index into Bundle::targets
  std::uint32_t destination = 0;  // index into Bundle::targets
};

struct Pass {
  std::string name;
  PassKind kind = PassKind::Surface;
  std::uint32_t program = 0;  // index into Bundle::programs
  DrawObject object = DrawObject::FullscreenTriangle;
  std::vector<ColorAttachment> colorTargets;  // attachment i = GL_COLOR_ATTACHMENT0 + i
  std::uint32_t depthTarget = kNoIndex;       // index into Bundle::targets, or kNoIndex
  std::vector<PassInput> inputs;              // textures read
  bool clearDepth = false;                    // to 1.0
  bool depthTest = true;
  bool depthWrite = true;
  CullMode cull = CullMode::Back;
  // The viewpoint: -1 the camera; >= 0 the light in that slot (shadow passes), whose view and
  // projection then stand for the camera's in ModelView and Projection.
  std::int32_t lightSlot = -1;
  // The fragment's colour alpha becomes its sample coverage (GL_SAMPLE_ALPHA_TO_COVERAGE): how
  // ray-cast impostors, which discard per pixel, get anti-aliased silhouettes from MSAA.
  bool alphaToCoverage = false;
  std::vector<Resolve> resolves;  // Resolve passes only
};

enum class ValueType : std::uint32_t { Float = 1, Vec2 = 2, Vec3 = 3, Vec4 = 4, Int = 5, Mat4 = 6 };

// A uniform value the runtime sets once after linking (values the JCF fixes but that are
// cheaper as uniforms than as code, e.g. large kernels); `data` holds arraySize * components.
struct UniformValue {
  std::string name;
  ValueType type = ValueType::Float;
  std::uint32_t arraySize = 1;
  std::vector<float> data;  // Int values are stored as floats holding exact integers
};

struct Attribute {
  std::string name;
  std::uint32_t location = 0;
  std::string type;  // GLSL spelling, e.g. "vec3"
};

struct SamplerBinding {
  std::string name;
  std::string type;        // GLSL spelling: "sampler2D" or "sampler2DShadow"
  std::uint32_t unit = 0;  // glUniform1i(location(name), unit)
};

struct UniformBlockBinding {
  std::string name;
  std::uint32_t binding = 0;  // glUniformBlockBinding(program, index(name), binding)
  std::uint32_t size = 0;     // bytes, std140
};

// What a per-frame uniform holds: the runtime computes each meaning, never a name.
enum class UniformMeaning : std::uint32_t {
  ModelView = 1,        // mat4: the pass viewpoint's view (a light's: times the camera view)
  Projection = 2,       // mat4: the pass viewpoint's projection
  MoleculeFrame = 3,    // vec4: molecule centre in camera view space, bounding radius
  NearFar = 4,          // vec2: camera near and far plane distances
  ProjectionScale = 5,  // vec2: camera projection [0][0] and [1][1]
  TexelSize = 6,        // vec2: 1 / (width, height) of target `argument`
  LightPosition = 7,    // vec3: movable light `argument` (slot), view space, bounding radii
  LightColor = 8,       // vec3: movable light `argument` (slot), linear RGB times intensity
  ShadowMatrix = 9,     // mat4: camera view space -> shadow map of light `argument` (slot)
  DrawnSphere = 10,     // vec4: molecule centre in camera view space, radius of all drawn
                        // (MoleculeFrame's grown by the passes' hull reach)
};

// A uniform the runtime feeds each frame.
struct UniformSlot {
  std::string name;
  std::string type;  // GLSL spelling
  std::uint32_t arraySize = 0;
  UniformMeaning meaning = UniformMeaning::ModelView;
  std::uint32_t argument = 0;  // the target index or light slot the meaning names, else 0
};

struct Program {
  std::string name;
  std::string vertexSource;    // GLSL ES 3.00
  std::string fragmentSource;  // GLSL ES 3.00
  std::vector<Attribute> attributes;
  std::vector<SamplerBinding> samplers;
  std::vector<UniformBlockBinding> uniformBlocks;
  std::vector<UniformSlot> uniforms;  // every active plain uniform of both stages, with meaning
  std::vector<UniformValue> values;   // set once after linking
  std::string variantKey;             // what it was specialized for, human-readable
};

enum class LightKind : std::uint32_t { Point = 0, Directional = 1 };

// Light data the runtime needs: movable lights (it may change them) and shadow casters (it
// builds their shadow matrices from the molecule's bounds).
struct RuntimeLight {
  std::uint32_t slot = 0;
  LightKind kind = LightKind::Directional;
  std::array<float, 3> position{0, 0, 1};  // view space, bounding radii (or direction)
  std::array<float, 3> color{1, 1, 1};     // linear RGB, already times intensity
  bool movable = false;
  bool castsShadow = false;
  float shadowStrength = 1.0f;
};

struct CameraData {
  bool orthographic = false;
  std::array<float, 3> background{0, 0, 0};  // linear RGB
  float fovDegrees = 40.0f;
  float margin = 1.1f;
  std::array<float, 3> direction{0, 0, -1};
  std::array<float, 3> up{0, 1, 0};
  // How far any pass draws outside an object's own surface (sphere or capped cylinder), as a
  // multiple of that object's radius: inverted hulls grow beyond the atoms, and the runtime
  // frames and clips the atoms' bounds grown by this much. 0 = nothing is drawn outside.
  float hullReach = 0.0f;
};

// A render pass: consecutive passes that draw into the same attachments, run under one
// framebuffer bind, so a tile-based GPU keeps the attachments on chip from the first draw to the
// last. Only its first pass clears (a cleared attachment is never loaded from memory); at its end
// the runtime discards `invalidate` (glInvalidateFramebuffer), attachments no later pass needs,
// so they are never written back. A Resolve pass is a render pass of its own, and its
// `invalidate` names the multisampled sources its blits have spent.
struct RenderPass {
  std::uint32_t firstPass = 0;            // index into Bundle::passes
  std::uint32_t passCount = 1;            // > 0
  std::vector<std::uint32_t> invalidate;  // indices into Bundle::targets
};

struct Bundle {
  std::string compilerVersion;
  std::array<std::uint8_t, 32> sourceHash{};  // SHA-256 of the JCF text
  std::string sourceName;                     // file name of the JCF (no directories)
  CameraData camera;
  std::vector<RuntimeLight> lights;
  std::vector<Target> targets;
  std::vector<Pass> passes;  // in execution order
  // The passes grouped in order: every pass in exactly one render pass (checkExecutable).
  std::vector<RenderPass> renderPasses;
  std::vector<Program> programs;
  std::vector<std::uint8_t> noiseTexture;  // RGBA8 texels, noiseSize x noiseSize, may be empty
  std::uint32_t noiseSize = 0;
};

}  // namespace jcf::bundle
