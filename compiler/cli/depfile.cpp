#include "cli/depfile.h"

#include <filesystem>

namespace jcf::cli {
namespace {

std::string escaped(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  std::string out;
  for (char c : ec ? path : absolute.lexically_normal().string()) {
    if (c == ' ' || c == '#' || c == '\\') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

std::string depfileText(const std::string& output, std::span<const std::string> inputs) {
  std::string text = escaped(output) + ":";
  for (const std::string& input : inputs) text += " \\\n  " + escaped(input);
  return text + "\n";
}

}  // namespace jcf::cli
