#include "serve/file_watcher.h"

#include <poll.h>
#include <sys/inotify.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace jcf::serve {

FileWatcher::~FileWatcher() {
  if (fd_ >= 0) ::close(fd_);
}

std::string FileWatcher::watch(const std::vector<std::string>& files) {
  if (fd_ < 0) fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (fd_ < 0) return std::string("inotify: ") + std::strerror(errno);
  for (const std::string& file : files) {
    const std::filesystem::path path(file);
    const std::string directory =
        path.has_parent_path() ? path.parent_path().string() : std::string(".");
    // Adding a folder twice returns its existing descriptor.
    const int wd = inotify_add_watch(fd_, directory.c_str(),
                                     IN_CLOSE_WRITE | IN_MOVED_TO | IN_CREATE | IN_ATTRIB);
    if (wd < 0) return "cannot watch " + directory + ": " + std::strerror(errno);
    watched_.push_back({wd, path.filename().string(), file});
  }
  return {};
}

std::set<std::string> FileWatcher::read(std::chrono::milliseconds timeout) {
  std::set<std::string> changed;
  pollfd p{fd_, POLLIN, 0};
  if (fd_ < 0 || ::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return changed;
  alignas(inotify_event) std::array<char, 16384> buffer{};
  for (;;) {
    const ssize_t n = ::read(fd_, buffer.data(), buffer.size());
    if (n <= 0) break;
    for (ssize_t at = 0; at < n;) {
      const auto* event = reinterpret_cast<const inotify_event*>(buffer.data() + at);
      at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
      if (event->len == 0) continue;
      const std::string name(event->name);
      for (const Watched& w : watched_)
        if (w.directory == event->wd && w.name == name) changed.insert(w.file);
    }
  }
  return changed;
}

std::set<std::string> FileWatcher::wait(std::chrono::milliseconds timeout,
                                        std::chrono::milliseconds settle) {
  std::set<std::string> changed = read(timeout);
  if (changed.empty()) return changed;
  // Bounded, so a file rewritten without pause still gets compiled now and then.
  for (int round = 0; round < 10; ++round) {
    std::set<std::string> more = read(settle);
    if (more.empty()) break;
    changed.merge(more);
  }
  return changed;
}

}  // namespace jcf::serve
