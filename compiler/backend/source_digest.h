#pragma once
// The key of a program by its content: SHA-256 (hex) of the vertex ESSL, one NUL byte and the
// fragment ESSL, with SPIRV-Cross's numbered temporaries (`_1118`, `hp_copy_897`) renumbered in
// order of appearance per stage, so that an edit of the uber-shaders that leaves a variant's
// code alone leaves its key alone. The JSON report carries it so that measured figures (Mesa's,
// a phone's) can be tabled by program content, whatever the program is called in a config.

#include <string>
#include <string_view>

namespace jcf::backend {

std::string sourceDigest(std::string_view vertexEssl, std::string_view fragmentEssl);

}  // namespace jcf::backend
