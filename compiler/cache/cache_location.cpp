#include "cache/cache_location.h"

#include <sys/stat.h>

#include <cstdlib>

namespace jcf::cache {

std::optional<std::filesystem::path> defaultCacheDirectory() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/')
    return std::filesystem::path(xdg) / "jcfc";
  if (const char* home = std::getenv("HOME"); home && *home)
    return std::filesystem::path(home) / ".cache" / "jcfc";
  return std::nullopt;
}

std::optional<std::string> compilerIdentity(const std::string& version,
                                            const std::string& libraries) {
  struct stat exe {};
  if (::stat("/proc/self/exe", &exe) != 0) return std::nullopt;
  return "jcfc " + version + "; " + libraries + "; executable " + std::to_string(exe.st_size) +
         " bytes, modified " + std::to_string(exe.st_mtim.tv_sec) + "." +
         std::to_string(exe.st_mtim.tv_nsec) + ", inode " + std::to_string(exe.st_ino);
}

}  // namespace jcf::cache
