#pragma once
// The lighting provider and the per-frame uniform values: what each UniformMeaning of the
// bundle holds for one pass of one frame. Plain math, no GL.

#include <array>
#include <cstddef>
#include <map>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/render/camera.h"

namespace jcf::render {

// A shadow-casting light's view (from camera view space) and projection, framing the molecule.
struct LightView {
  Mat4 view{};
  Mat4 projection{};
};

// One LightView per shadow-casting light of `lights`, by slot.
std::map<std::uint32_t, LightView> shadowLightViews(const std::vector<bundle::RuntimeLight>& lights,
                                                    const FrameCamera& camera);

// Everything a uniform of pass `pass` may need this frame.
struct FrameValues {
  const FrameCamera& camera;
  const std::map<std::uint32_t, LightView>& lightViews;
  const std::vector<bundle::RuntimeLight>& lights;
  // Width and height of each bundle target this frame (the output's included).
  const std::vector<std::array<int, 2>>& targetSizes;
};

// A uniform's value this frame: 2, 3, 4 or 16 floats, held inline so that setting every
// uniform of every pass allocates nothing per frame.
struct UniformValue {
  std::array<float, 16> floats{};
  std::size_t size = 0;  // 0: no value
};

// The value of `uniform` in `pass`; size 0 if the bundle names a light or target that is not
// there (checkExecutable rules that out for compiled bundles).
UniformValue uniformValue(const bundle::UniformSlot& uniform, const bundle::Pass& pass,
                          const FrameValues& frame);

}  // namespace jcf::render
