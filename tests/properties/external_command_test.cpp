// run_command and its helpers: what crosscheck and fuzz learn about another program's run.
#include "properties/external_command.h"

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <stdexcept>

#include "reference/mesh/errors.h"

namespace hexproof::properties {
namespace {

namespace fs = std::filesystem;

fs::path log_path(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("hexproof-cmd-" + name + ".log");
  fs::remove(p);
  return p;
}

TEST(ShellQuote, SingleQuotesSurviveTheShell) {
  EXPECT_EQ(shell_quote("plain"), "'plain'");
  EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
  const CommandResult r = run_command("test " + shell_quote("a b'c") + " = 'a b'\\''c'", 10, log_path("quote"));
  EXPECT_TRUE(r.succeeded()) << r.status() << r.log_tail;
}

TEST(FillCommand, PlaceholdersAreQuotedAndRequiredOnesChecked) {
  EXPECT_EQ(fill_command("mesher {in} -o {out}", {{"in", "a b.stl"}, {"out", "o.mesh"}}, {"in", "out"}),
            "mesher 'a b.stl' -o 'o.mesh'");
  try {
    fill_command("mesher {in}", {{"in", "x"}, {"out", "y"}}, {"in", "out"});
    ADD_FAILURE() << "no error";
  } catch (const UsageError& e) {  // a caller's mistake: exit 2, not an internal error
    EXPECT_NE(std::string(e.what()).find("{out}"), std::string::npos) << e.what();
  }
}

TEST(RunCommand, ExitCodesSignalsAndOutputAreReported) {
  const CommandResult ok = run_command("echo hello; echo oops >&2", 10, log_path("ok"));
  EXPECT_TRUE(ok.succeeded());
  EXPECT_EQ(ok.status(), "exit 0");
  EXPECT_NE(ok.log_tail.find("hello"), std::string::npos);
  EXPECT_NE(ok.log_tail.find("oops"), std::string::npos);
  const CommandResult three = run_command("exit 3", 10, log_path("three"));
  EXPECT_FALSE(three.succeeded());
  EXPECT_EQ(three.status(), "exit 3");
  const CommandResult segv = run_command("kill -SEGV $$", 10, log_path("segv"));
  EXPECT_EQ(segv.signal, SIGSEGV);
  EXPECT_EQ(segv.status(), "killed by signal 11 (SIGSEGV)");
}

TEST(RunCommand, ATimeoutKillsTheWholeGroup) {
  const CommandResult r = run_command("sleep 30 & sleep 30; wait", 0.3, log_path("timeout"));
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.succeeded());
  EXPECT_LT(r.seconds, 10.0);
  EXPECT_EQ(r.status().rfind("timed out after", 0), 0u) << r.status();
}

// With SIGCHLD ignored the kernel reaps children itself and waitpid fails: the run's status is
// unknown, which must not read as success.
TEST(RunCommand, ALostStatusIsNotSuccess) {
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ASSERT_EQ(sigaction(SIGCHLD, &ignore, &old), 0);
  const CommandResult r = run_command("exit 0", 10, log_path("lost"));
  sigaction(SIGCHLD, &old, nullptr);
  EXPECT_FALSE(r.succeeded());
  EXPECT_EQ(r.status().rfind("its status was lost (waitpid: ", 0), 0u) << r.status();
}

}  // namespace
}  // namespace hexproof::properties
