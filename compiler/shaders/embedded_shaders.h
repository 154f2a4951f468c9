#pragma once
// The uber-shader sources of shader_src/, embedded into jcfc at build time so that the
// compiler is one self-contained binary and a bundle depends only on the jcfc that made it.

#include <optional>
#include <string_view>
#include <vector>

namespace jcf::shaders {

// `path` is relative to shader_src/, e.g. "surface/atom.vert".
std::optional<std::string_view> findShaderSource(std::string_view path);
std::vector<std::string_view> shaderPaths();

}  // namespace jcf::shaders
