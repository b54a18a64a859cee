// fx9::run_isolated: what the child sends comes back, and a crash, an exception, a hang or an
// exit comes back as an outcome, with the parent untouched.
#include "fx9/isolated_process.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace {

using Outcome = fx9::IsolatedRun::Outcome;

TEST(IsolatedProcess, ReturnsEverythingTheChildSends) {
  // More than a pipe's buffer (64 KiB): the parent must read while the child writes.
  std::string big(1 << 20, 'x');
  for (size_t i = 0; i < big.size(); i += 4096) big[i] = char('a' + i / 4096 % 26);
  fx9::IsolatedRun run = fx9::run_isolated([&](fx9::ChildChannel& out) {
    out.send("head:");
    out.send(big);
  });
  EXPECT_EQ(run.outcome, Outcome::finished) << run.describe();
  EXPECT_EQ(run.output, "head:" + big);
}

TEST(IsolatedProcess, TheChildsChangesStayInTheChild) {
  int value = 1;
  fx9::IsolatedRun run = fx9::run_isolated([&](fx9::ChildChannel&) { value = 2; });
  EXPECT_EQ(run.outcome, Outcome::finished);
  EXPECT_EQ(value, 1);
}

TEST(IsolatedProcess, ACrashIsAnOutcomeWithWhatWasSentBeforeIt) {
  fx9::IsolatedRun run = fx9::run_isolated([](fx9::ChildChannel& out) {
    out.send("before");
    std::signal(SIGSEGV, SIG_DFL);  // not a sanitizer's report: the plain signal
    std::raise(SIGSEGV);
  });
  EXPECT_EQ(run.outcome, Outcome::crashed);
  EXPECT_EQ(run.output, "before");
  // Under AddressSanitizer its own handler takes the signal, reports and exits: no signal then.
  if (run.signal != 0) {
    EXPECT_EQ(run.signal, SIGSEGV);
  }
}

TEST(IsolatedProcess, DescribesEachOutcome) {
  fx9::IsolatedRun run;
  run.outcome = Outcome::crashed;
  run.signal = SIGSEGV;
  EXPECT_EQ(run.describe(), "crashed (signal 11, SIGSEGV)");
  run.signal = 0;
  EXPECT_EQ(run.describe(), "crashed");
  run.outcome = Outcome::cannot_start;
  run.detail = "fork: Resource temporarily unavailable";
  EXPECT_EQ(run.describe(), "could not be started (fork: Resource temporarily unavailable)");
}

TEST(IsolatedProcess, AbortAndExceptionsAndExitCodesAreCrashes) {
  EXPECT_EQ(fx9::run_isolated([](fx9::ChildChannel&) { throw std::runtime_error("no"); }).outcome,
            Outcome::crashed);
  EXPECT_EQ(fx9::run_isolated([](fx9::ChildChannel&) { _exit(3); }).outcome, Outcome::crashed);
  fx9::IsolatedRun aborted = fx9::run_isolated([](fx9::ChildChannel&) {
    std::signal(SIGABRT, SIG_DFL);
    std::abort();
  });
  EXPECT_EQ(aborted.outcome, Outcome::crashed);
}

TEST(IsolatedProcess, AHangIsKilledAtTheTimeout) {
  fx9::IsolationOptions options;
  options.timeout_seconds = 0.3;
  fx9::IsolatedRun run = fx9::run_isolated(
      [](fx9::ChildChannel& out) {
        out.send("started");
        for (;;) pause();
      },
      options);
  EXPECT_EQ(run.outcome, Outcome::timed_out);
  EXPECT_EQ(run.output, "started");
  EXPECT_EQ(run.describe(), "did not finish in time");
}

}  // namespace
