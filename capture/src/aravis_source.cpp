// aravis:NAME through Aravis 0.8: the camera's own timestamps (ns), its pixel format asked for,
// exposure, gain, frame rate and a hardware trigger on Line0 set when given. aravis:fake opens
// Aravis's built-in fake GigE Vision camera (a test pattern), so a rig can be tried without one;
// aravis:fake:IMAGES a fake camera of its own, in process, whose frames are those images.
#include <arv.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "aravis_source.h"
#include "runtime/image.h"

namespace capture {

namespace {

ArvPixelFormat arv_format(PixelFormat f) {
  switch (f) {
    case PixelFormat::Mono8:
      return ARV_PIXEL_FORMAT_MONO_8;
    case PixelFormat::Mono16:
      return ARV_PIXEL_FORMAT_MONO_16;
    case PixelFormat::BayerRGGB8:
      return ARV_PIXEL_FORMAT_BAYER_RG_8;
    case PixelFormat::BayerBGGR8:
      return ARV_PIXEL_FORMAT_BAYER_BG_8;
    case PixelFormat::BayerGRBG8:
      return ARV_PIXEL_FORMAT_BAYER_GR_8;
    case PixelFormat::BayerGBRG8:
      return ARV_PIXEL_FORMAT_BAYER_GB_8;
    case PixelFormat::BayerRGGB16:
      return ARV_PIXEL_FORMAT_BAYER_RG_16;
    case PixelFormat::BayerBGGR16:
      return ARV_PIXEL_FORMAT_BAYER_BG_16;
    case PixelFormat::BayerGRBG16:
      return ARV_PIXEL_FORMAT_BAYER_GR_16;
    case PixelFormat::BayerGBRG16:
      return ARV_PIXEL_FORMAT_BAYER_GB_16;
    case PixelFormat::RGB8:
      return ARV_PIXEL_FORMAT_RGB_8_PACKED;
  }
  return ARV_PIXEL_FORMAT_MONO_8;
}

// Takes a GError's message (and frees it); "" when there was none.
std::string take(GError*& err) {
  if (!err) return "";
  std::string m = err->message;
  g_clear_error(&err);
  return m;
}

// The frames of an image-fed fake camera: one file, or a numbered sequence ("left%02d.jpg",
// every number from 0 to 9999 present), each converted to 8-bit grey (Rec. 601
// luma for colour files), all of one size.
struct FakeFeed {
  uint32_t width = 0, height = 0;
  std::vector<std::vector<uint8_t>> images;
  int64_t period_ns = 0;  // the frame period the camera was set to
};

std::string load_feed(const std::string& pattern, FakeFeed& feed) {
  std::vector<std::string> paths;
  if (pattern.find('%') == std::string::npos) {
    paths.push_back(pattern);
  } else {
    // Every number that exists, in order: sequences have gaps (OpenCV's chessboard pairs skip 10).
    for (int i = 0; i < 10000; ++i) {
      char path[4096];
      if (std::snprintf(path, sizeof path, pattern.c_str(), i) >= int(sizeof path)) break;
      std::error_code ec;
      if (std::filesystem::is_regular_file(path, ec)) paths.push_back(path);
    }
    if (paths.empty()) return "no image matches '" + pattern + "'";
  }
  for (const std::string& path : paths) {
    rt::Image image;
    if (std::string e = rt::read_image(path, image); !e.empty()) return e;
    if (feed.images.empty()) {
      feed.width = image.width;
      feed.height = image.height;
    } else if (image.width != feed.width || image.height != feed.height) {
      return path + ": " + std::to_string(image.width) + "x" + std::to_string(image.height) +
             ", not the " + std::to_string(feed.width) + "x" + std::to_string(feed.height) +
             " of the first image";
    }
    std::vector<uint8_t> grey(size_t(image.width) * image.height);
    for (size_t i = 0; i < grey.size(); ++i) {
      const float* px = &image.data[i * image.channels];
      float v = image.channels >= 3 ? 0.299f * px[0] + 0.587f * px[1] + 0.114f * px[2] : px[0];
      grey[i] = uint8_t(std::lround(std::fmin(std::fmax(v, 0.0f), 1.0f) * 255.0f));
    }
    feed.images.push_back(std::move(grey));
  }
  return "";
}

// Runs on the fake camera's stream thread for each frame. Aravis's fake camera wakes on the
// multiples of its frame period (of the real-time clock) and stamps a frame with the time it
// fills it; this camera stamps the period it woke for instead, as a triggered camera stamps its
// exposure start. Two such cameras at one rate are then a synchronised rig: the same instant and
// the same image number k (instant / period modulo the number of images) on both.
void fill_from_feed(ArvBuffer* buffer, void* data, guint32, guint32, ArvPixelFormat) {
  const FakeFeed& feed = *static_cast<const FakeFeed*>(data);
  int64_t period = feed.period_ns;
  int64_t tick = (int64_t(arv_buffer_get_timestamp(buffer)) + period / 2) / period;
  const std::vector<uint8_t>& image = feed.images[size_t(tick) % feed.images.size()];
  // The buffer was allocated with the camera's payload, the images' size (AravisSource::open_fed
  // sets the region to it); arv_buffer_get_data's size is what was received, 0 until filled.
  size_t size = 0;
  auto* out = static_cast<uint8_t*>(const_cast<void*>(arv_buffer_get_data(buffer, &size)));
  if (out) std::memcpy(out, image.data(), image.size());
  arv_buffer_set_timestamp(buffer, guint64(tick * period));
}

class AravisSource : public FrameSource {
 public:
  AravisSource(std::string name, PixelFormat format) : name_(std::move(name)), format_(format) {}
  ~AravisSource() override {
    if (camera_ && started_) {
      GError* err = nullptr;
      arv_camera_stop_acquisition(camera_, &err);
      g_clear_error(&err);
    }
    if (stream_) g_object_unref(stream_);
    if (camera_) g_object_unref(camera_);
  }

