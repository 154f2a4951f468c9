#pragma once
// Runs a shell command for the tests that hold our readers against Open Babel: its stdout and
// its exit status (-1 when it did not exit normally). stderr is discarded.
#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace jcf::molecule::test {

struct Output {
  int rc;
  std::string text;
};

inline Output run(const std::string& command) {
  Output out{-1, {}};
  FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
  if (!pipe) return out;
  char buffer[65536];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.text.append(buffer, n);
  const int status = pclose(pipe);
  out.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

}  // namespace jcf::molecule::test
