#pragma once

#include <GLES3/gl3.h>

#include <string>
#include <string_view>

namespace jcf::gles {

// "GL_INVALID_ENUM", ... ; unknown values as "GL error 0x1234".
std::string glErrorName(GLenum error);

// "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT", ... ; unknown values as "framebuffer status 0x1234".
std::string framebufferStatusName(GLenum status);

// Drains the GL error queue. Returns "" when there was no error, otherwise
// "<where>: GL_INVALID_VALUE (0x0501)" (several errors separated by ", ").
std::string checkGlError(std::string_view where);

}  // namespace jcf::gles
