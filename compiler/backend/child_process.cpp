#include "backend/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

extern char** environ;

namespace jcf::backend {
namespace {

using Clock = std::chrono::steady_clock;

// Closes the descriptors it holds on every path out of runChild.
struct Fds {
  int fd[4] = {-1, -1, -1, -1};  // stdout read, stdout write, stderr read, stderr write
  ~Fds() {
    for (int& f : fd) closeOne(f);
  }
  static void closeOne(int& f) {
    if (f >= 0) ::close(f);
    f = -1;
  }
};

std::vector<std::string> environmentWith(const ChildRequest& request) {
  std::set<std::string> replaced;
  for (const auto& [name, value] : request.environment) replaced.insert(name);
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    std::string entry(*e);
    if (!replaced.contains(entry.substr(0, entry.find('=')))) env.push_back(std::move(entry));
  }
  for (const auto& [name, value] : request.environment) env.push_back(name + "=" + value);
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Appends what a read gave, keeping at most `limit` bytes; false at end of file or error.
bool drain(int fd, std::string& into, bool& truncated, std::size_t limit) {
  char buffer[65536];
  ssize_t n = ::read(fd, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
  if (n <= 0) return false;
  std::size_t room = limit > into.size() ? limit - into.size() : 0;
  std::size_t keep = std::min(room, static_cast<std::size_t>(n));
  into.append(buffer, keep);
  if (keep < static_cast<std::size_t>(n)) truncated = true;
  return true;
}

// Whether the child has ended, without reaping it: its pid (and so its process group id)
// stays reserved until waitpid, so killing the group afterwards cannot hit a stranger.
bool hasEnded(pid_t pid) {
  siginfo_t info{};
  return ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 &&
         info.si_pid == pid;
}

}  // namespace

std::string ChildResult::describe() const {
  if (!error.empty()) return error;
  if (timedOut) {
    auto ms = timeout.count();
    return "timed out after " +
           (ms % 1000 == 0 ? std::to_string(ms / 1000) + " s" : std::to_string(ms) + " ms") +
           " (killed)";
  }
  if (signal) {
    const char* name = sigabbrev_np(*signal);
    const char* what = sigdescr_np(*signal);
    return "killed by signal " + std::to_string(*signal) +
           (name ? std::string(" (SIG") + name : "") + (what ? std::string(": ") + what : "") +
           (name ? ")" : "");
  }
  if (exitCode) return "exit status " + std::to_string(*exitCode);
  return "ended without a status";
}

ChildResult runChild(const ChildRequest& request) {
  ChildResult result;
  result.timeout = request.timeout;
  if (request.argv.empty()) {
    result.error = "no program to run";
    return result;
  }
  Fds fds;
  if (::pipe2(fds.fd, O_CLOEXEC) != 0 || ::pipe2(fds.fd + 2, O_CLOEXEC) != 0) {
    result.error = std::string("cannot create a pipe: ") + std::strerror(errno);
    return result;
  }
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  posix_spawn_file_actions_init(&actions);
  posix_spawnattr_init(&attributes);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds.fd[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds.fd[3], 2);
  if (!request.workingDirectory.empty())
    posix_spawn_file_actions_addchdir_np(&actions, request.workingDirectory.c_str());
  // Its own process group, so that a timeout kills whatever it started too; default signal
  // dispositions and an empty mask whatever jcfc's own are.
  sigset_t defaults, empty;
  sigemptyset(&defaults);
  for (int s : {SIGPIPE, SIGINT, SIGTERM, SIGQUIT, SIGHUP, SIGCHLD}) sigaddset(&defaults, s);
  sigemptyset(&empty);
  posix_spawnattr_setpgroup(&attributes, 0);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setsigmask(&attributes, &empty);
  posix_spawnattr_setflags(&attributes,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  std::vector<std::string> argv = request.argv;
  std::vector<std::string> env = environmentWith(request);
  std::vector<char*> argvPointers = pointers(argv), envPointers = pointers(env);
  pid_t pid = -1;
  int spawned = ::posix_spawn(&pid, argv[0].c_str(), &actions, &attributes, argvPointers.data(),
                              envPointers.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    result.error = "cannot run " + argv[0] +
                   (request.workingDirectory.empty() ? "" : " in " + request.workingDirectory) +
                   ": " + std::strerror(spawned);
    return result;
  }
  Fds::closeOne(fds.fd[1]);
  Fds::closeOne(fds.fd[3]);

  const Clock::time_point deadline = Clock::now() + request.timeout;
  bool ended = false;
  while (true) {
    if (!ended && hasEnded(pid)) {
      ended = true;
      ::kill(-pid, SIGKILL);  // what it left running would hold the pipes open
    }
    const bool open = fds.fd[0] >= 0 || fds.fd[2] >= 0;
    if (ended && !open) break;
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      result.timedOut = !ended;
      ::kill(-pid, SIGKILL);
      break;
    }
    // Short slices while it runs: an exit is noticed by waitid, not by a poll event.
    pollfd watched[2] = {{fds.fd[0], POLLIN, 0}, {fds.fd[2], POLLIN, 0}};
    int wait = static_cast<int>(std::min<long long>(left, ended ? left : 20));
    if (::poll(watched, 2, wait) <= 0) continue;
    std::string* sinks[2] = {&result.out, &result.err};
    bool* truncated[2] = {&result.outTruncated, &result.errTruncated};
    for (int i = 0; i < 2; ++i)
      if (watched[i].fd >= 0 && (watched[i].revents & (POLLIN | POLLHUP | POLLERR)) &&
          !drain(watched[i].fd, *sinks[i], *truncated[i], request.outputLimit))
        Fds::closeOne(fds.fd[2 * i]);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

}  // namespace jcf::backend
