#pragma once
// The typed JCF model: what a validated JSON config file means, every default filled in.
// Units and ranges of each field are documented in docs/jcf.md; keep the two in step.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace jcf {

// A colour as the designer writes it: three 8-bit sRGB-encoded integers 0..255.
struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

struct Vec3 {
  double x = 0, y = 0, z = 0;
  bool operator==(const Vec3&) const = default;
};

enum class Resolution { Full, Half };

struct Camera {
  bool orthographic = false;
  Rgb8 bgcolor{0, 0, 0};
  double fov = 40.0;               // vertical field of view in degrees (perspective only)
  double margin = 1.1;             // bounding sphere -> view: 1 touches the edges, more adds room
  Vec3 direction{0.0, 0.0, -1.0};  // direction the camera looks in, world space
  Vec3 up{0.0, 1.0, 0.0};
  // Multisample anti-aliasing, samples per pixel (1, 2, 4); 0 = unset: the budget profile's
  // default as far as the frame fits (report/msaa_choice.h); the planner draws 0 as 1.
  int msaa = 0;
};

enum class ShaderKind { Basic, Toon, SsaoPost, DofPost };

struct BasicProperties {
  double smoothness = 0.5;    // 0 rough .. 1 mirror-like (Unity Standard convention)
  double metallic = 0.0;      // 0 dielectric .. 1 metal
  std::optional<Rgb8> color;  // albedo; unset = per-element colours
};

struct ToonProperties {
  double scale = 0.5;          // alpha of Equation 1/2
  double bias = 0.5;           // beta
  double exponent = 1.0;       // gamma
  int steps = 4;               // s: number of shading bands
  Rgb8 color{0, 0, 0};         // outline colour (both outline methods)
  double outline_bias = 0.0;   // view-dot-normal threshold; 0 = no such outline
  double hull_size = 0.0;      // inverted-hull width as a fraction of the object radius; 0 = none
  std::optional<Rgb8> albedo;  // base colour; unset = per-element colours
};

struct SsaoProperties {
  int samples = 16;        // hemisphere kernel size N
  double radius = 1.0;     // sampling radius in angstrom (view space)
  double intensity = 1.0;  // occlusion strength multiplier
  double bias = 0.025;     // depth bias in angstrom against self-occlusion
  int blur = 4;            // blur size in pixels (4 = the paper's 4x4 box); 0 = no blur
  int noise_size = 4;      // the random-vector noise texture is noise_size x noise_size
  Resolution resolution = Resolution::Full;
};

struct DofProperties {
  std::array<double, 4> layers{0.0, 0.0, 0.7, 0.9};  // TR[0..3], normalized linear depth
  double near_blur = 4.0;  // Gaussian sigma of the near layer, pixels of the output image
  double far_blur = 4.0;   // Gaussian sigma of the far layer
  Resolution resolution = Resolution::Half;  // resolution of the near/far layer targets
};

using ShaderProperties =
    std::variant<BasicProperties, ToonProperties, SsaoProperties, DofProperties>;

struct ShaderDef {
  std::string name;  // the reference used by `mapping` and `post_effects`
  ShaderKind kind = ShaderKind::Basic;
  ShaderProperties properties;
  bool used = false;  // mapped to an object or listed in post_effects
};

enum class LightType { Point, Directional };
enum class ShadowType { None, Hard, Soft };

// Shadow-map sizes a light may ask for: powers of two up to 2048, OpenGL ES 3.0's guaranteed
// GL_MAX_TEXTURE_SIZE (a bundle must run on any ES 3.0 device, bundle::checkExecutable).
inline constexpr std::array<std::uint32_t, 4> kShadowMapSizes{256, 512, 1024, 2048};
// Defaults per shadow type, from the measured front (docs/accuracy.md "Shadows"): a hard edge
// keeps losing error up to 2048; a soft one blurs the texels away already at 1024.
inline constexpr std::uint32_t kDefaultHardShadowMap = 2048;
inline constexpr std::uint32_t kDefaultSoftShadowMap = 1024;
// Bilinear comparisons of the soft filter: the uber-shader's loop holds at most 16.
inline constexpr int kMaxShadowTaps = 16;
inline constexpr int kDefaultShadowTaps = 4;

struct Light {
  LightType type = LightType::Directional;
  // View space (x right, y up, z towards the viewer), in bounding-sphere radii from the
  // molecule centre; for a directional light, the direction it comes from.
  Vec3 position{1.0, 1.0, 1.0};
  Rgb8 color{255, 255, 255};
  double intensity = 1.0;
  ShadowType shadow = ShadowType::None;
  double strength = 1.0;  // shadow darkness 0..1
  // Texels per side of the shadow map (one of kShadowMapSizes); unset: the default of the
  // light's shadow type, so that changing "shadow" alone takes that type's default
  // (shadowMapSize). And the soft filter's taps.
  std::optional<std::uint32_t> shadow_map;
  int shadow_taps = kDefaultShadowTaps;
  bool movable = false;  // false: baked into the shaders as constants
};

// The light's shadow-map size: its "shadow_map", else the default of its shadow type.
std::uint32_t shadowMapSize(const Light& light);

// Objects of the molecule scene a shader can be mapped to, in drawing order.
inline constexpr std::array<std::string_view, 2> kSceneObjects{"atom", "connector"};

struct ObjectMapping {
  std::string object;  // one of kSceneObjects
  std::string shader;  // a ShaderDef name
};

struct Mapping {
  std::vector<ObjectMapping> objects;     // in kSceneObjects order
  std::vector<std::string> post_effects;  // in the order they run
};

struct Config {
  Camera camera;
  Mapping mapping;
  std::vector<ShaderDef> shaders;
  std::vector<Light> lights;

  const ShaderDef* findShader(std::string_view name) const;
};

bool isPostEffect(ShaderKind kind);
std::string_view toString(ShaderKind kind);
std::string_view toString(LightType type);
std::string_view toString(ShadowType type);
std::string_view toString(Resolution resolution);

}  // namespace jcf
