#include "cache/variant_cache.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <system_error>

#include "jcf/bundle/checksum.h"
#include "jcf/fileio/atomic_write.h"
#include "jcf/fileio/read_file.h"

namespace jcf::cache {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[8] = {'J', 'C', 'F', 'C', 'A', 'C', 'H', 'E'};
constexpr std::uint32_t kEntryVersion = 1;
constexpr std::size_t kDigestBytes = 32;

std::span<const std::uint8_t> bytesOf(std::string_view text) {
  return {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()};
}

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void putU64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
std::uint64_t getLittleEndian(std::span<const std::uint8_t> bytes, std::size_t at, int width) {
  std::uint64_t v = 0;
  for (int i = 0; i < width; ++i) v |= std::uint64_t{bytes[at + i]} << (8 * i);
  return v;
}

std::string hex(std::span<const std::uint8_t> bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::uint8_t b : bytes) {
    out.push_back(digits[b >> 4]);
    out.push_back(digits[b & 15]);
  }
  return out;
}

bool isEntryName(const std::string& name) {
  return name.size() == 62 && name.find_first_not_of("0123456789abcdef") == std::string::npos;
}

}  // namespace

std::vector<std::uint8_t> encodeEntry(std::string_view key, std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> out(std::begin(kMagic), std::end(kMagic));
  putU32(out, kEntryVersion);
  putU32(out, static_cast<std::uint32_t>(key.size()));
  out.insert(out.end(), key.begin(), key.end());
  putU64(out, payload.size());
  out.insert(out.end(), payload.begin(), payload.end());
  const auto digest = bundle::sha256(out);
  out.insert(out.end(), digest.begin(), digest.end());
  return out;
}

std::optional<std::vector<std::uint8_t>> decodeEntry(std::span<const std::uint8_t> bytes,
                                                     std::string_view key, std::string& problem) {
  const std::size_t fixed = sizeof kMagic + 4 + 4 + 8 + kDigestBytes;
  if (bytes.size() < fixed + key.size()) {
    problem = "truncated (" + std::to_string(bytes.size()) + " bytes)";
    return std::nullopt;
  }
  const auto body = bytes.first(bytes.size() - kDigestBytes);
  const auto digest = bundle::sha256(body);
  if (!std::equal(digest.begin(), digest.end(), bytes.end() - kDigestBytes)) {
    problem = "its checksum does not match its contents";
    return std::nullopt;
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0 ||
      getLittleEndian(bytes, 8, 4) != kEntryVersion) {
    problem = "not a version-1 cache entry";
    return std::nullopt;
  }
  const std::uint64_t keySize = getLittleEndian(bytes, 12, 4);
  const std::size_t keyAt = 16;
  if (keySize != key.size() || !std::equal(key.begin(), key.end(), bytes.begin() + keyAt)) {
    problem = "it holds another key (a hash collision or a misplaced file)";
    return std::nullopt;
  }
  const std::size_t payloadAt = keyAt + key.size() + 8;
  const std::uint64_t payloadSize = getLittleEndian(bytes, keyAt + key.size(), 8);
  if (payloadSize != body.size() - payloadAt) {
    problem = "its payload length disagrees with its size";
    return std::nullopt;
  }
  return std::vector<std::uint8_t>(body.begin() + static_cast<std::ptrdiff_t>(payloadAt),
                                   body.end());
}

VariantCache::VariantCache(fs::path directory, std::string identity, std::uint64_t maxBytes)
    : directory_(std::move(directory)), identity_(std::move(identity)), maxBytes_(maxBytes) {}

fs::path VariantCache::entryPath(std::string_view key) const {
  std::string named = identity_;
  named.push_back('\0');
  named.append(key);
  const std::string digest = hex(bundle::sha256(bytesOf(named)));
  return directory_ / digest.substr(0, 2) / digest.substr(2);
}

std::optional<std::vector<std::uint8_t>> VariantCache::load(std::string_view key) {
  const fs::path path = entryPath(key);
  std::string text;
  if (!fileio::readFileLimited(path.string(), kMaxEntryBytes, text).empty()) {
    ++misses_;
    return std::nullopt;
  }
  std::string problem;
  auto payload = decodeEntry(bytesOf(text), key, problem);
  if (!payload) {
    ++misses_;
    ++corrupt_;
    warn("cache entry " + path.string() + " is corrupt (" + problem + "): rebuilt");
    return std::nullopt;
  }
  ++hits_;
  // Least recently used is least recently read or written: a hit renews the entry.
  std::error_code ignored;
  fs::last_write_time(path, fs::file_time_type::clock::now(), ignored);
  return payload;
}

void VariantCache::store(std::string_view key, std::span<const std::uint8_t> payload) {
  if (payload.size() > kMaxEntryBytes) return;
  const fs::path path = entryPath(key);
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  const std::vector<std::uint8_t> entry = encodeEntry(key, payload);
  std::string e =
      fileio::writeFileAtomically(path.string(), entry, {}, fileio::Durability::Unflushed);
  if (!e.empty()) {
    std::lock_guard<std::mutex> lock(warningsMutex_);
    if (storeFailed_) return;
    storeFailed_ = true;
    warnings_.push_back("the variant cache cannot be written (" + e +
                        "): compiling without storing; pass --cache-dir DIR or --no-cache");
    return;
  }
  ++stored_;
}

void VariantCache::evictIfOverLimit() {
  if (stored_ == 0) return;
  struct File {
    fs::file_time_type used;
    std::uintmax_t size;
    fs::path path;
  };
  std::vector<File> files;
  std::uintmax_t total = 0;
  std::error_code ec;
  const auto staleTemporary = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (auto it = fs::recursive_directory_iterator(directory_, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (!it->is_regular_file(ec)) continue;
    const std::string name = it->path().filename().string();
    const auto used = it->last_write_time(ec);
    if (ec) continue;
    // A temporary left by a process that died between writing and renaming.
    if (!name.empty() && name[0] == '.' && used < staleTemporary) {
      fs::remove(it->path(), ec);
      continue;
    }
    if (!isEntryName(name)) continue;
    files.push_back({used, it->file_size(ec), it->path()});
    total += files.back().size;
  }
  if (total <= maxBytes_) return;
  std::sort(files.begin(), files.end(), [](const File& a, const File& b) {
    return a.used != b.used ? a.used < b.used : a.path < b.path;
  });
  for (const File& f : files) {
    if (total <= maxBytes_ / 4 * 3) break;
    if (fs::remove(f.path, ec)) {
      total -= f.size;
      ++evicted_;
    }
  }
}

void VariantCache::reject(std::string_view key, const std::string& why) {
  --hits_;
  ++misses_;
  ++corrupt_;
  warn("cache entry " + entryPath(key).string() + " cannot be decoded (" + why + "): rebuilt");
}

CacheStats VariantCache::stats() const {
  return {hits_.load(), misses_.load(), stored_.load(), corrupt_.load(), evicted_.load()};
}

std::vector<std::string> VariantCache::warnings() const {
  std::lock_guard<std::mutex> lock(warningsMutex_);
  return warnings_;
}

void VariantCache::warn(std::string message) {
  std::lock_guard<std::mutex> lock(warningsMutex_);
  warnings_.push_back(std::move(message));
}

}  // namespace jcf::cache
