#include "serve/served_files.h"

#include <algorithm>

#ifndef JCF_SOURCE_DIR
#define JCF_SOURCE_DIR "."
#endif

namespace jcf::serve {
namespace {

std::string contentTypeOf(const std::string& name) {
  auto endsWith = [&](std::string_view suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".html")) return "text/html; charset=utf-8";
  if (endsWith(".js")) return "text/javascript; charset=utf-8";
  if (endsWith(".wasm")) return "application/wasm";
  return "application/octet-stream";
}

// A URL-safe name: letters, digits, '-', '_', '.', never a leading dot.
std::string urlName(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '-' || c == '_' || c == '.';
    out.push_back(plain ? c : '_');
  }
  if (out.empty() || out[0] == '.') out.insert(out.begin(), '_');
  return out;
}

bool isInside(const std::filesystem::path& file, const std::filesystem::path& root) {
  auto [r, f] = std::mismatch(root.begin(), root.end(), file.begin(), file.end());
  return r == root.end() && f != file.end();
}

}  // namespace

std::string webRootPath() {
  std::error_code error;
  if (std::filesystem::is_directory("build-web/web", error)) return "build-web/web";
  return std::string(JCF_SOURCE_DIR) + "/build-web/web";
}

const std::vector<std::string>& ServedFiles::assetNames() {
  static const std::vector<std::string> names{"serve.html", "app.js", "serve.js", "jcf_web.js",
                                              "jcf_web.wasm"};
  return names;
}

std::string ServedFiles::setWebRoot(const std::string& directory) {
  std::error_code ec;
  webRoot_ = std::filesystem::canonical(directory, ec);
  if (ec || !std::filesystem::is_directory(webRoot_, ec))
    return "the web page is not at " + directory +
           " (build it with scripts/build-web, or give --web-root DIR)";
  for (const std::string& name : assetNames())
    if (!std::filesystem::is_regular_file(webRoot_ / name, ec))
      return directory + " has no " + name + " (rebuild it with scripts/build-web)";
  return {};
}

std::string ServedFiles::addMolecule(const std::string& file) {
  std::error_code ec;
  std::filesystem::path canonical = std::filesystem::canonical(file, ec);
  if (ec) return "--molecule " + file + ": " + ec.message();
  if (!std::filesystem::is_regular_file(canonical, ec))
    return "--molecule " + file + ": not a regular file";
  // The index keeps two molecules of one name apart; the page gets what the native readers
  // parsed, in the compact form (.jcfmol), so it needs no parser of the file's format.
  const std::string url = "/molecule/" + std::to_string(moleculeUrls_.size()) + "/" +
                          urlName(std::filesystem::path(file).filename().string()) + ".jcfmol";
  molecules_[url] = canonical;
  moleculeUrls_.push_back(url);
  return {};
}

Resolved ServedFiles::resolve(const std::string& urlPath) const {
  std::filesystem::path expected;
  std::string name;
  if (auto m = molecules_.find(urlPath); m != molecules_.end()) {
    expected = m->second;
    name = m->second.filename().string();
  } else {
    const std::string asset = urlPath == "/" ? "serve.html" : urlPath.substr(1);
    const auto& names = assetNames();
    if (urlPath.empty() || std::find(names.begin(), names.end(), asset) == names.end())
      return {std::nullopt, 404, "not found"};
    expected = webRoot_ / asset;
    name = asset;
  }
  // Resolved now, not at start: a file replaced by a symlink out of its root since is refused.
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::canonical(expected, ec);
  if (ec) return {std::nullopt, 404, "not found"};
  const bool allowed =
      molecules_.count(urlPath) ? canonical == expected : isInside(canonical, webRoot_);
  if (!allowed) return {std::nullopt, 403, "refused: the file leads out of the served files"};
  if (!std::filesystem::is_regular_file(canonical, ec))
    return {std::nullopt, 403, "refused: not a regular file"};
  return {ServedFile{canonical, contentTypeOf(name), molecules_.count(urlPath) > 0}, 200, ""};
}

}  // namespace jcf::serve
