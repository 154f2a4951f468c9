#include "jcf/fileio/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace jcf::fileio {
namespace {

// `size` is what is known: the whole size, or as much as was read before the limit.
std::string tooLarge(std::uint64_t size, std::uint64_t maxBytes) {
  return "is at least " + std::to_string(size) + " bytes, more than the " +
         std::to_string(maxBytes) + " allowed";
}

}  // namespace

std::string readFileLimited(const std::string& path, std::uint64_t maxBytes, std::string& out) {
  out.clear();
  // O_NONBLOCK: opening a FIFO must not wait for a writer; the type is checked right after.
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::string("cannot open: ") + std::strerror(errno);
  struct stat st {};
  std::string error;
  if (::fstat(fd, &st) != 0) {
    error = std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    error = "is a directory: name a file";
  } else if (!S_ISREG(st.st_mode)) {
    error = "is not a regular file (a device, FIFO or socket): read a regular file";
  } else if (static_cast<std::uint64_t>(st.st_size) > maxBytes) {
    error = tooLarge(static_cast<std::uint64_t>(st.st_size), maxBytes);
  }
  // Read to the end rather than to the size fstat gave: a file that grows is still bounded.
  char chunk[1 << 16];
  if (error.empty()) out.reserve(static_cast<std::size_t>(st.st_size));
  while (error.empty()) {
    ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) error = std::string("read error: ") + std::strerror(errno);
    if (n <= 0) break;
    if (out.size() + static_cast<std::size_t>(n) > maxBytes)
      error = tooLarge(out.size() + static_cast<std::size_t>(n), maxBytes);
    else
      out.append(chunk, static_cast<std::size_t>(n));
  }
  ::close(fd);
  if (!error.empty()) out.clear();
  return error;
}

}  // namespace jcf::fileio
