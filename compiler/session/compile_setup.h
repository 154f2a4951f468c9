#pragma once
// What a jcfc session sets up before its first compile, shared by `compile` and `serve`: where a
// budget profile is found, the disk variant cache, the thread count.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "cache/variant_cache.h"

namespace jcf::session {

// NAME -> configs/budgets/NAME.json (next to the working directory, else beside an installed
// jcfc, else the source tree); anything with a slash or ending in .json is a path.
std::string profilePath(const std::string& profile);

struct CacheSettings {
  std::string directory;  // "" = the default (XDG cache directory)
  bool disabled = false;
  std::uint64_t maxMegabytes = 512;
  bool verbose = false;
};

// The variant cache for this compiler, or null (disabled, no HOME, or an unreadable executable;
// verbose says which).
std::unique_ptr<cache::VariantCache> openCache(const CacheSettings& settings, std::ostream& out);
// Its warnings, and with verbose its totals.
void reportCache(const cache::VariantCache& cache, bool verbose, std::ostream& out,
                 std::ostream& err);

// -j N, or one thread per hardware thread for 0.
int threadCount(int requested);

}  // namespace jcf::session