  // aravis:fake:IMAGES: an ArvFakeDevice of its own (so two of them make a rig) at the frame
  // rate asked for (10 fps when none), Mono8, the images' size.
  std::string open_fed(const std::string& pattern, const SourceOptions& o) {
    if (format_ != PixelFormat::Mono8)
      return std::string("a fake camera fed images gives Mono8 frames, not ") +
             pixel_format_name(format_);
    if (std::string e = load_feed(pattern, feed_); !e.empty()) return e;
    static std::atomic<int> serial{0};
    GError* err = nullptr;
    ArvDevice* device = arv_fake_device_new(("fx9-fake-" + std::to_string(serial++)).c_str(), &err);
    if (!device) return "no fake device: " + take(err);
    camera_ = arv_camera_new_with_device(device, &err);
    g_object_unref(device);  // the camera holds it
    if (!camera_) return "no fake camera: " + take(err);
    double rate = o.frame_rate > 0 ? o.frame_rate : 10;
    arv_camera_set_region(camera_, 0, 0, gint(feed_.width), gint(feed_.height), &err);
    if (err)
      return std::to_string(feed_.width) + "x" + std::to_string(feed_.height) + ": " + take(err);
    // The fake camera keeps its period in whole microseconds: the grid it wakes on.
    arv_camera_set_frame_rate(camera_, rate, &err);
    if (err) return "frame rate: " + take(err);
    rate = arv_camera_get_frame_rate(camera_, &err);
    if (err || !(rate > 0)) return "frame rate: " + (err ? take(err) : std::string("none"));
    feed_.period_ns = std::llround(1e6 / rate) * 1000;
    arv_fake_camera_set_fill_pattern(
        arv_fake_device_get_fake_camera(ARV_FAKE_DEVICE(arv_camera_get_device(camera_))),
        fill_from_feed, &feed_);
    SourceOptions rest = o;
    rest.frame_rate = rate;
    return configure_and_start(rest);
  }

  std::string open(const std::string& device, const SourceOptions& o) {
    GError* err = nullptr;
    std::string id = device;
    if (id == "fake") {
      arv_enable_interface("Fake");
      id = "Fake_1";
    }
    camera_ = arv_camera_new(id.empty() ? nullptr : id.c_str(), &err);
    if (!camera_) {
      std::string m = take(err);
      return "no such camera" + (m.empty() ? std::string() : " (" + m + ")") +
             "; arv-tool-0.8 lists the cameras present";
    }
    // Emitted from Aravis's own thread when the camera is unplugged or stops answering.
    return configure_and_start(o);
  }

