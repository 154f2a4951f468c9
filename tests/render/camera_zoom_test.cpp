// The page's zoom (render::zoomed, web_app.cpp's pinch): a perspective eye `zoom` times closer to
// the scene's centre, an orthographic extent `zoom` times smaller, the frame on the same centre
// and radius, and zoom 1 the bundle's framing bit for bit. Camera math only, no context.
#include <gtest/gtest.h>

#include "jcf/render/camera.h"

namespace jcf::render {
namespace {

Scene ball() {
  Scene s;
  s.centerX = 1;
  s.centerY = -2;
  s.centerZ = 3;
  s.radius = 5;
  return s;
}

// NDC x of a view-space point (column-major projection).
float ndcX(const FrameCamera& c, float x, float z) {
  const float clipX = c.projection[0] * x + c.projection[8] * z + c.projection[12];
  const float clipW = c.projection[3] * x + c.projection[11] * z + c.projection[15];
  return clipX / clipW;
}

TEST(CameraZoom, OneIsTheBundlesFraming) {
  for (bool ortho : {false, true}) {
    bundle::CameraData camera;
    camera.orthographic = ortho;
    const FrameCamera plain = frameScene(camera, ball(), 1.5f);
    const FrameCamera same = frameScene(zoomed(camera, 1), ball(), 1.5f);
    EXPECT_EQ(plain.view, same.view);
    EXPECT_EQ(plain.projection, same.projection);
    EXPECT_EQ(plain.frame, same.frame);
  }
}

TEST(CameraZoom, PerspectiveMovesTheEyeCloser) {
  const bundle::CameraData camera;  // 40 degrees, margin 1.1: the eye 3.2 radii away
  const FrameCamera plain = frameScene(camera, ball(), 1);
  const FrameCamera near = frameScene(zoomed(camera, 2), ball(), 1);
  EXPECT_FLOAT_EQ(near.frame[2], plain.frame[2] / 2);  // the centre's view depth
  EXPECT_EQ(near.frame[3], plain.frame[3]);            // lights stay in the same radii
  EXPECT_EQ(near.projScale, plain.projScale);          // the same lens
  // A point beside the centre, at its depth, lands twice as far from the middle of the image.
  EXPECT_FLOAT_EQ(ndcX(near, 4, near.frame[2]), 2 * ndcX(plain, 4, plain.frame[2]));
  // With the eye still outside the drawn sphere the depth range keeps its width: normalized
  // depth (the DoF layers) falls on the same atoms.
  EXPECT_NEAR(near.farPlane - near.nearPlane, plain.farPlane - plain.nearPlane, 1e-4f);
}

TEST(CameraZoom, OrthographicShrinksTheExtent) {
  bundle::CameraData camera;
  camera.orthographic = true;
  const FrameCamera plain = frameScene(camera, ball(), 1);
  const FrameCamera near = frameScene(zoomed(camera, 4), ball(), 1);
  EXPECT_FLOAT_EQ(near.projScale[0], plain.projScale[0] / 4);
  EXPECT_FLOAT_EQ(near.projScale[1], plain.projScale[1] / 4);
  EXPECT_EQ(near.frame, plain.frame);  // the eye stays where it was
  EXPECT_FLOAT_EQ(ndcX(near, 1, near.frame[2]), 4 * ndcX(plain, 1, plain.frame[2]));
}

}  // namespace
}  // namespace jcf::render
