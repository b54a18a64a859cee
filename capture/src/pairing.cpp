#include "capture/pairing.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace capture {

FramePairer::FramePairer(int64_t tolerance_ns, PairSink sink)
    : tolerance_(tolerance_ns), sink_(std::move(sink)) {
  report_.tolerance_ns = tolerance_ns;
}

void FramePairer::push_left(Frame&& f) {
  if (report_.frames_left == 0) report_.clock_left = f.clock;
  ++report_.frames_left;
  left_.push_back(std::move(f));
  match();
}

void FramePairer::push_right(Frame&& f) {
  if (report_.frames_right == 0) report_.clock_right = f.clock;
  ++report_.frames_right;
  right_.push_back(std::move(f));
  match();
}

void FramePairer::end_left() {
  left_ended_ = true;
  match();
}

void FramePairer::end_right() {
  right_ended_ = true;
  match();
}

void FramePairer::trim(size_t max_waiting) {
  while (left_.size() > max_waiting) {
    left_.pop_front();
    ++report_.overflow_left;
  }
  while (right_.size() > max_waiting) {
    right_.pop_front();
    ++report_.overflow_right;
  }
  match();
}

void FramePairer::discard_waiting() {
  report_.unmatched_left += left_.size();
  report_.unmatched_right += right_.size();
  left_.clear();
  right_.clear();
}

void FramePairer::match() {
  for (;;) {
    if (left_.empty() || right_.empty()) {
      // An ended side's partner-less frames can be decided now: nothing will come to pair them.
      if (left_.empty() && left_ended_) {
        report_.unmatched_right += right_.size();
        right_.clear();
      }
      if (right_.empty() && right_ended_) {
        report_.unmatched_left += left_.size();
        left_.clear();
      }
      return;
    }
    const Frame& l = left_.front();
    const Frame& r = right_.front();
    int64_t skew = l.timestamp_ns - r.timestamp_ns;
    int64_t distance = std::abs(skew);
    if (distance <= tolerance_) {
      FramePair pair;
      pair.left = std::move(left_.front());
      pair.right = std::move(right_.front());
      pair.skew_ns = skew;
      pair.index = report_.kept;
      left_.pop_front();
      right_.pop_front();
      ++report_.kept;
      skew_sum_ += double(distance);
      report_.mean_abs_skew_ns = skew_sum_ / double(report_.kept);
      if (distance > report_.max_abs_skew_ns) report_.max_abs_skew_ns = distance;
      sink_(std::move(pair));
      continue;
    }
    // The older frame pairs with nothing later. Is the other side's frame its partner (the
    // older side's next frame lies further from it), or did the other camera lose this frame?
    bool older_left = skew < 0;
    std::deque<Frame>& own = older_left ? left_ : right_;
    const Frame& other = older_left ? r : l;
    bool own_ended = older_left ? left_ended_ : right_ended_;
    bool partners;
    if (own.size() >= 2)
      partners = std::abs(own[1].timestamp_ns - other.timestamp_ns) >= distance;
    else if (own_ended)
      partners = true;
    else
      return;  // wait for the older side's next frame
    if (partners) {
      ++report_.dropped_beyond_tolerance;
      left_.pop_front();
      right_.pop_front();
    } else {
      ++(older_left ? report_.unmatched_left : report_.unmatched_right);
      own.pop_front();
    }
  }
}

namespace {
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}
}  // namespace

std::string to_json(const SyncReport& r) {
  std::ostringstream o;
  o << "{\"tolerance_us\": " << double(r.tolerance_ns) / 1000.0
    << ", \"frames_left\": " << r.frames_left << ", \"frames_right\": " << r.frames_right
    << ", \"pairs_in_sync\": " << r.kept << ", \"pairs_kept\": " << r.delivered_pairs()
    << ", \"pairs_dropped\": " << r.dropped_pairs()
    << ", \"pairs_beyond_tolerance\": " << r.dropped_beyond_tolerance
    << ", \"pairs_dropped_consumer_slow\": " << r.overflow_pairs
    << ", \"unmatched_left\": " << r.unmatched_left
    << ", \"unmatched_right\": " << r.unmatched_right << ", \"overflow_left\": " << r.overflow_left
    << ", \"overflow_right\": " << r.overflow_right
    << ", \"mean_skew_us\": " << r.mean_abs_skew_ns / 1000.0
    << ", \"max_skew_us\": " << double(r.max_abs_skew_ns) / 1000.0 << ", \"clock_left\": \""
    << timestamp_clock_name(r.clock_left) << "\""
    << ", \"clock_right\": \"" << timestamp_clock_name(r.clock_right) << "\""
    << ", \"seconds\": " << r.seconds << ", \"fps\": " << r.fps
    << ", \"latency_mean_ms\": " << r.latency_mean_ms
    << ", \"latency_max_ms\": " << r.latency_max_ms << ", \"end\": " << json_string(r.end) << "}";
  return o.str();
}

std::string to_text(const SyncReport& r) {
  char buf[1024];
  std::snprintf(
      buf, sizeof buf,
      "sync report (tolerance %.1f us; timestamps: left %s clock, right %s clock)\n"
      "  frames received: left %llu, right %llu\n"
      "  pairs kept: %llu; dropped: %llu (%llu beyond tolerance, %llu in sync but dropped while "
      "the consumer was busy)\n"
      "  frames without a partner: left %llu, right %llu; dropped waiting: left %llu, right %llu\n"
      "  skew of kept pairs: mean %.1f us, max %.1f us\n"
      "  %.2f s, %.1f pairs/s; latency (arrival to pair processed) mean %.1f ms, max %.1f ms; "
      "end: %s\n",
      double(r.tolerance_ns) / 1000.0, timestamp_clock_name(r.clock_left),
      timestamp_clock_name(r.clock_right), (unsigned long long)r.frames_left,
      (unsigned long long)r.frames_right, (unsigned long long)r.delivered_pairs(),
      (unsigned long long)r.dropped_pairs(), (unsigned long long)r.dropped_beyond_tolerance,
      (unsigned long long)r.overflow_pairs, (unsigned long long)r.unmatched_left,
      (unsigned long long)r.unmatched_right, (unsigned long long)r.overflow_left,
      (unsigned long long)r.overflow_right, r.mean_abs_skew_ns / 1000.0,
      double(r.max_abs_skew_ns) / 1000.0, r.seconds, r.fps, r.latency_mean_ms, r.latency_max_ms,
      r.end.c_str());
  return buf;
}

}  // namespace capture
