// capture::FramePairer on synthetic timestamp streams (jitter, drift, a lost frame, a shifted
// camera, one side ending) and capture::PairedCapture on threads with in-memory sources.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <random>
#include <thread>

#include "capture/capture.h"

namespace {

using capture::Frame;
using capture::FramePair;
using capture::FramePairer;

constexpr int64_t kPeriod = 33'333'333;  // 30 fps
constexpr int64_t kTolerance = 125'000;

Frame frame_at(int64_t t, uint64_t sequence = 0) {
  Frame f;
  f.timestamp_ns = t;
  f.sequence = sequence;
  f.width = f.height = 1;
  f.data = {uint8_t(sequence)};
  return f;
}

struct Collected {
  std::vector<FramePair> pairs;
  FramePairer pairer{kTolerance, [this](FramePair&& p) { pairs.push_back(std::move(p)); }};
};

// Feeds both streams interleaved in time order, as two threads would, then ends both.
void feed(Collected& c, const std::vector<int64_t>& left, const std::vector<int64_t>& right) {
  size_t i = 0, j = 0;
  while (i < left.size() || j < right.size()) {
    if (j >= right.size() || (i < left.size() && left[i] <= right[j]))
      c.pairer.push_left(frame_at(left[i], i)), ++i;
    else
      c.pairer.push_right(frame_at(right[j], j)), ++j;
  }
  c.pairer.end_left();
  c.pairer.end_right();
}

TEST(Pairing, JitterWithinTheToleranceKeepsEveryPair) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int64_t> jitter(-60'000, 60'000);  // |l - r| <= 120 us
  std::vector<int64_t> left, right;
  for (int k = 0; k < 100; ++k) {
    left.push_back(k * kPeriod + jitter(rng));
    right.push_back(k * kPeriod + jitter(rng));
  }
  Collected c;
  feed(c, left, right);
  const auto& r = c.pairer.report();
  EXPECT_EQ(r.kept, 100u);
  EXPECT_EQ(r.dropped_pairs(), 0u);
  EXPECT_EQ(r.unmatched_left + r.unmatched_right, 0u);
  ASSERT_EQ(c.pairs.size(), 100u);
  double sum = 0;
  int64_t worst = 0;
  for (size_t k = 0; k < c.pairs.size(); ++k) {
    EXPECT_EQ(c.pairs[k].left.sequence, k);
    EXPECT_EQ(c.pairs[k].right.sequence, k);
    EXPECT_EQ(c.pairs[k].skew_ns, left[k] - right[k]);
    sum += double(std::abs(left[k] - right[k]));
    worst = std::max(worst, std::abs(left[k] - right[k]));
  }
  EXPECT_DOUBLE_EQ(r.mean_abs_skew_ns, sum / 100);
  EXPECT_EQ(r.max_abs_skew_ns, worst);
  EXPECT_LE(r.max_abs_skew_ns, 120'000);
}

TEST(Pairing, ACameraShiftedPastTheToleranceDropsEveryPairCountedOnce) {
  std::vector<int64_t> left, right;
  for (int k = 0; k < 50; ++k) {
    left.push_back(k * kPeriod);
    right.push_back(k * kPeriod + 200'000);  // 200 us late
  }
  Collected c;
  feed(c, left, right);
  const auto& r = c.pairer.report();
  EXPECT_EQ(r.kept, 0u);
  EXPECT_EQ(r.dropped_beyond_tolerance, 50u);
  EXPECT_EQ(r.unmatched_left + r.unmatched_right, 0u);
}

TEST(Pairing, ExactlyAtTheToleranceIsKeptOneNanosecondPastIsDropped) {
  Collected c;
  feed(c, {0, kPeriod}, {kTolerance, kPeriod + kTolerance + 1});
  EXPECT_EQ(c.pairer.report().kept, 1u);
  EXPECT_EQ(c.pairer.report().dropped_beyond_tolerance, 1u);
}

TEST(Pairing, DriftKeepsPairsUntilTheSkewPassesTheTolerance) {
  // The right camera's clock runs 10 us a frame slow: skew 10 k us at frame k.
  std::vector<int64_t> left, right;
  for (int k = 0; k < 40; ++k) {
    left.push_back(k * kPeriod);
    right.push_back(k * kPeriod + k * 10'000);
  }
  Collected c;
  feed(c, left, right);
  const auto& r = c.pairer.report();
  EXPECT_EQ(r.kept, 13u);  // k = 0 .. 12: skew <= 120 us
  EXPECT_EQ(r.dropped_beyond_tolerance, 27u);
  EXPECT_EQ(r.max_abs_skew_ns, 120'000);
}

TEST(Pairing, AFrameLostOnOneSideDropsOnlyItsPartner) {
  std::vector<int64_t> left, right;
  for (int k = 0; k < 10; ++k) {
    if (k != 4) left.push_back(k * kPeriod + 20'000);
    right.push_back(k * kPeriod);
  }
  Collected c;
  feed(c, left, right);
  const auto& r = c.pairer.report();
  EXPECT_EQ(r.kept, 9u);
  EXPECT_EQ(r.unmatched_right, 1u);
  EXPECT_EQ(r.unmatched_left, 0u);
  EXPECT_EQ(r.dropped_beyond_tolerance, 0u);
  ASSERT_EQ(c.pairs.size(), 9u);
  EXPECT_EQ(c.pairs[4].right.sequence, 5u);  // right frame 4 had no partner
}

TEST(Pairing, OneSideEndingLeavesTheOthersFramesUnmatched) {
  Collected c;
  for (int k = 0; k < 3; ++k) {
    c.pairer.push_left(frame_at(k * kPeriod));
    c.pairer.push_right(frame_at(k * kPeriod + 1000));
  }
  c.pairer.end_left();
  EXPECT_EQ(c.pairer.report().kept, 3u);
  for (int k = 3; k < 6; ++k) c.pairer.push_right(frame_at(k * kPeriod));
  EXPECT_EQ(c.pairer.report().unmatched_right, 3u);
  EXPECT_EQ(c.pairer.waiting_right(), 0u);
}

TEST(Pairing, AStalledSideIsTrimmedAndCounted) {
  Collected c;
  for (int k = 0; k < 40; ++k) c.pairer.push_left(frame_at(k * kPeriod));
  c.pairer.trim(32);
  EXPECT_EQ(c.pairer.waiting_left(), 32u);
  EXPECT_EQ(c.pairer.report().overflow_left, 8u);
}

TEST(Pairing, ReportsAsJsonAndText) {
  Collected c;
  feed(c, {0, kPeriod}, {50'000, kPeriod + 300'000});
  capture::SyncReport r = c.pairer.report();
  r.end = "both \"sources\" ended";
  std::string json = capture::to_json(r);
  EXPECT_NE(json.find("\"pairs_kept\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"pairs_dropped\": 1"), std::string::npos) << json;
  EXPECT_NE(json.find("\"max_skew_us\": 50"), std::string::npos) << json;
  EXPECT_NE(json.find("\"clock_left\": \"camera\""), std::string::npos) << json;
  EXPECT_NE(json.find("both \\\"sources\\\" ended"), std::string::npos) << json;
  EXPECT_NE(capture::to_text(r).find("pairs kept: 1; dropped: 1"), std::string::npos);
}

// --- PairedCapture on threads ----------------------------------------------------------------

// Frames from a list; `live` sources do not wait for the consumer; `fail_after` makes read()
// fail once the list is spent instead of ending.
class ListSource : public capture::FrameSource {
 public:
  ListSource(std::string name, std::vector<int64_t> times, bool live, bool fail = false,
             int delay_ms = 0)
      : name_(std::move(name)),
        times_(std::move(times)),
        live_(live),
        fail_(fail),
        delay_ms_(delay_ms) {}
  const std::string& name() const override { return name_; }
  bool live() const override { return live_; }
  void stop() override { stopped_ = true; }
  capture::ReadStatus read(Frame& f, std::string& error) override {
    if (delay_ms_) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms_));
    if (stopped_) return capture::ReadStatus::End;
    if (next_ >= times_.size()) {
      if (fail_) {
        error = "the camera disappeared";
        return capture::ReadStatus::Error;
      }
      return capture::ReadStatus::End;
    }
    f = frame_at(times_[next_], next_);
    ++next_;
    return capture::ReadStatus::Frame;
  }

 private:
  std::string name_;
  std::vector<int64_t> times_;
  bool live_, fail_;
  int delay_ms_;
  size_t next_ = 0;
  std::atomic<bool> stopped_{false};
};

std::vector<int64_t> stream(int n, int64_t offset = 0) {
  std::vector<int64_t> t;
  for (int k = 0; k < n; ++k) t.push_back(k * kPeriod + offset);
  return t;
}

TEST(PairedCapture, FilesWaitForASlowConsumerAndLoseNothing) {
  capture::PairedCapture c(std::make_unique<ListSource>("left", stream(20), false),
                           std::make_unique<ListSource>("right", stream(20, 30'000), false));
  c.start();
  FramePair p;
  uint64_t n = 0;
  while (c.next(p)) {
    EXPECT_EQ(p.left.sequence, n);
    EXPECT_EQ(p.skew_ns, -30'000);
    ++n;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  auto r = c.report();
  EXPECT_EQ(n, 20u);
  EXPECT_EQ(r.kept, 20u);
  EXPECT_EQ(r.dropped_pairs(), 0u);
  EXPECT_EQ(c.error(), "");
  EXPECT_EQ(r.end.find("ended") != std::string::npos, true) << r.end;
}

TEST(PairedCapture, LiveSourcesDropPairsAtTheSourceWhenTheConsumerIsSlowerCounted) {
  capture::CaptureOptions o;
  o.queue_pairs = 2;
  capture::PairedCapture c(std::make_unique<ListSource>("left", stream(200), true, false, 1),
                           std::make_unique<ListSource>("right", stream(200), true, false, 1), o);
  c.start();
  FramePair p;
  uint64_t n = 0;
  while (c.next(p)) {
    ++n;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  auto r = c.report();
  EXPECT_GT(r.overflow_pairs, 0u);
  EXPECT_EQ(n + r.overflow_pairs, r.kept) << "every kept pair delivered or counted as dropped";
  EXPECT_EQ(r.delivered_pairs(), n);
  // Every frame accounted for: paired, dropped in a pair, partner-less, or dropped waiting.
  EXPECT_EQ(r.kept + r.dropped_beyond_tolerance + r.unmatched_left + r.overflow_left, 200u);
  EXPECT_EQ(r.kept + r.dropped_beyond_tolerance + r.unmatched_right + r.overflow_right, 200u);
}

TEST(PairedCapture, ASourceThatFailsStopsTheOtherWithTheMessage) {
  capture::PairedCapture c(
      std::make_unique<ListSource>("aravis:cam0", stream(5), true, true),
      std::make_unique<ListSource>("aravis:cam1", stream(100000), true, false, 1));
  c.start();
  FramePair p;
  while (c.next(p)) {
  }
  EXPECT_EQ(c.error(), "aravis:cam0: the camera disappeared");
  EXPECT_EQ(c.report().end, "left source failed");
  EXPECT_LT(c.report().frames_right, 100000u) << "the right side was stopped";
}

TEST(PairedCapture, MaxPairsEndsTheRun) {
  capture::CaptureOptions o;
  o.max_pairs = 7;
  capture::PairedCapture c(std::make_unique<ListSource>("l", stream(50), false),
                           std::make_unique<ListSource>("r", stream(50), false), o);
  c.start();
  FramePair p;
  int n = 0;
  while (c.next(p)) ++n;
  EXPECT_EQ(n, 7);
  EXPECT_EQ(c.report().end, "7 pairs");
}

TEST(PairedCapture, SigintStopsTheRunCleanly) {
  capture::StopOnSignals guard;
  capture::StopOnSignals::reset();
  capture::PairedCapture c(std::make_unique<ListSource>("l", stream(1000000), true, false, 1),
                           std::make_unique<ListSource>("r", stream(1000000), true, false, 1));
  c.start();
  FramePair p;
  int n = 0;
  while (c.next(p))
    if (++n == 3) std::raise(SIGINT);
  EXPECT_EQ(c.report().end, "stopped by SIGINT");
  EXPECT_LT(n, 3 + 5) << "at most the queued pairs after the signal";
  capture::StopOnSignals::reset();
}

}  // namespace
