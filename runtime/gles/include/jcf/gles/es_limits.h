#pragma once

#include <GLES3/gl3.h>

#include <string>
#include <vector>

namespace jcf::gles {

// Implementation limits that decide whether a shader variant can run on an ES 3.0 device.
// llvmpipe reports far more than a phone must give: budget against es30Minimums().
struct EsLimits {
  GLint maxVertexUniformVectors = 0;
  GLint maxFragmentUniformVectors = 0;
  GLint maxVaryingVectors = 0;
  GLint maxTextureImageUnits = 0;  // fragment stage
  GLint maxDrawBuffers = 0;
  GLint64 maxUniformBlockSize = 0;  // bytes
  GLint maxVertexAttribs = 0;

  // Queries the current context (needs one current on this thread).
  static EsLimits query();
  // The minimums that the OpenGL ES 3.0 specification guarantees.
  static EsLimits es30Minimums();

  // One line per field of *this that is below the same field of `required`, e.g.
  // "GL_MAX_VARYING_VECTORS: 8 < 15". Empty when every field is at least `required`.
  std::vector<std::string> shortfalls(const EsLimits& required) const;
};

}  // namespace jcf::gles
