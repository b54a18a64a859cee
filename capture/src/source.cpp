#include "capture/source.h"

#include "aravis_source.h"
#include "gst_source.h"

namespace capture {

bool source_kind_available(const std::string& kind) {
  if (kind == "file" || kind == "gst" || kind == "v4l2") return true;
#ifdef FX9_HAVE_ARAVIS
  if (kind == "aravis") return true;
#endif
  return false;
}

namespace {

// SourceOptions::timestamp_offset_ns around any source.
class OffsetSource : public FrameSource {
 public:
  OffsetSource(std::unique_ptr<FrameSource> inner, int64_t offset_ns)
      : inner_(std::move(inner)), offset_ns_(offset_ns) {}
  const std::string& name() const override { return inner_->name(); }
  ReadStatus read(Frame& frame, std::string& error) override {
    ReadStatus s = inner_->read(frame, error);
    if (s == ReadStatus::Frame) frame.timestamp_ns += offset_ns_;
    return s;
  }
  void stop() override { inner_->stop(); }
  bool live() const override { return inner_->live(); }

 private:
  std::unique_ptr<FrameSource> inner_;
  int64_t offset_ns_;
};

std::unique_ptr<FrameSource> open_unshifted(const std::string& spec, const SourceOptions& options,
                                            std::string& error) {
  size_t colon = spec.find(':');
  std::string kind = colon == std::string::npos ? "" : spec.substr(0, colon);
  std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "file" || kind == "gst" || kind == "v4l2") {
    if (rest.empty()) {
      error = spec + ": " + kind + ": needs " +
              (kind == "file"  ? "a path"
               : kind == "gst" ? "a pipeline"
                               : "a device");
      return nullptr;
    }
    return open_gst_source(spec, kind, rest, options, error);
  }
  if (kind == "aravis") {
#ifdef FX9_HAVE_ARAVIS
    return open_aravis_source(spec, rest, options, error);
#else
    error = spec + ": fx9 was built without Aravis (install libaravis-dev and rebuild)";
    return nullptr;
#endif
  }
  error = "'" + spec + "': not a source (file:PATH, gst:PIPELINE, v4l2:/dev/videoN, aravis:NAME)";
  return nullptr;
}

}  // namespace

std::unique_ptr<FrameSource> open_source(const std::string& spec, const SourceOptions& options,
                                         std::string& error) {
  std::unique_ptr<FrameSource> source = open_unshifted(spec, options, error);
  if (source && options.timestamp_offset_ns != 0)
    source = std::make_unique<OffsetSource>(std::move(source), options.timestamp_offset_ns);
  return source;
}

}  // namespace capture