  std::string configure_and_start(const SourceOptions& o) {
    GError* err = nullptr;
    g_signal_connect(arv_camera_get_device(camera_), "control-lost",
                     G_CALLBACK(+[](ArvDevice*, gpointer self) {
                       static_cast<AravisSource*>(self)->lost_ = true;
                     }),
                     this);
    arv_camera_set_pixel_format(camera_, arv_format(format_), &err);
    if (err) return "pixel format " + std::string(pixel_format_name(format_)) + ": " + take(err);
    if (o.exposure_us >= 0) arv_camera_set_exposure_time(camera_, o.exposure_us, &err);
    if (err) return "exposure: " + take(err);
    if (o.gain_db >= 0) arv_camera_set_gain(camera_, o.gain_db, &err);
    if (err) return "gain: " + take(err);
    if (o.hardware_trigger) {
      arv_camera_set_trigger(camera_, "Line0", &err);
      if (err) return "hardware trigger on Line0: " + take(err);
    } else if (o.frame_rate > 0) {
      arv_camera_set_frame_rate(camera_, o.frame_rate, &err);
      if (err) return "frame rate: " + take(err);
    }
    stream_ = arv_camera_create_stream(camera_, nullptr, nullptr, &err);
    if (!stream_) return "no stream: " + take(err);
    guint payload = arv_camera_get_payload(camera_, &err);
    if (err) return "payload size: " + take(err);
    payload_ = payload;
    for (int i = 0; i < 8; ++i) arv_stream_push_buffer(stream_, arv_buffer_new(payload, nullptr));
    arv_camera_start_acquisition(camera_, &err);
    if (err) return "acquisition does not start: " + take(err);
    started_ = true;
    return "";
  }

  const std::string& name() const override { return name_; }
  void stop() override { stopping_ = true; }

  ReadStatus read(Frame& frame, std::string& error) override {
    for (;;) {
      if (stopping_) return ReadStatus::End;
      ArvBuffer* buffer = arv_stream_timeout_pop_buffer(stream_, 50000);
      if (lost_) {
        if (buffer) arv_stream_push_buffer(stream_, buffer);
        error = "the camera disappeared (control lost)";
        return ReadStatus::Error;
      }
      // No frame for a while is normal under a hardware trigger.
      if (!buffer) continue;
      bool ok = arv_buffer_get_status(buffer) == ARV_BUFFER_STATUS_SUCCESS;
      if (ok) {
        size_t size = 0;
        const void* data = arv_buffer_get_data(buffer, &size);
        // A fill-pattern callback cannot set a buffer's received size (Aravis 0.8 has no public
        // setter; its own patterns write the private field), so an image-fed fake camera's
        // buffers hold the payload they were allocated with, which fill_from_feed filled.
        if (!feed_.images.empty()) size = payload_;
        frame.format = format_;
        frame.width = uint32_t(arv_buffer_get_image_width(buffer));
        frame.height = uint32_t(arv_buffer_get_image_height(buffer));
        size_t need = size_t(frame.width) * frame.height * bytes_per_pixel(format_);
        if (size < need || arv_buffer_get_image_pixel_format(buffer) != arv_format(format_)) {
          arv_stream_push_buffer(stream_, buffer);
          error = "a buffer of another size or format than asked for (" + std::to_string(size) +
                  " bytes of " + std::to_string(need) + ", pixel format " +
                  std::to_string(arv_buffer_get_image_pixel_format(buffer)) + ")";
          return ReadStatus::Error;
        }
        frame.data.assign(static_cast<const uint8_t*>(data),
                          static_cast<const uint8_t*>(data) + need);
        frame.timestamp_ns = int64_t(arv_buffer_get_timestamp(buffer));
        frame.clock = TimestampClock::Camera;
        frame.sequence = sequence_++;
      }
      arv_stream_push_buffer(stream_, buffer);
      if (ok) return ReadStatus::Frame;
    }
  }

 private:
  std::string name_;
  PixelFormat format_;
  std::atomic<bool> stopping_{false};
  ArvCamera* camera_ = nullptr;
  ArvStream* stream_ = nullptr;
  bool started_ = false;
  std::atomic<bool> lost_{false};
  uint64_t sequence_ = 0;
  FakeFeed feed_;  // an image-fed fake camera's frames (its stream thread reads them)
  size_t payload_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> open_aravis_source(const std::string& spec, const std::string& name,
                                                const SourceOptions& options, std::string& error) {
  auto source = std::make_unique<AravisSource>(spec, options.format);
  std::string e = name.rfind("fake:", 0) == 0 ? source->open_fed(name.substr(5), options)
                                              : source->open(name, options);
  if (!e.empty()) {
    error = spec + ": " + e;
    return nullptr;
  }
  return source;
}

}  // namespace capture
