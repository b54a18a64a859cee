// Running a library that reads untrusted files in a child process, so that a crash, a hang or a
// leak inside it costs an error message instead of the program. fx9 reads mesh files through
// Assimp this way: Debian's Assimp 5.2 dereferences null on some malformed .x files, loops on
// some .ply headers and leaks on error paths, none of which fx9's own checks can prevent.
//   fx9::IsolatedRun run = fx9::run_isolated([&](fx9::ChildChannel& out) {
//     out.send("payload", 7);
//   }, {.timeout_seconds = 60});
//   if (run.outcome == fx9::IsolatedRun::Outcome::finished) ... run.output ...
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace fx9 {

// What the child writes back to the parent (through a pipe).
class ChildChannel {
 public:
  explicit ChildChannel(int fd) : fd_(fd) {}
  // False when the parent is gone.
  bool send(const void* data, size_t size);
  bool send(const std::string& bytes) { return send(bytes.data(), bytes.size()); }

 private:
  int fd_;
};

struct IsolationOptions {
  // The child is killed after this long (the parent reports `timed_out`).
  double timeout_seconds = 60;
  // The child's address-space limit (RLIMIT_AS) in bytes, 0 for none. Not applied under
  // AddressSanitizer, whose shadow memory alone reserves terabytes of address space.
  uint64_t address_space_bytes = 0;
};

struct IsolatedRun {
  enum class Outcome {
    finished,      // the work returned and the child exited normally
    crashed,       // the child died from a signal or a sanitizer report
    timed_out,     // killed after IsolationOptions::timeout_seconds
    cannot_start,  // pipe() or fork() failed (errno's text in `detail`)
  };
  Outcome outcome = Outcome::cannot_start;
  std::string output;  // everything the child sent, also when it crashed part way
  int signal = 0;      // the signal that ended the child, when it crashed from one
  std::string detail;  // cannot_start's reason
  // "crashed (signal 11, SIGSEGV)", "ran past 60 s", ... for error messages.
  std::string describe() const;
};

// Forks, runs `work` in the child (which then exits without running destructors or atexit
// handlers) and collects what it sends. Call from a thread that can wait; the child starts as a
// copy of the whole process but with only this thread, so `work` must not wait on other threads.
IsolatedRun run_isolated(const std::function<void(ChildChannel&)>& work,
                         const IsolationOptions& options = {});

}  // namespace fx9
