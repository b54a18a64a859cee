#include "fx9/isolated_process.h"

#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <string>

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FX9_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define FX9_UNDER_ASAN 1
#endif

// Present when a sanitizer runtime is linked in (weak: null otherwise).
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace fx9 {

namespace {

// The child's exit status after a sanitizer report, and when `work` throws.
constexpr int kChildFailed = 70;

[[noreturn]] void leave_child(int status) {
  _exit(status);
}
void on_sanitizer_death() {
  leave_child(kChildFailed);
}

}  // namespace

bool ChildChannel::send(const void* data, size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    ssize_t n = write(fd_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= size_t(n);
  }
  return true;
}

std::string IsolatedRun::describe() const {
  switch (outcome) {
    case Outcome::finished:
      return "finished";
    case Outcome::crashed: {
      if (signal == 0) return "crashed";
      const char* name = sigabbrev_np(signal);
      return "crashed (signal " + std::to_string(signal) +
             (name ? std::string(", SIG") + name : "") + ")";
    }
    case Outcome::timed_out:
      return "did not finish in time";
    case Outcome::cannot_start:
      return "could not be started (" + detail + ")";
  }
  return "";
}

IsolatedRun run_isolated(const std::function<void(ChildChannel&)>& work,
                         const IsolationOptions& options) {
  IsolatedRun run;
  int fds[2];
  if (pipe(fds) != 0) {
    run.detail = std::string("pipe: ") + std::strerror(errno);
    return run;
  }
  pid_t pid = fork();
  if (pid < 0) {
    run.detail = std::string("fork: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return run;
  }
  if (pid == 0) {
    close(fds[0]);
    // A sanitizer report in the child ends the child, not a fuzzer's or test's run around it.
    if (__sanitizer_set_death_callback) __sanitizer_set_death_callback(on_sanitizer_death);
#ifndef FX9_UNDER_ASAN
    if (options.address_space_bytes) {
      rlimit limit{options.address_space_bytes, options.address_space_bytes};
      setrlimit(RLIMIT_AS, &limit);
    }
#endif
    ChildChannel channel(fds[1]);
    try {
      work(channel);
    } catch (...) {
      leave_child(kChildFailed);
    }
    leave_child(0);
  }
  close(fds[1]);

  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.timeout_seconds));
  bool timed_out = false;
  char buffer[65536];
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    int ready = poll(&p, 1, int(std::min<int64_t>(left.count(), 1000)));
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // end of file: the child has exited (or closed its end)
    run.output.append(buffer, size_t(n));
  }
  close(fds[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out) {
    run.outcome = IsolatedRun::Outcome::timed_out;
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    run.outcome = IsolatedRun::Outcome::finished;
  } else {
    run.outcome = IsolatedRun::Outcome::crashed;
    if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  }
  return run;
}

}  // namespace fx9
