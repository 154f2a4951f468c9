#include "jcf/gles/es_limits.h"

namespace jcf::gles {
namespace {

GLint getInt(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return value;
}

template <typename T>
void compare(std::vector<std::string>& out, const char* name, T have, T need) {
  if (have < need)
    out.push_back(std::string(name) + ": " + std::to_string(have) + " < " + std::to_string(need));
}

}  // namespace

EsLimits EsLimits::query() {
  EsLimits limits;
  limits.maxVertexUniformVectors = getInt(GL_MAX_VERTEX_UNIFORM_VECTORS);
  limits.maxFragmentUniformVectors = getInt(GL_MAX_FRAGMENT_UNIFORM_VECTORS);
  limits.maxVaryingVectors = getInt(GL_MAX_VARYING_VECTORS);
  limits.maxTextureImageUnits = getInt(GL_MAX_TEXTURE_IMAGE_UNITS);
  limits.maxDrawBuffers = getInt(GL_MAX_DRAW_BUFFERS);
  GLint64 blockSize = 0;
  glGetInteger64v(GL_MAX_UNIFORM_BLOCK_SIZE, &blockSize);
  limits.maxUniformBlockSize = blockSize;
  limits.maxVertexAttribs = getInt(GL_MAX_VERTEX_ATTRIBS);
  return limits;
}

EsLimits EsLimits::es30Minimums() {
  EsLimits limits;
  limits.maxVertexUniformVectors = 256;
  limits.maxFragmentUniformVectors = 224;
  limits.maxVaryingVectors = 15;
  limits.maxTextureImageUnits = 16;
  limits.maxDrawBuffers = 4;
  limits.maxUniformBlockSize = 16384;
  limits.maxVertexAttribs = 16;
  return limits;
}

std::vector<std::string> EsLimits::shortfalls(const EsLimits& required) const {
  std::vector<std::string> out;
  compare(out, "GL_MAX_VERTEX_UNIFORM_VECTORS", maxVertexUniformVectors,
          required.maxVertexUniformVectors);
  compare(out, "GL_MAX_FRAGMENT_UNIFORM_VECTORS", maxFragmentUniformVectors,
          required.maxFragmentUniformVectors);
  compare(out, "GL_MAX_VARYING_VECTORS", maxVaryingVectors, required.maxVaryingVectors);
  compare(out, "GL_MAX_TEXTURE_IMAGE_UNITS", maxTextureImageUnits, required.maxTextureImageUnits);
  compare(out, "GL_MAX_DRAW_BUFFERS", maxDrawBuffers, required.maxDrawBuffers);
  compare(out, "GL_MAX_UNIFORM_BLOCK_SIZE", maxUniformBlockSize, required.maxUniformBlockSize);
  compare(out, "GL_MAX_VERTEX_ATTRIBS", maxVertexAttribs, required.maxVertexAttribs);
  return out;
}

}  // namespace jcf::gles
