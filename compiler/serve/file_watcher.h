#pragma once
// Which of a few files changed, through inotify. Editors save by writing a new file and renaming
// it over the old one, which replaces the inode, so each file's directory is watched and events
// are matched by name.

#include <chrono>
#include <set>
#include <string>
#include <vector>

namespace jcf::serve {

class FileWatcher {
 public:
  FileWatcher() = default;
  FileWatcher(const FileWatcher&) = delete;
  FileWatcher& operator=(const FileWatcher&) = delete;
  ~FileWatcher();

  // Watches `files` (as given: the same strings come back from wait()); "" or an error.
  std::string watch(const std::vector<std::string>& files);
  // The watched files written, created or renamed into place within `timeout`; once one
  // changed, also those that change in the next `settle` (a save can be several events).
  std::set<std::string> wait(std::chrono::milliseconds timeout, std::chrono::milliseconds settle);

 private:
  std::set<std::string> read(std::chrono::milliseconds timeout);

  int fd_ = -1;
  struct Watched {
    int directory;  // the inotify watch descriptor of its folder
    std::string name;
    std::string file;
  };
  std::vector<Watched> watched_;
};

}  // namespace jcf::serve
