// Two sources read on their own threads, paired by timestamp (pairing.h), handed to one consumer
// through a bounded queue: when the consumer is slower the newest pair is dropped at the source
// and counted (SyncReport::overflow_pairs), never silently. A source that ends or fails stops the
// other side and ends the run with the reason; stop() (or SIGINT/SIGTERM under StopOnSignals)
// ends it cleanly.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>

#include "capture/pairing.h"
#include "capture/source.h"

namespace capture {

struct CaptureOptions {
  int64_t tolerance_ns = 125000;  // 125 us, the thesis's rig
  size_t queue_pairs = 2;         // pairs waiting for the consumer before new ones drop (latency)
  uint64_t max_pairs = 0;         // stop after this many kept pairs (0: no limit)
};

class PairedCapture {
 public:
  PairedCapture(std::unique_ptr<FrameSource> left, std::unique_ptr<FrameSource> right,
                CaptureOptions options = {});
  ~PairedCapture();  // stops and joins
  PairedCapture(const PairedCapture&) = delete;
  PairedCapture& operator=(const PairedCapture&) = delete;

  void start();
  // Blocks for the next kept pair; false when the run is over (then report().end says why,
  // and error() is non-empty when a source failed).
  bool next(FramePair& pair);
  // From any thread: ends the run; next() returns false once the queue is drained.
  void stop(const std::string& reason = "stopped");
  // A snapshot, safe while running (for a live status line).
  SyncReport report() const;
  std::string error() const;

 private:
  void read_loop(bool left_side);
  void finish_locked(const std::string& reason, const std::string& error);  // mutex_ held

  std::unique_ptr<FrameSource> sources_[2];
  CaptureOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<FramePair> queue_;
  uint64_t accepted_ = 0, overflow_pairs_ = 0;
  bool finished_ = false;
  std::string end_, error_;
  FramePairer pairer_;  // after what its sink uses
  std::thread threads_[2];
  std::chrono::steady_clock::time_point started_;
  uint64_t delivered_ = 0;
};

// While one lives, SIGINT and SIGTERM set a flag instead of killing the process (the previous
// handlers come back when it dies). requested() is what a capture loop polls.
class StopOnSignals {
 public:
  StopOnSignals();
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
  static bool requested();
  static int signal_number();  // the signal that asked, 0 if none
  static void reset();         // for tests
};

}  // namespace capture
