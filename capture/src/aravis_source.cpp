// aravis:NAME through Aravis 0.8: the camera's own timestamps (ns), its pixel format asked for,
// exposure, gain, frame rate and a hardware trigger on Line0 set when given. aravis:fake opens
// Aravis's built-in fake GigE Vision camera (a test pattern), so a rig can be tried without one.
#include <arv.h>

#include <atomic>

#include "aravis_source.h"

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
        frame.format = format_;
        frame.width = uint32_t(arv_buffer_get_image_width(buffer));
        frame.height = uint32_t(arv_buffer_get_image_height(buffer));
        size_t need = size_t(frame.width) * frame.height * bytes_per_pixel(format_);
        if (size < need || arv_buffer_get_image_pixel_format(buffer) != arv_format(format_)) {
          arv_stream_push_buffer(stream_, buffer);
          error = "a buffer of another size or format than asked for";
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
};

}  // namespace

std::unique_ptr<FrameSource> open_aravis_source(const std::string& spec, const std::string& name,
                                                const SourceOptions& options, std::string& error) {
  auto source = std::make_unique<AravisSource>(spec, options.format);
  std::string e = source->open(name, options);
  if (!e.empty()) {
    error = spec + ": " + e;
    return nullptr;
  }
  return source;
}

}  // namespace capture
