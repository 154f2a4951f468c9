#pragma once
// What the page drives: one WebGL 2 context, the current bundle's renderer and the current
// molecule's scene, the same runtime code jcf-render runs (bundle reader, jcf_render, molecule
// readers, jcf_scene); only the context, the orbit and the zoom are the browser's. Every call
// returns "" or an error sentence and leaves the previous state working on failure: never an abort.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "jcf/render/renderer.h"
#include "jcf/render/scene.h"
#include "webgl_context.h"

namespace jcf::web {

class WebApp {
 public:
  std::string init(const std::string& canvasSelector);
  // A bundle file's bytes; its renderer is built at the last rendered size (256x256 at first).
  std::string loadBundle(std::span<const std::uint8_t> bytes);
  // A molecule file's text (already gunzipped); `fileName` gives the format and names errors.
  std::string loadMolecule(std::string_view text, const std::string& fileName);
  void setOrbit(float yaw, float pitch);
  // The pinch zoom: the picture `zoom` times the bundle's framing (render::zoomed), clamped to
  // [kMinZoom, kMaxZoom]; not a number leaves it as it is.
  static constexpr float kMinZoom = 0.25f, kMaxZoom = 8.0f;
  void setZoom(float zoom);
  float zoom() const { return zoom_; }
  // The bundle's movable lights as JSON: [{"slot", "kind", "position", "color"}], position in
  // view space in bounding radii (a direction for directional lights).
  std::string movableLights() const;
  // Moves movable light `slot` to `position` (view space), keeping its colour.
  std::string setLight(std::uint32_t slot, const std::array<float, 3>& position);
  // Draws one frame at width x height and reads it back (pixels(): RGBA8, top row first, as
  // jcf-render's PNG).
  std::string render(int width, int height);

  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  std::size_t atoms() const { return scene_ ? scene_->atoms.size() : 0; }
  std::size_t bonds() const { return scene_ ? scene_->connectors.size() : 0; }
  const std::string& warnings() const { return warnings_; }
  std::string contextInfo() const;

 private:
  std::optional<WebGlContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  std::optional<render::Scene> scene_;
  std::string warnings_;
  float yaw_ = 0, pitch_ = 0;
  float zoom_ = 1;
  int width_ = 256, height_ = 256;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace jcf::web
