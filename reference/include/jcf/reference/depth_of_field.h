#pragma once
// The thin lens that the five-layer depth of field (shader_src/post/dof_*.frag) stands for, and
// the aperture samples of its accumulation-buffer reference (accumulation_buffer.h).
//
// The five-layer method blurs by layer: nothing in focus [TR1, TR2], a Gaussian of sigma
// far_blur output pixels beyond TR3 and near_blur before TR0, linear blends across the
// transitions. Read as a circle of confusion (radius in output pixels; a uniform disk of radius
// c has the per-axis standard deviation c / 2, so a Gaussian of sigma s stands for c = 2 s),
// the layers imply
//   c(t) = 2 sn (t <= TR0), linear 2 sn -> 0 on [TR0, TR1], 0 on [TR1, TR2],
//          linear 0 -> 2 sf on [TR2, TR3], 2 sf (t >= TR3),
// over the normalized linear depth t (z(t) = near + t (far - near)), with sn = near_blur when
// the near layer exists (TR1 > 0) and 0 when it does not, likewise sf = far_blur only when
// TR2 < 1. A thin lens focused at view distance zf with aperture radius a has
//   c(z) = K |1/z - 1/zf|,  K = a H / (2 tan(fovY / 2))  for an H pixel high image.
// No lens has a flat zero over a focus range, so the reference is the closest one: zf and K
// minimize the squared difference of the two curves over t in [0, 1] (512 midpoints; K in
// closed form for each of 1001 candidate focus depths t = 0, 0.001, ..., 1).

#include <array>
#include <glm/glm.hpp>
#include <vector>

namespace jcf::reference {

struct ThinLens {
  double focusDistance = 1;  // view distance of the plane in focus (angstrom)
  double aperture = 0;       // lens radius in view units (angstrom)
  double cocScale = 0;       // K: circle-of-confusion radius in pixels = K * |1/z - 1/zf|
  double cocPixels(double z) const;
};

struct DofLayers {
  std::array<double, 4> borders{0, 0, 0.7, 0.9};  // TR0..TR3
  double nearBlur = 4, farBlur = 4;               // Gaussian sigma, output pixels
  double impliedCocPixels(double t) const;        // c(t) above
};

// `tanHalfFovY` and `heightPixels` are the output camera's (FrameCamera::projScale[1]).
ThinLens thinLensFor(const DofLayers& layers, double nearPlane, double farPlane, double tanHalfFovY,
                     int heightPixels);

// `count` points uniformly covering the unit disk (Vogel's golden-angle spiral: deterministic,
// even in area for any count), scale by ThinLens::aperture.
std::vector<glm::dvec2> apertureSamples(int count);

}  // namespace jcf::reference
