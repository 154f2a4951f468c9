#pragma once
// The bundle: what jcfc writes and the runtime reads (the project's "filabridge"). Plain value
// types only, no dependencies beyond the standard library, so the device runtime can link it.
// The byte layout is documented in docs/bundle.md; bump kFormatVersion on any change.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace jcf::bundle {

inline constexpr std::array<char, 8> kMagic{'J', 'C', 'F', 'B', 'N', 'D', 'L', '\0'};
inline constexpr std::uint32_t kFormatVersion = 1;

enum class TargetFormat : std::uint32_t {
  Rgba8 = 1,    // colour, 8-bit sRGB-encoded values stored linearly (no sRGB decode)
  Rgba16F = 2,  // needs EXT_color_buffer_half_float to render to: not in core ES 3.0
  Depth24 = 3,  // depth attachment, sampled as depth texture when a pass reads it
  R8 = 4,       // single-channel (e.g. ambient occlusion)
};

// A render target the runtime allocates. "output" is the default framebuffer / final image and
// is never allocated.
struct Target {
  std::string name;
  TargetFormat format = TargetFormat::Rgba8;
  std::uint32_t sizeDivisor = 1;  // 1 = output resolution, 2 = half in each axis, ...
  std::uint32_t fixedSize = 0;    // > 0: a square fixedSize x fixedSize target (shadow maps)
};

enum class PassKind : std::uint32_t {
  Shadow = 1,      // depth-only draw of one scene object from a light
  Surface = 2,     // draw of one scene object (instanced impostors)
  Hull = 3,        // inverted-hull outline draw of one scene object
  Fullscreen = 4,  // one full-screen triangle (post effects)
};

enum class CullMode : std::uint32_t { None = 0, Back = 1, Front = 2 };

struct PassInput {
  std::string sampler;  // sampler uniform name in the pass's program
  std::string target;   // Target name it reads
};

struct Pass {
  std::string name;
  PassKind kind = PassKind::Surface;
  std::string program;                    // Program name
  std::string object;                     // "atom" / "connector" for draws, "" otherwise
  std::vector<std::string> colorTargets;  // Target names, or "output"
  std::string depthTarget;                // Target name, "output", or "" for none
  std::vector<PassInput> inputs;          // textures read
  bool clearColor = false;
  bool clearDepth = false;
  bool depthTest = true;
  bool depthWrite = true;
  CullMode cull = CullMode::Back;
  std::int32_t lightSlot = -1;  // Shadow passes: which light's shadow map this renders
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
  std::uint32_t unit = 0;  // glUniform1i(location(name), unit)
};

struct UniformBlockBinding {
  std::string name;
  std::uint32_t binding = 0;  // glUniformBlockBinding(program, index(name), binding)
  std::uint32_t size = 0;     // bytes, std140
};

// Uniforms the runtime must feed each frame (camera, movable lights, ...), with their type.
struct UniformSlot {
  std::string name;
  std::string type;  // GLSL spelling
  std::uint32_t arraySize = 0;
};

struct Program {
  std::string name;
  std::string vertexSource;    // GLSL ES 3.00
  std::string fragmentSource;  // GLSL ES 3.00
  std::vector<Attribute> attributes;
  std::vector<SamplerBinding> samplers;
  std::vector<UniformBlockBinding> uniformBlocks;
  std::vector<UniformSlot> uniforms;  // every active plain uniform of both stages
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
};

struct Bundle {
  std::string compilerVersion;
  std::array<std::uint8_t, 32> sourceHash{};  // SHA-256 of the JCF text
  std::string sourceName;                     // file name of the JCF (no directories)
  CameraData camera;
  std::vector<RuntimeLight> lights;
  std::vector<Target> targets;
  std::vector<Pass> passes;  // in execution order
  std::vector<Program> programs;
  std::vector<std::uint8_t> noiseTexture;  // RGBA8 texels, noiseSize x noiseSize, may be empty
  std::uint32_t noiseSize = 0;
};

}  // namespace jcf::bundle
