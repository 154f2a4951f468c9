#include "session/compile_setup.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <ostream>
#include <span>
#include <thread>

#include "cache/cache_location.h"
#include "jcf/bundle/checksum.h"
#include "jcf/spirv/versions.hpp"
#include "shaders/embedded_shaders.h"

#ifndef JCF_VERSION
#define JCF_VERSION "0.0.0"
#endif

#ifndef JCF_PROFILE_DIR
#define JCF_PROFILE_DIR "configs/budgets"
#endif

namespace jcf::session {
namespace {

// The uber-shaders are compiled into jcfc, so the executable's identity covers them already;
// their digest makes the dependency explicit (raw SHA-256 bytes: the identity is hashed).
std::string shaderSourcesDigest() {
  std::string all;
  for (std::string_view path : shaders::shaderPaths()) {
    all.append(path);
    all.push_back('\0');
    all.append(*shaders::findShaderSource(path));
    all.push_back('\0');
  }
  const auto digest =
      bundle::sha256(std::span(reinterpret_cast<const std::uint8_t*>(all.data()), all.size()));
  return std::string(digest.begin(), digest.end());
}

}  // namespace

std::string profilePath(const std::string& profile) {
  bool isPath = profile.find('/') != std::string::npos ||
                (profile.size() > 5 && profile.compare(profile.size() - 5, 5, ".json") == 0);
  if (isPath) return profile;
  std::string local = "configs/budgets/" + profile + ".json";
  if (std::filesystem::exists(local)) return local;
  // An installed jcfc (bin/jcfc) finds the profiles installed beside it in
  // share/jcf-render/budgets; a build-tree jcfc finds them in the source tree.
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed =
        exe.parent_path().parent_path() / "share/jcf-render/budgets" / (profile + ".json");
    if (std::filesystem::exists(installed, error)) return installed.string();
  }
  return std::string(JCF_PROFILE_DIR) + "/" + profile + ".json";
}

std::unique_ptr<cache::VariantCache> openCache(const CacheSettings& settings, std::ostream& out) {
  if (settings.disabled) return nullptr;
  std::optional<std::filesystem::path> dir;
  if (!settings.directory.empty())
    dir = settings.directory;
  else
    dir = cache::defaultCacheDirectory();
  auto identity = cache::compilerIdentity(
      JCF_VERSION, spirv::libraryVersions() + "; shader_src " + shaderSourcesDigest());
  if (!dir || !identity) {
    if (settings.verbose)
      out << "variant cache: off (" << (dir ? "the executable cannot be examined" : "no HOME")
          << ")\n";
    return nullptr;
  }
  return std::make_unique<cache::VariantCache>(*dir, *identity, settings.maxMegabytes << 20u);
}

void reportCache(const cache::VariantCache& cache, bool verbose, std::ostream& out,
                 std::ostream& err) {
  for (const std::string& w : cache.warnings()) err << "jcfc: warning: " << w << "\n";
  if (!verbose) return;
  const cache::CacheStats s = cache.stats();
  out << "variant cache " << cache.directory().string() << ": " << s.hits << " read, " << s.misses
      << " not there, " << s.stored << " stored, " << s.corrupt << " corrupt (rebuilt), "
      << s.evicted << " evicted\n";
}

int threadCount(int requested) {
  return requested > 0 ? requested
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace jcf::session
