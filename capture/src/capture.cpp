#include "capture/capture.h"

#include <csignal>

namespace capture {

namespace {
// Frames one side may hold waiting for the other before the oldest are dropped (a stalled
// camera must not grow memory without bound).
constexpr size_t kMaxWaiting = 32;
}  // namespace

PairedCapture::PairedCapture(std::unique_ptr<FrameSource> left, std::unique_ptr<FrameSource> right,
                             CaptureOptions options)
    : sources_{std::move(left), std::move(right)},
      options_(options),
      pairer_(options.tolerance_ns, [this](FramePair&& p) {
        // Called with mutex_ held, from a reading thread.
        if (finished_) return;
        if (queue_.size() >= std::max<size_t>(1, options_.queue_pairs)) {
          ++overflow_pairs_;
          return;
        }
        queue_.push_back(std::move(p));
        ++accepted_;
        if (options_.max_pairs && accepted_ >= options_.max_pairs)
          finish_locked(std::to_string(accepted_) + " pairs", "");
        ready_.notify_all();
      }) {}

PairedCapture::~PairedCapture() {
  stop();
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

void PairedCapture::start() {
  started_ = std::chrono::steady_clock::now();
  threads_[0] = std::thread([this] { read_loop(true); });
  threads_[1] = std::thread([this] { read_loop(false); });
}

void PairedCapture::read_loop(bool left_side) {
  FrameSource& source = *sources_[left_side ? 0 : 1];
  const char* side = left_side ? "left" : "right";
  for (;;) {
    Frame frame;
    std::string error;
    ReadStatus status = source.read(frame, error);
    frame.arrival_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                           std::chrono::steady_clock::now().time_since_epoch())
                           .count();
    std::unique_lock lock(mutex_);
    if (finished_) return;
    if (status == ReadStatus::Error) {
      finish_locked(std::string(side) + " source failed", source.name() + ": " + error);
      return;
    }
    if (status == ReadStatus::End) {
      left_side ? pairer_.end_left() : pairer_.end_right();
    } else {
      // A file waits for the consumer; a camera does not, and its pairs drop when it is slower.
      if (!source.live())
        space_.wait(lock, [&] { return finished_ || queue_.size() < options_.queue_pairs; });
      if (finished_) return;
      left_side ? pairer_.push_left(std::move(frame)) : pairer_.push_right(std::move(frame));
      pairer_.trim(kMaxWaiting);
    }
    // Once a side has ended and everything it sent is decided, nothing more can pair.
    bool left_done = pairer_.left_ended() && pairer_.waiting_left() == 0;
    bool right_done = pairer_.right_ended() && pairer_.waiting_right() == 0;
    if (left_done || right_done) {
      std::string why;
      if (left_done && right_done)
        why = "both sources ended";
      else if (left_done)
        why = "left source ended (" + sources_[0]->name() + "); right stopped";
      else
        why = "right source ended (" + sources_[1]->name() + "); left stopped";
      finish_locked(why, "");
    }
    if (status == ReadStatus::End) return;
  }
}

void PairedCapture::finish_locked(const std::string& reason, const std::string& error) {
  if (finished_) return;
  finished_ = true;
  pairer_.discard_waiting();
  end_ = reason;
  error_ = error;
  for (auto& s : sources_) s->stop();
  ready_.notify_all();
  space_.notify_all();
}

bool PairedCapture::next(FramePair& pair) {
  std::unique_lock lock(mutex_);
  for (;;) {
    if (StopOnSignals::requested())
      finish_locked(
          StopOnSignals::signal_number() == SIGTERM ? "stopped by SIGTERM" : "stopped by SIGINT",
          "");
    if (!queue_.empty() || finished_) break;
    ready_.wait_for(lock, std::chrono::milliseconds(50));
  }
  if (queue_.empty()) return false;
  pair = std::move(queue_.front());
  queue_.pop_front();
  ++delivered_;
  space_.notify_all();
  return true;
}

void PairedCapture::stop(const std::string& reason) {
  std::lock_guard lock(mutex_);
  finish_locked(reason, "");
}

SyncReport PairedCapture::report() const {
  std::lock_guard lock(mutex_);
  SyncReport r = pairer_.report();
  r.overflow_pairs = overflow_pairs_;
  r.end = finished_ ? end_ : "running";
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  r.fps = r.seconds > 0 ? double(delivered_) / r.seconds : 0;  // pairs the consumer took
  return r;
}

std::string PairedCapture::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

// --- SIGINT / SIGTERM ------------------------------------------------------------------------

namespace {
volatile std::sig_atomic_t g_signal = 0;
struct sigaction g_previous_int, g_previous_term;
int g_installed = 0;

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
}
}  // namespace

StopOnSignals::StopOnSignals() {
  if (g_installed++ > 0) return;
  struct sigaction sa = {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &g_previous_int);
  sigaction(SIGTERM, &sa, &g_previous_term);
}

StopOnSignals::~StopOnSignals() {
  if (--g_installed > 0) return;
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

bool StopOnSignals::requested() {
  return g_signal != 0;
}
int StopOnSignals::signal_number() {
  return int(g_signal);
}
void StopOnSignals::reset() {
  g_signal = 0;
}

}  // namespace capture
