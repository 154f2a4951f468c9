// The module's C entry points for app.js (ccall/cwrap). Strings come back as pointers to a
// buffer that stays valid until the next call; "" means success. Exceptions stop here: readers
// and the renderer report errors as values, this only turns a bad_alloc into a message.
#include <emscripten/emscripten.h>

#include <exception>
#include <new>
#include <string>

#include "web_app.h"

namespace {

jcf::web::WebApp app;
std::string answer;

template <class F>
const char* guarded(F&& f) {
  try {
    answer = f();
  } catch (const std::bad_alloc&) {
    answer = "out of memory";
  } catch (const std::exception& e) {
    answer = std::string("internal error: ") + e.what();
  }
  return answer.c_str();
}

}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE const char* jcf_init(const char* canvasSelector) {
  return guarded([&] { return app.init(canvasSelector); });
}

EMSCRIPTEN_KEEPALIVE const char* jcf_load_bundle(const std::uint8_t* bytes, int size) {
  return guarded([&] {
    return app.loadBundle({bytes, static_cast<std::size_t>(size < 0 ? 0 : size)});
  });
}

EMSCRIPTEN_KEEPALIVE const char* jcf_load_molecule(const char* text, int size,
                                                   const char* fileName) {
  return guarded([&] {
    return app.loadMolecule({text, static_cast<std::size_t>(size < 0 ? 0 : size)}, fileName);
  });
}

EMSCRIPTEN_KEEPALIVE void jcf_set_orbit(float yaw, float pitch) { app.setOrbit(yaw, pitch); }

// Returns the zoom in effect (clamped).
EMSCRIPTEN_KEEPALIVE float jcf_set_zoom(float zoom) {
  app.setZoom(zoom);
  return app.zoom();
}

EMSCRIPTEN_KEEPALIVE const char* jcf_movable_lights() {
  return guarded([&] { return app.movableLights(); });
}

EMSCRIPTEN_KEEPALIVE const char* jcf_set_light(int slot, float x, float y, float z) {
  return guarded([&] {
    if (slot < 0) return std::string("no light slot ") + std::to_string(slot);
    return app.setLight(static_cast<std::uint32_t>(slot), {x, y, z});
  });
}

EMSCRIPTEN_KEEPALIVE const char* jcf_render(int width, int height) {
  return guarded([&] { return app.render(width, height); });
}

EMSCRIPTEN_KEEPALIVE const std::uint8_t* jcf_pixels() { return app.pixels().data(); }
EMSCRIPTEN_KEEPALIVE int jcf_pixels_size() { return static_cast<int>(app.pixels().size()); }
EMSCRIPTEN_KEEPALIVE int jcf_atoms() { return static_cast<int>(app.atoms()); }
EMSCRIPTEN_KEEPALIVE int jcf_bonds() { return static_cast<int>(app.bonds()); }

EMSCRIPTEN_KEEPALIVE const char* jcf_warnings() {
  return guarded([&] { return app.warnings(); });
}

EMSCRIPTEN_KEEPALIVE const char* jcf_context_info() {
  return guarded([&] { return app.contextInfo(); });
}

}  // extern "C"
