#pragma once
// Runs a program as a child process without a shell: argv as given, extra environment
// variables, a working directory, stdout and stderr captured up to a bound, and a deadline
// after which the child (and every process it started in its process group) is killed. Never
// throws, never hangs past the deadline; the child is always reaped.

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace jcf::backend {

struct ChildRequest {
  std::vector<std::string> argv;  // argv[0]: the program's path (no PATH search)
  std::vector<std::pair<std::string, std::string>> environment;  // set on top of ours
  std::string workingDirectory;                                  // "" = ours
  std::size_t outputLimit = 1 << 20;  // bytes kept per stream; the rest is read and dropped
  std::chrono::milliseconds timeout{60000};
};

struct ChildResult {
  std::string error;                     // non-empty when the child could not be started
  std::optional<int> exitCode;           // set when it exited
  std::optional<int> signal;             // set when a signal ended it (ours on timeout included)
  bool timedOut = false;                 // killed at the deadline
  std::chrono::milliseconds timeout{0};  // the request's, for describe()
  std::string out, err;                  // captured stdout, stderr (at most outputLimit each)
  bool outTruncated = false, errTruncated = false;
  bool succeeded() const { return error.empty() && exitCode == 0; }
  // "exit status 1", "killed by signal 11 (Segmentation fault)", "timed out after 2 s", ...
  std::string describe() const;
};

ChildResult runChild(const ChildRequest& request);

}  // namespace jcf::backend
