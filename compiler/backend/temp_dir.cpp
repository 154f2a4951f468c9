#include "backend/temp_dir.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

namespace jcf::backend {

std::optional<TempDir> TempDir::create(const std::string& prefix, std::string& error) {
  const char* tmp = std::getenv("TMPDIR");
  std::string base = tmp && *tmp == '/' ? tmp : "/tmp";
  std::string pattern = base + "/" + prefix + "XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!::mkdtemp(name.data())) {
    error = "cannot create a temporary directory in " + base + ": " + std::strerror(errno);
    return std::nullopt;
  }
  return TempDir(std::string(name.data()));
}

TempDir::TempDir(TempDir&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }

TempDir::~TempDir() {
  if (path_.empty()) return;
  std::error_code ec;  // a leftover temporary is not worth an exception in a destructor
  std::filesystem::remove_all(path_, ec);
}

}  // namespace jcf::backend
