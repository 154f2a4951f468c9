#include "jcf/fileio/atomic_write.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace jcf::fileio {
namespace {

std::string reason() { return std::strerror(errno); }

std::string directoryOf(const std::string& path) {
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

// Closes the descriptor and removes the named temporary unless released.
class Temporary {
 public:
  ~Temporary() {
    if (fd >= 0) ::close(fd);
    if (!name.empty()) ::unlink(name.c_str());
  }
  int fd = -1;
  std::string name;  // "" while the file has no name (O_TMPFILE) or once renamed
};

bool writeAll(int fd, std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes = bytes.subspan(static_cast<std::size_t>(n));
  }
  return true;
}

mode_t defaultMode() {
  mode_t mask = ::umask(0);
  ::umask(mask);
  return 0666 & ~mask;
}

// An unnamed file in `dir` gets a name only when complete, so a crash before that leaves
// nothing; mkstemp is the fallback where the file system has no O_TMPFILE.
std::string openTemporary(const std::string& dir, const std::string& base, Temporary& t) {
#ifdef O_TMPFILE
  t.fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, defaultMode());
  if (t.fd >= 0) return {};
#endif
  std::string pattern = dir + "/." + base + ".XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  t.fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (t.fd < 0) return "cannot create a temporary file in " + dir + ": " + reason();
  t.name = name.data();
  if (::fchmod(t.fd, defaultMode()) != 0)
    return "cannot set the mode of " + t.name + ": " + reason();
  return {};
}

// Gives an unnamed temporary a unique name next to the destination (linkat through /proc,
// which needs no privilege), for the rename.
std::string nameTemporary(const std::string& dir, const std::string& base, Temporary& t) {
  if (!t.name.empty()) return {};
  std::string proc = "/proc/self/fd/" + std::to_string(t.fd);
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name =
        dir + "/." + base + "." + std::to_string(::getpid()) + "." + std::to_string(attempt);
    if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) {
      t.name = name;
      return {};
    }
    if (errno != EEXIST) return "cannot name the temporary file in " + dir + ": " + reason();
  }
  return "cannot name the temporary file in " + dir + ": every candidate name is taken";
}

}  // namespace

std::string checkOutputPath(const std::string& path, std::span<const std::string> inputs) {
  if (path.empty()) return "the output file name is empty";
  struct stat out {};
  if (::stat(path.c_str(), &out) != 0) {
    if (errno == ENOENT) return {};  // a new file: nothing to clobber
    return path + ": " + reason();
  }
  if (S_ISDIR(out.st_mode)) return path + " is a directory: name a file inside it";
  if (!S_ISREG(out.st_mode))
    return path + " is not a regular file (a device, FIFO or socket): write to a regular file";
  for (const std::string& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
      return path + " is the input " + input +
             ": writing it would destroy the input; choose "
             "another output name";
  }
  return {};
}

std::string writeFileAtomically(const std::string& path, std::span<const std::uint8_t> bytes,
                                std::span<const std::string> inputs, Durability durability) {
  if (std::string e = checkOutputPath(path, inputs); !e.empty()) return e;
  const bool flush = durability == Durability::Durable;
  const std::string dir = directoryOf(path);
  const std::string base = std::filesystem::path(path).filename().string();
  Temporary t;
  if (std::string e = openTemporary(dir, base, t); !e.empty()) return e;
  // Replacing a file keeps its permissions (a 0600 report stays private), as an edit would.
  struct stat existing {};
  if (::stat(path.c_str(), &existing) == 0 && ::fchmod(t.fd, existing.st_mode & 07777) != 0)
    return "cannot set the mode of the temporary file for " + path + ": " + reason();
  if (!writeAll(t.fd, bytes) || (flush && ::fsync(t.fd) != 0))
    return "cannot write " + path + ": " + reason();
  if (std::string e = nameTemporary(dir, base, t); !e.empty()) return e;
  if (::rename(t.name.c_str(), path.c_str()) != 0)
    return "cannot replace " + path + ": " + reason();
  t.name.clear();  // renamed: nothing to remove
  if (!flush) return {};
  // The rename is durable only once the directory is on disk too.
  int dirFd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dirFd >= 0) {
    ::fsync(dirFd);
    ::close(dirFd);
  }
  return {};
}

}  // namespace jcf::fileio
