#pragma once
// Turning the camera about the molecule (the page's mouse orbit, jcf-render --orbit and
// --turntable): turns the scene about its bounding-sphere centre instead of moving the camera.
// The renderer frames the scene with the bundle's camera and keeps the lights in view space, so
// turning the molecule by R is the same picture as orbiting the camera by R^-1, and the
// renderer stays exactly the same.

#include "jcf/render/camera.h"
#include "jcf/render/scene.h"

namespace jcf::scene {

// `scene` turned by `yaw` about the vertical axis of `view` (the camera's world -> view matrix),
// then by `pitch` about its horizontal axis (radians), both through the bounding-sphere centre,
// which stays where it is (so does the framing). With yaw = pitch = 0 it is `scene`, bit for bit.
render::Scene orbited(const render::Scene& scene, const render::Mat4& view, float yaw, float pitch);

}  // namespace jcf::scene
