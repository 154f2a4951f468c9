#pragma once

#include <GLES3/gl3.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace jcf::gles {

enum class ColorFormat { Rgba8, R8 };

// An offscreen framebuffer object: colour textures (GL_COLOR_ATTACHMENT0 + i, in the order
// given, all enabled with glDrawBuffers) and a GL_DEPTH_COMPONENT24 depth texture. Every
// attachment is an immutable, sampleable 2D texture with CLAMP_TO_EDGE and NEAREST filtering
// (ES 3.0 depth textures are not filterable; compare mode is NONE, so sample it as a float).
// Move-only; destroy it while its context is current (GL objects belong to the context).
class Framebuffer {
 public:
  // One RGBA8 colour attachment + depth.
  static std::optional<Framebuffer> create(GLsizei width, GLsizei height, std::string& error);
  // `colorFormats.size()` colour attachments (1 .. GL_MAX_DRAW_BUFFERS) + depth. On failure
  // returns nullopt and an error naming the cause, e.g. the completeness status
  // "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT". GL bindings are restored afterwards.
  static std::optional<Framebuffer> create(GLsizei width, GLsizei height,
                                           const std::vector<ColorFormat>& colorFormats,
                                           std::string& error);

  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  Framebuffer(Framebuffer&& other) noexcept;
  Framebuffer& operator=(Framebuffer&& other) noexcept;
  ~Framebuffer();

  // Binds as GL_FRAMEBUFFER (draw and read) and sets the viewport to the whole framebuffer.
  void bind() const;

  // Pixels of colour attachment `attachment` as RGBA8, width*height*4 bytes, TOP ROW FIRST
  // (GL returns the bottom row first; rows are flipped here so the result matches image files).
  // An R8 attachment reads back as (r, 0, 0, 255). Empty on an invalid attachment or a GL
  // error. Restores the read framebuffer, read buffer and pixel-pack state it touches.
  std::vector<std::uint8_t> readPixelsRgba8(std::size_t attachment = 0) const;

  GLsizei width() const { return width_; }
  GLsizei height() const { return height_; }
  GLuint handle() const { return fbo_; }
  std::size_t colorAttachmentCount() const { return colorTextures_.size(); }
  GLuint colorTexture(std::size_t index) const { return colorTextures_.at(index); }
  GLuint depthTexture() const { return depthTexture_; }

 private:
  Framebuffer() = default;
  void release() noexcept;

  GLsizei width_ = 0;
  GLsizei height_ = 0;
  GLuint fbo_ = 0;
  std::vector<GLuint> colorTextures_;
  GLuint depthTexture_ = 0;
};

}  // namespace jcf::gles
