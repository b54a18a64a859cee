// Pairs two cameras' frames by their timestamps (the thesis's check that the pictures remain
// synchronised, 125 us in its rig). FramePairer is the matching alone, fed frames in each side's
// arrival order (each side's timestamps rising); PairedCapture (capture.h) runs it on threads.
//
// The rule: the two oldest frames waiting, one a side, are a pair when their timestamps differ by
// at most the tolerance. Otherwise the older of the two can pair with nothing that comes later;
// if it and the other side's frame are each other's nearest (the next frame of its own side
// lies further from the other), they were meant as a pair and are dropped together as one
// pair beyond tolerance; if not, the older frame has no partner (the other camera lost that
// frame) and is dropped alone. The tolerance must stay below half the frame interval.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <string>

#include "capture/frame.h"

namespace capture {

struct FramePair {
  Frame left, right;
  int64_t skew_ns = 0;  // left - right
  uint64_t index = 0;   // kept pairs before this one
};

struct SyncReport {
  int64_t tolerance_ns = 0;
  uint64_t frames_left = 0, frames_right = 0;  // received from each source
  uint64_t kept = 0;  // pairs within the tolerance (delivered, or dropped as overflow_pairs)
  uint64_t dropped_beyond_tolerance = 0;             // pairs whose skew exceeded it (both frames)
  uint64_t unmatched_left = 0, unmatched_right = 0;  // frames with no partner at all
  // Dropped at the source because the consumer was slower: frames (per side) and kept pairs.
  uint64_t overflow_left = 0, overflow_right = 0, overflow_pairs = 0;
  double mean_abs_skew_ns = 0;  // over kept pairs
  int64_t max_abs_skew_ns = 0;
  TimestampClock clock_left = TimestampClock::Camera, clock_right = TimestampClock::Camera;
  double seconds = 0, fps = 0;  // wall time of the run, pairs delivered a second
  // Filled by the consumer (fx9 capture): the later frame's arrival to its pair processed.
  double latency_mean_ms = 0, latency_max_ms = 0;
  std::string end;  // why the run ended: "left ended", "stopped by signal", ...
  uint64_t dropped_pairs() const { return dropped_beyond_tolerance + overflow_pairs; }
  uint64_t delivered_pairs() const { return kept - overflow_pairs; }  // to the consumer
};

// The report as JSON (one object) and as the lines of a human report.
std::string to_json(const SyncReport& r);
std::string to_text(const SyncReport& r);

class FramePairer {
 public:
  using PairSink = std::function<void(FramePair&&)>;
  FramePairer(int64_t tolerance_ns, PairSink sink);

  void push_left(Frame&& f);
  void push_right(Frame&& f);
  // The side has no more frames: what waits on the other side can be decided.
  void end_left();
  void end_right();
  // Drops the oldest frames of a side that has more than `max_waiting` waiting (the other side
  // has stalled), counted as overflow of that side.
  void trim(size_t max_waiting);
  // The run is over (stopped, a pair limit met, a source failed): frames still waiting for a
  // partner are counted as unmatched, so that every frame received is in the report.
  void discard_waiting();
  bool left_ended() const { return left_ended_; }
  bool right_ended() const { return right_ended_; }

  const SyncReport& report() const { return report_; }
  size_t waiting_left() const { return left_.size(); }
  size_t waiting_right() const { return right_.size(); }

 private:
  void match();

  int64_t tolerance_;
  PairSink sink_;
  std::deque<Frame> left_, right_;
  bool left_ended_ = false, right_ended_ = false;
  double skew_sum_ = 0;
  SyncReport report_;
};

}  // namespace capture
