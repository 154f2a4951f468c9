#pragma once
// The pass executor: runs a bundle's pass plan on an OpenGL ES 3.0 context. The plan comes from
// the compiler; the renderer decides nothing the bundle already says. It owns the programs
// (the shader provider), the render targets, and feeds each per-frame uniform the value of its
// declared meaning (frame_values.h: camera, lights; movable lights can be changed between
// frames). It follows indices, roles and meanings; it never looks at a name.

#include <GLES3/gl3.h>

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "jcf/bundle/bundle.h"
#include "jcf/gles/program_cache.h"
#include "jcf/render/camera.h"
#include "jcf/render/frame_values.h"
#include "jcf/render/scene.h"

namespace jcf::render {

// One colour target read back (Renderer::readTarget).
struct TargetImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // RGBA8, top row first; an R8 target comes back in .r
};

struct PassTiming {
  std::string pass;
  double milliseconds = 0;  // glFinish-bracketed wall time (only with timing enabled)
};

class Renderer {
 public:
  // All render targets of one renderer together: a stated bound, checked before allocating,
  // instead of whatever the driver lets through.
  static constexpr std::uint64_t kMaxTargetBytes = std::uint64_t{2} << 30;
  // Needs a current ES 3.0 context. Refuses a bundle checkExecutable finds a problem in, and
  // targets larger than the device's texture size or kMaxTargetBytes in all (before
  // allocating). Builds every program and allocates every target; any failure (a driver that
  // rejects a shader, an incomplete framebuffer) is an error, and nothing is left half-built. With
  // a `programCache` (which must outlive the renderer), programs are linked from cached binaries
  // where the driver has them (a faster second start).
  static std::unique_ptr<Renderer> create(const bundle::Bundle& bundle, int width, int height,
                                          std::string& error,
                                          gles::ProgramBinaryCache* programCache = nullptr);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws one frame into the output target; returns "" or an error.
  std::string render(const Scene& scene, bool timePasses = false);
  // The output image, RGBA8, top row first.
  std::vector<std::uint8_t> readOutput() const;
  // Any colour target of the bundle by index (bundle::findTarget finds one by name), as it is
  // after the last render(); empty (0 x 0) for a depth target or an index out of range. For
  // accuracy measurements and tests (tests/accuracy_post, tests/stability, bench/quality), not
  // for drawing.
  TargetImage readTarget(std::uint32_t target) const;
  // The output target (readOutput's pixels) as an image.
  TargetImage readOutputImage() const { return readTarget(outputTarget_); }
  // Thin-lens camera jitter (jitterLens in camera.h) applied to every following frame until
  // changed; (0, 0) is the plain pinhole camera. For the depth-of-field reference only.
  void setLensJitter(float dx, float dy, float focusDistance);
  // The bundle's camera zoomed (camera.h zoomed) for every following frame; 1, the bundle's own
  // framing, until changed. For the browser page's pinch zoom.
  void setZoom(float zoom) { zoom_ = zoom; }
  const std::vector<PassTiming>& timings() const { return timings_; }
  // Moves a movable light (view space, bounding radii); false if the slot is not movable.
  bool setLight(std::uint32_t slot, const std::array<float, 3>& position,
                const std::array<float, 3>& linearColor);
  const bundle::Bundle& bundle() const { return bundle_; }
  int width() const { return width_; }
  int height() const { return height_; }
  gles::ProgramBinaryCache* programCache() const { return programCache_; }

 private:
  struct Texture {
    GLuint id = 0;  // a texture, or a renderbuffer when multisampled
    int width = 0, height = 0;
    bundle::TargetFormat format = bundle::TargetFormat::Rgba8;
    bool multisampled = false;
  };
  struct Program {
    GLuint id = 0;
    const bundle::Program* info = nullptr;
    std::vector<GLint> uniformLocations;  // parallel to info->uniforms
  };
  Renderer() = default;
  bool build(std::string& error);
  bool buildPrograms(std::string& error);
  void buildTargets();
  bool buildFramebuffers(std::string& error);
  GLuint buildPassFramebuffer(const bundle::Pass& pass) const;
  static bool framebufferComplete(GLuint fbo, const std::string& what, std::string& error);
  void buildGeometry();
  GLuint samplerFor(const bundle::SamplerState& state);
  void clearAttachments(const bundle::Pass& pass);
  void setPassState(const bundle::Pass& pass);
  void bindInputs(const bundle::Pass& pass, const Program& program, bool bind);
  void setFrameUniforms(const Program& p, const bundle::Pass& pass, const FrameValues& frame);
  void draw(const bundle::Pass& pass);
  void attach(GLenum framebuffer, GLenum attachment, std::uint32_t target) const;
  void buildResolveFramebuffers(const bundle::Pass& pass);
  void resolve(std::size_t passIndex, const std::vector<std::uint32_t>& invalidate);
  void invalidateAttachments(const bundle::RenderPass& group) const;
  void runRenderPass(std::size_t index, const FrameValues& frame, bool timePasses);
  void finishTiming(const bundle::Pass& pass, std::chrono::steady_clock::time_point start,
                    bool timePasses);

  bundle::Bundle bundle_;
  int width_ = 0, height_ = 0;
  std::vector<Texture> textures_;  // parallel to bundle_.targets
  std::vector<std::array<int, 2>> targetSizes_;
  std::uint32_t outputTarget_ = bundle::kNoIndex;
  std::vector<Program> programs_;     // parallel to bundle_.programs
  std::vector<GLuint> framebuffers_;  // parallel to bundle_.renderPasses (0 for a resolve)
  // Resolve passes: a (read, draw) framebuffer pair per resolve; empty for other passes.
  std::vector<std::vector<std::array<GLuint, 2>>> resolveFramebuffers_;
  std::map<std::array<std::uint32_t, 3>, GLuint> samplers_;  // by (filter, wrap, compare)
  std::map<bundle::DrawObject, GLuint> vaos_;
  std::vector<GLuint> buffers_;
  GLuint atomInstances_ = 0, connectorInstances_ = 0;
  std::size_t atomCount_ = 0, connectorCount_ = 0;
  std::vector<PassTiming> timings_;
  gles::ProgramBinaryCache* programCache_ = nullptr;
  std::array<float, 3> lensJitter_{0, 0, 0};  // dx, dy, focus distance
  float zoom_ = 1;
};

// Replaces `current` with a renderer for `next` (the paper's "change the style without
// rebuilding the app"), between frames. The new one is fully built first: if `next` fails
// (a bad bundle, a shader the driver rejects), `current` stays as it was and keeps working,
// and the error is returned. The new renderer uses the old one's program cache. Returns "" on
// success.
std::string reloadBundle(std::unique_ptr<Renderer>& current, const bundle::Bundle& next);

}  // namespace jcf::render
