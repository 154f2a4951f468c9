#pragma once
// The vertex data the runtime supplies for each DrawObject: one table that the compiler's
// bundle check (executable.h) holds every program's attributes against and the runtime builds
// its vertex arrays from.

#include <cstdint>
#include <span>

#include "jcf/bundle/bundle.h"

namespace jcf::bundle {

enum class AttributeSource : std::uint32_t {
  Float = 0,         // 32-bit floats
  NormalizedU8 = 1,  // unsigned bytes normalized to [0, 1]
};

struct VertexAttribute {
  std::uint32_t location;
  const char* glslType;  // what the shader must declare at this location
  std::uint32_t components;
  AttributeSource source;
  bool perInstance;      // divisor 1; otherwise per vertex of the shared geometry
  std::uint32_t offset;  // bytes into the instance record (per-instance attributes)
};

// Instance records: atoms are {x, y, z, radius, rgba8}; connectors are {a.xyz, radius, b.xyz,
// rgba8 of end A, rgba8 of end B}. Matches jcf::render::AtomInstance / ConnectorInstance.
inline constexpr std::uint32_t kAtomInstanceBytes = 20;
inline constexpr std::uint32_t kConnectorInstanceBytes = 36;

inline constexpr VertexAttribute kAtomLayout[] = {
    {0, "vec2", 2, AttributeSource::Float, false, 0},         // quad corner in [-1, 1]^2
    {1, "vec4", 4, AttributeSource::Float, true, 0},          // centre, radius
    {2, "vec4", 4, AttributeSource::NormalizedU8, true, 16},  // sRGB colour
};

inline constexpr VertexAttribute kConnectorLayout[] = {
    {0, "vec3", 3, AttributeSource::Float, false, 0},         // box corner in [-1, 1]^3
    {1, "vec4", 4, AttributeSource::Float, true, 0},          // end A, radius
    {2, "vec3", 3, AttributeSource::Float, true, 16},         // end B
    {3, "vec4", 4, AttributeSource::NormalizedU8, true, 28},  // sRGB colour of end A
    {4, "vec4", 4, AttributeSource::NormalizedU8, true, 32},  // sRGB colour of end B
};

// The connectors' instances on the atoms' quad corners.
inline constexpr VertexAttribute kConnectorQuadLayout[] = {
    {0, "vec2", 2, AttributeSource::Float, false, 0},         // quad corner in [-1, 1]^2
    {1, "vec4", 4, AttributeSource::Float, true, 0},          // end A, radius
    {2, "vec3", 3, AttributeSource::Float, true, 16},         // end B
    {3, "vec4", 4, AttributeSource::NormalizedU8, true, 28},  // sRGB colour of end A
    {4, "vec4", 4, AttributeSource::NormalizedU8, true, 32},  // sRGB colour of end B
};

// The attributes the runtime feeds for `object` (none for the full-screen triangle and the
// drawn bounds).
inline std::span<const VertexAttribute> vertexLayout(DrawObject object) {
  switch (object) {
    case DrawObject::Atoms:
      return kAtomLayout;
    case DrawObject::Connectors:
      return kConnectorLayout;
    case DrawObject::ConnectorQuads:
      return kConnectorQuadLayout;
    case DrawObject::FullscreenTriangle:
    case DrawObject::DrawnBounds:
      break;
  }
  return {};
}

}  // namespace jcf::bundle
