// The child-process runner against real programs (/bin/sh and coreutils): exit codes,
// signals, the timeout kill (of the child's own children too), the output bound, environment
// and working directory.
#include "backend/child_process.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>

namespace jcf::backend {
namespace {

using namespace std::chrono_literals;

ChildResult sh(const std::string& script, std::chrono::milliseconds timeout = 10s,
               std::size_t limit = 1 << 20) {
  ChildRequest r;
  r.argv = {"/bin/sh", "-c", script};
  r.timeout = timeout;
  r.outputLimit = limit;
  return runChild(r);
}

TEST(ChildProcess, CapturesBothStreamsAndTheExitCode) {
  ChildResult r = sh("echo out; echo err >&2; exit 3");
  EXPECT_TRUE(r.error.empty()) << r.error;
  ASSERT_TRUE(r.exitCode);
  EXPECT_EQ(*r.exitCode, 3);
  EXPECT_FALSE(r.signal);
  EXPECT_FALSE(r.succeeded());
  EXPECT_EQ(r.out, "out\n");
  EXPECT_EQ(r.err, "err\n");
  EXPECT_EQ(r.describe(), "exit status 3");
  EXPECT_TRUE(sh("true").succeeded());
}

TEST(ChildProcess, ASignalIsReportedAsSuch) {
  ChildResult r = sh("kill -SEGV $$");
  EXPECT_FALSE(r.exitCode);
  ASSERT_TRUE(r.signal);
  EXPECT_EQ(*r.signal, SIGSEGV);
  EXPECT_FALSE(r.timedOut);
  EXPECT_EQ(r.describe(), "killed by signal 11 (SIGSEGV: Segmentation fault)");
}

TEST(ChildProcess, TimeoutKillsTheChildAndWhatItStarted) {
  const auto start = std::chrono::steady_clock::now();
  // The grandchild `sleep` holds the pipes open: only killing the process group ends it.
  ChildResult r = sh("echo started; sleep 30; echo never", 300ms);
  const auto took = std::chrono::steady_clock::now() - start;
  EXPECT_TRUE(r.timedOut);
  ASSERT_TRUE(r.signal);
  EXPECT_EQ(*r.signal, SIGKILL);
  EXPECT_EQ(r.out, "started\n");
  EXPECT_LT(took, 5s);
  EXPECT_EQ(r.describe(), "timed out after 300 ms (killed)");
}

TEST(ChildProcess, AGrandchildLeftBehindDoesNotHoldItUp) {
  const auto start = std::chrono::steady_clock::now();
  ChildResult r = sh("sleep 30 & echo done", 20s);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
  EXPECT_TRUE(r.succeeded()) << r.describe();
  EXPECT_EQ(r.out, "done\n");
}

TEST(ChildProcess, OutputIsBoundedAndTheChildStillFinishes) {
  // 4 MiB through a 1 KiB bound: the rest is read and dropped, so the child never blocks.
  ChildResult r = sh("head -c 4194304 /dev/zero; head -c 3000 /dev/zero >&2", 20s, 1024);
  EXPECT_TRUE(r.succeeded()) << r.describe();
  EXPECT_EQ(r.out.size(), 1024u);
  EXPECT_TRUE(r.outTruncated);
  EXPECT_EQ(r.err.size(), 1024u);
  EXPECT_TRUE(r.errTruncated);
  ChildResult small = sh("printf abc", 10s, 1024);
  EXPECT_EQ(small.out, "abc");
  EXPECT_FALSE(small.outTruncated);
}

TEST(ChildProcess, EnvironmentAndWorkingDirectory) {
  ChildRequest r;
  r.argv = {"/bin/sh", "-c", "echo \"$JCF_TEST_VAR|$HOME\"; pwd"};
  r.environment = {{"JCF_TEST_VAR", "set"}, {"HOME", "/nowhere"}};
  r.workingDirectory = "/";
  ChildResult result = runChild(r);
  EXPECT_TRUE(result.succeeded()) << result.describe();
  EXPECT_EQ(result.out, "set|/nowhere\n/\n");
}

TEST(ChildProcess, NoShellAndNoPathSearch) {
  ChildRequest r;
  r.argv = {"/bin/echo", "$HOME", "a;b", "*"};
  ChildResult result = runChild(r);
  EXPECT_EQ(result.out, "$HOME a;b *\n");
  r.argv = {"echo", "x"};  // not a path: not looked up in $PATH
  EXPECT_FALSE(runChild(r).error.empty());
}

TEST(ChildProcess, WhatCannotStartIsAnError) {
  ChildRequest r;
  r.argv = {"/nonexistent/tool"};
  ChildResult result = runChild(r);
  EXPECT_NE(result.error.find("cannot run /nonexistent/tool: No such file or directory"),
            std::string::npos)
      << result.error;
  EXPECT_FALSE(result.succeeded());
  r.argv = {"/bin/true"};
  r.workingDirectory = "/nonexistent/dir";
  result = runChild(r);
  EXPECT_NE(result.error.find("in /nonexistent/dir"), std::string::npos) << result.error;
  EXPECT_FALSE(runChild(ChildRequest{}).error.empty());
}

}  // namespace
}  // namespace jcf::backend
