#pragma once
// A private temporary directory (mkdtemp: mode 0700, a name nobody can predict) that is removed
// with everything in it when the object goes away, however the caller leaves.

#include <optional>
#include <string>

namespace jcf::backend {

class TempDir {
 public:
  // In $TMPDIR (else /tmp); nullopt and `error` set when it cannot be made.
  static std::optional<TempDir> create(const std::string& prefix, std::string& error);
  TempDir(TempDir&& other) noexcept;
  TempDir& operator=(TempDir&&) = delete;
  TempDir(const TempDir&) = delete;
  ~TempDir();
  const std::string& path() const { return path_; }

 private:
  explicit TempDir(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

}  // namespace jcf::backend
