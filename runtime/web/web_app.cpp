#include "web_app.h"

#include <algorithm>
#include <cmath>

#include "jcf/bundle/codec.h"
#include "jcf/molecule/molecule.hpp"
#include "jcf/render/camera.h"
#include "jcf/scene/molecule_scene.h"
#include "jcf/scene/orbit.h"

namespace jcf::web {

std::string WebApp::init(const std::string& canvasSelector) {
  if (context_) return "";
  std::string error;
  context_ = WebGlContext::create(canvasSelector, error);
  return error;
}

std::string WebApp::loadBundle(std::span<const std::uint8_t> bytes) {
  if (!context_) return "no WebGL 2 context (init failed)";
  bundle::ReadResult read = bundle::readBundle(bytes);
  if (!read.bundle) return "bad bundle: " + read.error;
  if (renderer_) return render::reloadBundle(renderer_, *read.bundle);
  std::string error;
  renderer_ = render::Renderer::create(*read.bundle, width_, height_, error);
  return renderer_ ? "" : "the bundle does not run here: " + error;
}

std::string WebApp::loadMolecule(std::string_view text, const std::string& fileName) {
  const std::optional<molecule::Format> format = molecule::formatFromPath(fileName);
  if (!format)
    return fileName +
           ": unknown molecule file extension; use .xyz, .mol, .sdf, .pdb, .ent, .cif, "
           ".mmcif (also .gz)";
  molecule::ReadResult read = molecule::readMoleculeText(text, *format, fileName);
  if (!read.molecule) return read.error;
  if (read.molecule->atoms.empty()) return fileName + ": the file has no atoms";
  warnings_.clear();
  for (const std::string& w : read.warnings) warnings_ += w + "\n";
  scene_ = scene::sceneOf(*read.molecule);
  return "";
}

void WebApp::setOrbit(float yaw, float pitch) {
  yaw_ = yaw;
  pitch_ = pitch;
}

void WebApp::setZoom(float zoom) {
  if (!std::isnan(zoom)) zoom_ = std::clamp(zoom, kMinZoom, kMaxZoom);
}

std::string WebApp::movableLights() const {
  std::string out = "[";
  if (renderer_)
    for (const bundle::RuntimeLight& l : renderer_->bundle().lights) {
      if (!l.movable) continue;
      auto vec = [](const std::array<float, 3>& v) {
        return "[" + std::to_string(v[0]) + "," + std::to_string(v[1]) + "," +
               std::to_string(v[2]) + "]";
      };
      if (out.size() > 1) out += ",";
      out += "{\"slot\":" + std::to_string(l.slot) + ",\"kind\":\"" +
             (l.kind == bundle::LightKind::Point ? "point" : "directional") +
             "\",\"position\":" + vec(l.position) + ",\"color\":" + vec(l.color) + "}";
    }
  return out + "]";
}

std::string WebApp::setLight(std::uint32_t slot, const std::array<float, 3>& position) {
  if (!renderer_) return "no bundle loaded";
  for (const bundle::RuntimeLight& l : renderer_->bundle().lights)
    if (l.slot == slot && l.movable) {
      const std::array<float, 3> color = l.color;
      renderer_->setLight(slot, position, color);
      return "";
    }
  return "light slot " + std::to_string(slot) + " is not movable in this bundle";
}

std::string WebApp::render(int width, int height) {
  if (!renderer_) return "no bundle loaded";
  if (!scene_) return "no molecule loaded";
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    return "size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1..8192";
  if (width != renderer_->width() || height != renderer_->height()) {
    // Targets are sized at creation: a new size is a new renderer for the same bundle.
    std::string error;
    auto resized = render::Renderer::create(renderer_->bundle(), width, height, error);
    if (!resized) return "cannot render at this size: " + error;
    renderer_ = std::move(resized);
  }
  width_ = width;
  height_ = height;
  // Set on every frame: a new bundle or size is a new renderer, at zoom 1.
  renderer_->setZoom(zoom_);
  const render::FrameCamera camera = render::frameScene(
      renderer_->bundle().camera, *scene_, static_cast<float>(width) / static_cast<float>(height));
  if (std::string error = renderer_->render(scene::orbited(*scene_, camera.view, yaw_, pitch_));
      !error.empty())
    return error;
  pixels_ = renderer_->readOutput();
  return "";
}

std::string WebApp::contextInfo() const {
  return context_ ? context_->renderer() + ", " + context_->version() : "no context";
}

}  // namespace jcf::web
