#include "backend/tool_location.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "jcf/fileio/read_file.h"

namespace jcf::backend {
namespace {

namespace fs = std::filesystem;
constexpr const char* kTool = "bifrost_compiler";

bool isExecutableFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? v : "";
}

// The first line of a VERSION file ("22.3.6"), or "".
std::string versionFile(const fs::path& path) {
  std::string text;
  if (!fileio::readFileLimited(path.string(), 256, text).empty()) return "";
  text = text.substr(0, text.find_first_of("\r\n"));
  return text.find_first_not_of("0123456789.-rcdevl") == std::string::npos ? text : "";
}

// A meson build directory records its source directory.
std::string sourceOfMesonBuild(const fs::path& build) {
  std::string text;
  if (!fileio::readFileLimited((build / "meson-info" / "meson-info.json").string(), 1 << 20, text)
           .empty())
    return "";
  auto json = nlohmann::json::parse(text, nullptr, false);
  if (json.is_discarded() || !json.is_object()) return "";
  auto dirs = json.find("directories");
  if (dirs == json.end() || !dirs->is_object() || !dirs->contains("source") ||
      !(*dirs)["source"].is_string())
    return "";
  return (*dirs)["source"].get<std::string>();
}

}  // namespace

ToolLocation locateBifrostCompiler(const std::string& explicitPath) {
  ToolLocation where;
  auto tryPath = [&](const std::string& path) {
    where.looked.push_back(path);
    if (isExecutableFile(path)) where.path = path;
    return where.found();
  };
  if (!explicitPath.empty()) {
    // Absolute: the tool runs in a temporary directory, where a relative path means nothing.
    std::error_code ec;
    fs::path absolute = fs::absolute(explicitPath, ec);
    tryPath(ec ? explicitPath : absolute.lexically_normal().string());
    return where;
  }
  if (std::string dir = env("JCF_MESA_DIR"); !dir.empty() && tryPath(dir + "/bin/" + kTool))
    return where;
  if (std::string xdg = env("XDG_CACHE_HOME");
      !xdg.empty() && xdg[0] == '/' && tryPath(xdg + "/jcf-mesa/bin/" + kTool))
    return where;
  if (std::string home = env("HOME");
      !home.empty() && tryPath(home + "/.cache/jcf-mesa/bin/" + kTool))
    return where;
  std::string path = env("PATH");
  for (std::size_t start = 0; start <= path.size();) {
    std::size_t colon = std::min(path.find(':', start), path.size());
    std::string dir = path.substr(start, colon - start);
    start = colon + 1;
    if (!dir.empty() && dir[0] == '/' && tryPath(dir + "/" + kTool)) return where;
  }
  return where;
}

std::string mesaVersionOf(const std::string& toolPath) {
  std::error_code ec;
  fs::path real = fs::canonical(toolPath, ec);
  if (ec) return "unknown";
  // bifrost_compiler sits at BUILD/src/panfrost/: a few levels up is enough.
  fs::path dir = real.parent_path();
  for (int up = 0; up < 6 && !dir.empty(); ++up, dir = dir.parent_path()) {
    if (std::string source = sourceOfMesonBuild(dir); !source.empty()) {
      std::string v = versionFile(fs::path(source) / "VERSION");
      return v.empty() ? "unknown" : v;
    }
    for (const fs::path& tree : {dir, dir / "src"})
      if (fs::exists(tree / "meson.build", ec))
        if (std::string v = versionFile(tree / "VERSION"); !v.empty()) return v;
    if (dir == dir.root_path()) break;
  }
  return "unknown";
}

}  // namespace jcf::backend
