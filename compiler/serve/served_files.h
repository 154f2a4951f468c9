#pragma once
// The files `jcfc serve` may send, and nothing else: the page's own assets by exact name from
// the web root, and the molecule files named on the command line by their URL names (served
// as the compact form of what the native readers parsed: NAME.jcfmol). A URL is
// looked up, never joined to a folder, so no path in a request reaches the file system; each
// file is resolved (symlinks followed) when served and refused unless it is a regular file still
// inside the web root, or still the molecule file given at start.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace jcf::serve {

struct ServedFile {
  std::filesystem::path path;  // canonical
  std::string contentType;
  bool molecule = false;
};

struct Resolved {
  std::optional<ServedFile> file;
  int status = 404;  // when !file: 404 not ours, 403 ours but not servable now
  std::string why;
};

// The web build's page and module (scripts/build-web): build-web/web in the working directory,
// else in the source tree jcfc was built from.
std::string webRootPath();

class ServedFiles {
 public:
  // The web root must hold every asset the page needs (scripts/build-web makes them).
  std::string setWebRoot(const std::string& directory);
  // A molecule named on the command line; its URL is moleculeUrl() of the result.
  std::string addMolecule(const std::string& file);
  const std::vector<std::string>& moleculeUrls() const { return moleculeUrls_; }

  Resolved resolve(const std::string& urlPath) const;

  static const std::vector<std::string>& assetNames();

 private:
  std::filesystem::path webRoot_;                           // canonical
  std::map<std::string, std::filesystem::path> molecules_;  // URL path -> canonical file
  std::vector<std::string> moleculeUrls_;
};

}  // namespace jcf::serve
