#include "jcf/gles/framebuffer.h"

#include <algorithm>
#include <utility>

#include "jcf/gles/gl_error.h"

namespace jcf::gles {
namespace {

GLint getInt(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

GLuint makeTexture(GLenum internalFormat, GLsizei width, GLsizei height) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexStorage2D(GL_TEXTURE_2D, 1, internalFormat, width, height);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

}  // namespace

std::optional<Framebuffer> Framebuffer::create(GLsizei width, GLsizei height, std::string& error) {
  return create(width, height, {ColorFormat::Rgba8}, error);
}

std::optional<Framebuffer> Framebuffer::create(GLsizei width, GLsizei height,
                                               const std::vector<ColorFormat>& colorFormats,
                                               std::string& error) {
  const GLint maxSize = getInt(GL_MAX_TEXTURE_SIZE);
  if (width <= 0 || height <= 0 || width > maxSize || height > maxSize) {
    error = "framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
            " outside 1.." + std::to_string(maxSize);
    return std::nullopt;
  }
  const GLint maxAttachments =
      std::min(getInt(GL_MAX_DRAW_BUFFERS), getInt(GL_MAX_COLOR_ATTACHMENTS));
  if (colorFormats.empty() || colorFormats.size() > static_cast<std::size_t>(maxAttachments)) {
    error = std::to_string(colorFormats.size()) + " colour attachments requested, 1.." +
            std::to_string(maxAttachments) + " supported";
    return std::nullopt;
  }
  checkGlError("");  // start from a clean error queue

  const GLint previousDraw = getInt(GL_DRAW_FRAMEBUFFER_BINDING);
  const GLint previousRead = getInt(GL_READ_FRAMEBUFFER_BINDING);
  const GLint previousTexture = getInt(GL_TEXTURE_BINDING_2D);

  Framebuffer fb;
  fb.width_ = width;
  fb.height_ = height;
  glGenFramebuffers(1, &fb.fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fb.fbo_);
  std::vector<GLenum> drawBuffers;
  for (std::size_t i = 0; i < colorFormats.size(); ++i) {
    const GLenum format = colorFormats[i] == ColorFormat::R8 ? GL_R8 : GL_RGBA8;
    fb.colorTextures_.push_back(makeTexture(format, width, height));
    const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
    glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, fb.colorTextures_.back(), 0);
    drawBuffers.push_back(attachment);
  }
  fb.depthTexture_ = makeTexture(GL_DEPTH_COMPONENT24, width, height);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, fb.depthTexture_, 0);
  glDrawBuffers(static_cast<GLsizei>(drawBuffers.size()), drawBuffers.data());
  glReadBuffer(GL_COLOR_ATTACHMENT0);

  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  const std::string glError = checkGlError("creating the framebuffer");

  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousTexture));

  if (!glError.empty()) {
    error = glError;
    return std::nullopt;
  }
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    error = "framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
            " incomplete: " + framebufferStatusName(status);
    return std::nullopt;
  }
  return fb;
}

Framebuffer::Framebuffer(Framebuffer&& other) noexcept
    : width_(std::exchange(other.width_, 0)),
      height_(std::exchange(other.height_, 0)),
      fbo_(std::exchange(other.fbo_, 0u)),
      colorTextures_(std::exchange(other.colorTextures_, {})),
      depthTexture_(std::exchange(other.depthTexture_, 0u)) {}

Framebuffer& Framebuffer::operator=(Framebuffer&& other) noexcept {
  if (this != &other) {
    release();
    width_ = std::exchange(other.width_, 0);
    height_ = std::exchange(other.height_, 0);
    fbo_ = std::exchange(other.fbo_, 0u);
    colorTextures_ = std::exchange(other.colorTextures_, {});
    depthTexture_ = std::exchange(other.depthTexture_, 0u);
  }
  return *this;
}

Framebuffer::~Framebuffer() { release(); }

void Framebuffer::release() noexcept {
  if (fbo_ != 0) glDeleteFramebuffers(1, &fbo_);
  if (!colorTextures_.empty()) {
    glDeleteTextures(static_cast<GLsizei>(colorTextures_.size()), colorTextures_.data());
  }
  if (depthTexture_ != 0) glDeleteTextures(1, &depthTexture_);
  fbo_ = 0;
  colorTextures_.clear();
  depthTexture_ = 0;
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

std::vector<std::uint8_t> Framebuffer::readPixelsRgba8(std::size_t attachment) const {
  if (fbo_ == 0 || attachment >= colorTextures_.size()) return {};
  checkGlError("");

  const GLint previousRead = getInt(GL_READ_FRAMEBUFFER_BINDING);
  const GLint previousPackBuffer = getInt(GL_PIXEL_PACK_BUFFER_BINDING);
  const GLint previousAlignment = getInt(GL_PACK_ALIGNMENT);
  const GLint previousRowLength = getInt(GL_PACK_ROW_LENGTH);
  const GLint previousSkipRows = getInt(GL_PACK_SKIP_ROWS);
  const GLint previousSkipPixels = getInt(GL_PACK_SKIP_PIXELS);

  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  const GLint previousReadBuffer = getInt(GL_READ_BUFFER);
  glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_SKIP_ROWS, 0);
  glPixelStorei(GL_PACK_SKIP_PIXELS, 0);

  const std::size_t rowBytes = static_cast<std::size_t>(width_) * 4;
  const std::size_t rows = static_cast<std::size_t>(height_);
  std::vector<std::uint8_t> pixels(rowBytes * rows);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());

  glReadBuffer(static_cast<GLenum>(previousReadBuffer));
  glPixelStorei(GL_PACK_ALIGNMENT, previousAlignment);
  glPixelStorei(GL_PACK_ROW_LENGTH, previousRowLength);
  glPixelStorei(GL_PACK_SKIP_ROWS, previousSkipRows);
  glPixelStorei(GL_PACK_SKIP_PIXELS, previousSkipPixels);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(previousPackBuffer));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
  if (!checkGlError("glReadPixels").empty()) return {};

  // GL's origin is the bottom-left corner: flip so that row 0 is the top row.
  for (std::size_t top = 0, bottom = rows - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(top * rowBytes),
                     pixels.begin() + static_cast<std::ptrdiff_t>((top + 1) * rowBytes),
                     pixels.begin() + static_cast<std::ptrdiff_t>(bottom * rowBytes));
  }
  return pixels;
}

}  // namespace jcf::gles
