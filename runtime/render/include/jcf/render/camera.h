#pragma once
// The camera provider: frames the scene's bounding sphere, grown by the bundle's hullReach, for
// the JCF camera (both projections), with near and far planes tight around it.

#include <array>

#include "jcf/bundle/bundle.h"
#include "jcf/render/scene.h"

namespace jcf::render {

using Mat4 = std::array<float, 16>;  // column-major, as glUniformMatrix4fv expects

struct FrameCamera {
  Mat4 view{};  // world (angstrom) -> view
  Mat4 projection{};
  float nearPlane = 0, farPlane = 0;
  std::array<float, 2>
      projScale{};               // perspective: tan(fov/2)*aspect, tan(fov/2); ortho: half extents
  std::array<float, 4> frame{};  // molecule centre in view space, bounding radius
  float drawnRadius = 0;         // of the sphere about the same centre holding all drawn
};

// The radius of a sphere about the scene's centre that holds everything drawn: the scene's own
// bounding radius plus hullReach (camera.hullReach) times its largest atom or connector radius.
float drawnRadius(const Scene& scene, float hullReach);

// frame[3] stays the scene's own radius (lights and shadow maps are placed in its units).
FrameCamera frameScene(const bundle::CameraData& camera, const Scene& scene, float aspect);

// `camera` with the picture `zoom` times larger (the page's pinch; jcf-render never zooms): its
// margin divided by `zoom`, so frameScene puts a perspective eye `zoom` times closer to the
// centre, near and far planes with it, and an orthographic view's extent `zoom` times smaller.
// The frame stays on the scene's centre and radius. Once a perspective eye is inside the drawn
// sphere (past about 3x for 40 degrees, margin 1.1) the near plane sits at its floor, 1e-3 of
// the distance, and depth steps are coarser. zoom 1 is `camera` itself.
bundle::CameraData zoomed(const bundle::CameraData& camera, float zoom);

Mat4 multiply(const Mat4& a, const Mat4& b);
Mat4 lookAt(const std::array<float, 3>& eye, const std::array<float, 3>& target,
            const std::array<float, 3>& up);
Mat4 perspective(float tanHalfFovY, float aspect, float nearPlane, float farPlane);
Mat4 orthographic(float halfWidth, float halfHeight, float nearPlane, float farPlane);

// Thin-lens jitter of a perspective camera (accumulation-buffer depth of field, Haeberli and
// Akeley): the eye moves by (dx, dy) in view space (angstrom) across the aperture, and the
// projection is sheared so that the plane at view distance `focusDistance` projects where it
// did. Averaging frames over the aperture disk blurs a point at distance z into a disk of
// radius |dx_max| * |1/z - 1/focusDistance| / projScale[1] in NDC y units. Orthographic
// cameras have no lens: they come back unchanged.
FrameCamera jitterLens(const FrameCamera& camera, bool orthographic, float dx, float dy,
                       float focusDistance);

}  // namespace jcf::render
