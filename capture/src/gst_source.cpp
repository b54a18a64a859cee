// file:, gst: and v4l2: sources: a GStreamer 1.x pipeline ending in an appsink that asks for the
// pixel format fx9 wants; each buffer's PTS is the frame's timestamp.
#include <gst/app/gstappsink.h>
#include <gst/gst.h>
#include <gst/video/video.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>

#include "gst_source.h"

namespace capture {

namespace {

// Live pipelines share one clock and one base time, so two cameras' PTS (capture time minus
// base time) compare; files start at PTS 0 each, already comparable.
GstClockTime shared_base_time(GstClock* clock) {
  static std::once_flag once;
  static GstClockTime base = 0;
  std::call_once(once, [&] { base = gst_clock_get_time(clock); });
  return base;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// The appsink caps for `format`; "" where GStreamer 1.22 has no such caps.
std::string caps_for(PixelFormat f) {
  switch (f) {
    case PixelFormat::Mono8:
      return "videoconvert ! video/x-raw,format=GRAY8";
    case PixelFormat::Mono16:
      return "videoconvert ! video/x-raw,format=GRAY16_LE";
    case PixelFormat::RGB8:
      return "videoconvert ! video/x-raw,format=RGB";
    case PixelFormat::BayerRGGB8:
      return "video/x-bayer,format=rggb";
    case PixelFormat::BayerBGGR8:
      return "video/x-bayer,format=bggr";
    case PixelFormat::BayerGRBG8:
      return "video/x-bayer,format=grbg";
    case PixelFormat::BayerGBRG8:
      return "video/x-bayer,format=gbrg";
    default:
      return "";
  }
}

std::string take_error(GstElement* pipeline) {
  GstBus* bus = gst_element_get_bus(pipeline);
  std::string out;
  while (GstMessage* m = gst_bus_pop_filtered(bus, GST_MESSAGE_ERROR)) {
    GError* err = nullptr;
    gchar* debug = nullptr;
    gst_message_parse_error(m, &err, &debug);
    if (out.empty()) out = err ? err->message : "unknown GStreamer error";
    g_clear_error(&err);
    g_free(debug);
    gst_message_unref(m);
  }
  gst_object_unref(bus);
  return out;
}

class GstSource : public FrameSource {
 public:
  GstSource(std::string name, PixelFormat format, bool file)
      : name_(std::move(name)), format_(format), file_(file) {}
  ~GstSource() override {
    if (pipeline_) {
      gst_element_set_state(pipeline_, GST_STATE_NULL);
      gst_object_unref(pipeline_);
    }
    if (sink_) gst_object_unref(sink_);
  }

  std::string open(const std::string& description) {
    GError* err = nullptr;
    pipeline_ = gst_parse_launch(description.c_str(), &err);
    if (err) {
      std::string m = err->message;
      g_clear_error(&err);
      return "the pipeline does not parse: " + m;
    }
    if (!pipeline_) return "the pipeline does not parse";
    sink_ = gst_bin_get_by_name(GST_BIN(pipeline_), "fx9sink");
    if (!sink_) return "no appsink in the pipeline";
    if (!file_ && GST_IS_PIPELINE(pipeline_)) {
      GstClock* clock = gst_system_clock_obtain();
      gst_pipeline_use_clock(GST_PIPELINE(pipeline_), clock);
      gst_element_set_start_time(pipeline_, GST_CLOCK_TIME_NONE);
      gst_element_set_base_time(pipeline_, shared_base_time(clock));
      gst_object_unref(clock);
    }
    // PAUSED first: a live source (a camera) says so by not prerolling.
    GstStateChangeReturn ret = gst_element_set_state(pipeline_, GST_STATE_PAUSED);
    if (ret != GST_STATE_CHANGE_FAILURE) {
      live_ = ret == GST_STATE_CHANGE_NO_PREROLL;
      ret = gst_element_set_state(pipeline_, GST_STATE_PLAYING);
    }
    if (ret == GST_STATE_CHANGE_FAILURE) {
      std::string e = take_error(pipeline_);
      return "the pipeline does not start" + (e.empty() ? std::string() : ": " + e);
    }
    // A file prerolls its first frame, or posts an error (not a video, no decoder): either
    // settles whether it opened at all.
    if (!live_) {
      GstBus* bus = gst_element_get_bus(pipeline_);
      GstMessage* m = gst_bus_timed_pop_filtered(
          bus, 10 * GST_SECOND, GstMessageType(GST_MESSAGE_ASYNC_DONE | GST_MESSAGE_ERROR));
      gst_object_unref(bus);
      if (!m) return "the pipeline does not start: no frame within 10 s";
      std::string e;
      if (GST_MESSAGE_TYPE(m) == GST_MESSAGE_ERROR) {
        GError* failure = nullptr;
        gst_message_parse_error(m, &failure, nullptr);
        e = failure ? failure->message : "unknown GStreamer error";
        g_clear_error(&failure);
      }
      gst_message_unref(m);
      if (!e.empty()) return "the pipeline does not start: " + e;
    }
    return "";
  }

  const std::string& name() const override { return name_; }
  bool live() const override { return live_; }
  void stop() override { stopping_ = true; }

  ReadStatus read(Frame& frame, std::string& error) override {
    GstAppSink* sink = GST_APP_SINK(sink_);
    GstSample* sample = nullptr;
    while (!sample) {
      if (stopping_) return ReadStatus::End;
      sample = gst_app_sink_try_pull_sample(sink, 50 * GST_MSECOND);
      if (!sample) {
        std::string e = take_error(pipeline_);
        if (!e.empty()) {
          error = e;
          return ReadStatus::Error;
        }
        if (gst_app_sink_is_eos(sink)) return ReadStatus::End;
      }
    }
    auto arrival = std::chrono::steady_clock::now();
    std::string e = to_frame(sample, frame);
    gst_sample_unref(sample);
    if (!e.empty()) {
      error = e;
      return ReadStatus::Error;
    }
    if (frame.clock == TimestampClock::Arrival)
      frame.timestamp_ns =
          std::chrono::duration_cast<std::chrono::nanoseconds>(arrival.time_since_epoch()).count();
    frame.sequence = sequence_++;
    return ReadStatus::Frame;
  }

 private:
  std::string to_frame(GstSample* sample, Frame& frame) {
    GstBuffer* buffer = gst_sample_get_buffer(sample);
    GstCaps* caps = gst_sample_get_caps(sample);
    if (!buffer || !caps) return "a sample without buffer or caps";
    GstStructure* s = gst_caps_get_structure(caps, 0);
    int w = 0, h = 0;
    if (!gst_structure_get_int(s, "width", &w) || !gst_structure_get_int(s, "height", &h) ||
        w <= 0 || h <= 0)
      return "a sample without a size";
    frame.format = format_;
    frame.width = uint32_t(w);
    frame.height = uint32_t(h);
    size_t row = size_t(w) * bytes_per_pixel(format_);
    // Raw video rows are padded to 4 bytes (GstVideoInfo's stride); Bayer rows are packed
    // unless the caps say otherwise.
    size_t stride = row;
    if (!is_bayer(format_)) {
      GstVideoInfo info;
      if (!gst_video_info_from_caps(&info, caps)) return "caps fx9 cannot read";
      stride = size_t(GST_VIDEO_INFO_PLANE_STRIDE(&info, 0));
    }
    GstMapInfo map;
    if (!gst_buffer_map(buffer, &map, GST_MAP_READ)) return "a buffer that does not map";
    bool short_buffer = map.size < stride * size_t(h - 1) + row;
    if (!short_buffer) {
      frame.data.resize(row * size_t(h));
      for (size_t y = 0; y < size_t(h); ++y)
        std::copy_n(map.data + y * stride, row, frame.data.data() + y * row);
    }
    gst_buffer_unmap(buffer, &map);
    if (short_buffer) return "a buffer smaller than its caps say";
    GstClockTime pts = GST_BUFFER_PTS(buffer);
    if (GST_CLOCK_TIME_IS_VALID(pts)) {
      frame.timestamp_ns = int64_t(pts);
      frame.clock = TimestampClock::Camera;
    } else {
      frame.clock = TimestampClock::Arrival;
    }
    return "";
  }

  std::string name_;
  PixelFormat format_;
  bool file_;
  bool live_ = false;
  std::atomic<bool> stopping_{false};
  GstElement* pipeline_ = nullptr;
  GstElement* sink_ = nullptr;
  uint64_t sequence_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_gst_source(const std::string& spec, const std::string& kind,
                                             const std::string& rest, const SourceOptions& options,
                                             std::string& error) {
  static std::once_flag init;
  std::call_once(init, [] { gst_init(nullptr, nullptr); });
  std::string caps = caps_for(options.format);
  if (caps.empty()) {
    error = spec + ": GStreamer 1.22 has no caps for " +
            std::string(pixel_format_name(options.format)) + " (16-bit Bayer comes from aravis:)";
    return nullptr;
  }
  // No drops inside the appsink: fx9 counts what it drops itself (capture.h).
  std::string sink = " ! " + caps + " ! appsink name=fx9sink sync=false max-buffers=4 drop=false";
  std::string description;
  if (kind == "file") {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(rest, ec)) {
      error = spec + ": no such file";
      return nullptr;
    }
    description = "filesrc location=" + quoted(rest) + " ! decodebin" + sink;
  } else if (kind == "v4l2") {
    std::error_code ec;
    if (!std::filesystem::exists(rest, ec)) {
      error = spec + ": no such device (is the camera plugged in? v4l2-ctl --list-devices)";
      return nullptr;
    }
    description = "v4l2src device=" + quoted(rest) + sink;
  } else {
    description = rest + sink;
  }
  auto source = std::make_unique<GstSource>(spec, options.format, kind == "file");
  std::string e = source->open(description);
  if (!e.empty()) {
    error = spec + ": " + e;
    return nullptr;
  }
  return source;
}

}  // namespace capture
