#pragma once
// A Make-style depfile ("OUTPUT: INPUT..."), as GCC's -MD writes and Ninja and CMake's DEPFILE
// read: the files a compile read, so the build reruns it when one of them changes.

#include <span>
#include <string>

namespace jcf::cli {

// One rule, paths made absolute, spaces, '#' and '$' escaped; ends with a line break.
std::string depfileText(const std::string& output, std::span<const std::string> inputs);

}  // namespace jcf::cli
