#pragma once
// The key of a program by its content: SHA-256 (hex) of the vertex ESSL, one NUL byte and the
// fragment ESSL. The JSON report carries it so that measured figures (Mesa's, a phone's) can be
// tabled by program content, whatever the program is called in a config.

#include <string>
#include <string_view>

namespace jcf::backend {

std::string sourceDigest(std::string_view vertexEssl, std::string_view fragmentEssl);

}  // namespace jcf::backend
