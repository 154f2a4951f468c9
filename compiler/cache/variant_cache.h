#pragma once
// A content-addressed store of compiled variants on disk, shared by concurrent jcfc processes.
//
// An entry's file name is the SHA-256 of the compiler's identity and the entry's key, so a new
// jcfc (another build, other libraries, other uber-shaders) never reads an old one's entries.
// Each file holds its key and a SHA-256 of its contents: a torn, truncated or edited entry is
// detected on load, reported, and rebuilt by the caller. Entries are written to a temporary
// file and renamed, so readers only ever see whole files; two processes storing one entry
// each rename a whole, identical file. The cache never fails a compile: an unreadable or
// unwritable directory only costs the reuse (and says so once).

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace jcf::cache {

// Entries larger than this are neither stored nor read (a variant is tens of kilobytes).
inline constexpr std::uint64_t kMaxEntryBytes = 64ull << 20;
inline constexpr std::uint64_t kDefaultMaxBytes = 512ull << 20;

struct CacheStats {
  std::size_t hits = 0, misses = 0, stored = 0, corrupt = 0, evicted = 0;
};

class VariantCache {
 public:
  // `identity` names the compiler (compilerIdentity()); `maxBytes` bounds the directory.
  VariantCache(std::filesystem::path directory, std::string identity,
               std::uint64_t maxBytes = kDefaultMaxBytes);

  // The entry's payload, or nullopt when absent or corrupt (then a warning is recorded).
  std::optional<std::vector<std::uint8_t>> load(std::string_view key);
  void store(std::string_view key, std::span<const std::uint8_t> payload);
  // The caller could not decode a loaded payload: counted and reported as corrupt, and the
  // caller's rebuilt store() replaces it.
  void reject(std::string_view key, const std::string& why);

  // Removes the least recently used entries until the directory holds at most 3/4 of the
  // limit, if it holds more than the limit. Runs only after this process stored something.
  void evictIfOverLimit();

  CacheStats stats() const;
  // What went wrong (corrupt entries, an unwritable directory), in order, each said once.
  std::vector<std::string> warnings() const;
  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path entryPath(std::string_view key) const;
  void warn(std::string message);

  std::filesystem::path directory_;
  std::string identity_;
  std::uint64_t maxBytes_;
  std::atomic<std::size_t> hits_{0}, misses_{0}, stored_{0}, corrupt_{0}, evicted_{0};
  mutable std::mutex warningsMutex_;
  std::vector<std::string> warnings_;
  bool storeFailed_ = false;  // guarded by warningsMutex_
};

// Encodes and checks one entry file (exposed for tests that corrupt entries on purpose).
std::vector<std::uint8_t> encodeEntry(std::string_view key, std::span<const std::uint8_t> payload);
// The payload, or nullopt with `problem` set when the bytes are not a whole entry for `key`.
std::optional<std::vector<std::uint8_t>> decodeEntry(std::span<const std::uint8_t> bytes,
                                                     std::string_view key, std::string& problem);

}  // namespace jcf::cache
