// Where frames come from. open_source parses a source spec:
//   file:PATH            a video file (or anything GStreamer's decodebin reads), buffer PTS
//   gst:PIPELINE         a GStreamer pipeline ending where fx9 adds "! appsink", buffer PTS
//   v4l2:/dev/videoN     a V4L2 device through GStreamer's v4l2src, buffer PTS
//   aravis:NAME          a GenICam camera through Aravis 0.8 (NAME as arv-tool lists it; empty:
//                        the first), the camera's timestamps
//   aravis:fake          Aravis's own fake camera (a test pattern)
//   aravis:fake:IMAGES   a fake GenICam camera in process whose frames are IMAGES (a file, or a
//                        numbered sequence "left%02d.jpg"), Mono8, looped; it stamps each frame
//                        with the multiple of its frame period it was made for, so two of them
//                        at one frame rate are a synchronised rig (image k on both at once)
// Sources that were not built in (no GStreamer, no Aravis) are an error naming the package.
#pragma once

#include <memory>
#include <string>

#include "capture/frame.h"

namespace capture {

enum class ReadStatus { Frame, End, Error };

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The spec it was opened from, for messages.
  virtual const std::string& name() const = 0;
  // Blocks until the next frame. End: the source ended (or stop() was called); Error: `error`
  // says what went wrong (a camera that disappeared, a stream that broke).
  virtual ReadStatus read(Frame& frame, std::string& error) = 0;
  // From any thread: makes a blocked read() return End soon.
  virtual void stop() = 0;
  // A live source (a camera) keeps running whether or not its frames are taken, so a slow
  // consumer means dropped frames; a file waits for the consumer instead.
  virtual bool live() const { return true; }
};

struct SourceOptions {
  // Convert what GStreamer decodes to this format (file:, gst:, v4l2:); Mono8 and Mono16 are
  // converted by videoconvert, RGB8 too; a Bayer format asks for that raw Bayer caps instead.
  PixelFormat format = PixelFormat::Mono8;
  // aravis: exposure in microseconds and gain in dB (< 0: the camera's), frame rate (< 0: the
  // camera's), hardware trigger on Line0 (a synchronised rig).
  double exposure_us = -1, gain_db = -1, frame_rate = -1;
  bool hardware_trigger = false;
  // Added to every frame's timestamp: a known constant offset between two cameras' clocks (or a
  // rig's tolerance tried out).
  int64_t timestamp_offset_ns = 0;
};

// Returns nullptr and a message naming the spec and the problem when it cannot open.
std::unique_ptr<FrameSource> open_source(const std::string& spec, const SourceOptions& options,
                                         std::string& error);

// Which kinds were built in: "file", "gst", "v4l2", "aravis".
bool source_kind_available(const std::string& kind);

}  // namespace capture
