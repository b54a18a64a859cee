// capture's sources: GStreamer pipelines and a video file made at test time from the bundled
// chessboard frames (gst-launch-1.0, raw GRAY8 in Matroska: lossless), PTS as timestamps; the
// error paths of sources whose device is not here (V4L2, GenICam cameras) and of bad specs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <thread>

#include "capture/capture.h"
#include "capture/source.h"
#include "runtime/image.h"

namespace {

namespace fs = std::filesystem;

std::unique_ptr<capture::FrameSource> open(const std::string& spec, std::string& error,
                                           capture::PixelFormat f = capture::PixelFormat::Mono8) {
  capture::SourceOptions o;
  o.format = f;
  return capture::open_source(spec, o, error);
}

std::vector<capture::Frame> read_all(capture::FrameSource& s) {
  std::vector<capture::Frame> out;
  capture::Frame f;
  std::string error;
  capture::ReadStatus st;
  while ((st = s.read(f, error)) == capture::ReadStatus::Frame) out.push_back(f);
  EXPECT_EQ(st, capture::ReadStatus::End) << error;
  return out;
}

TEST(Sources, GstPipelineGivesFramesWithPtsTimestamps) {
  std::string error;
  auto s =
      open("gst:videotestsrc num-buffers=5 ! video/x-raw,width=66,height=40,framerate=30/1", error);
  ASSERT_TRUE(s) << error;
  EXPECT_FALSE(s->live());
  auto frames = read_all(*s);
  ASSERT_EQ(frames.size(), 5u);
  for (size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].format, capture::PixelFormat::Mono8);
    EXPECT_EQ(frames[k].width, 66u);  // rows not a multiple of 4: the stride is removed
    EXPECT_EQ(frames[k].height, 40u);
    EXPECT_EQ(frames[k].data.size(), 66u * 40u);
    EXPECT_EQ(frames[k].clock, capture::TimestampClock::Camera);
    EXPECT_EQ(frames[k].timestamp_ns, int64_t(k) * 1'000'000'000 / 30) << k;
    EXPECT_EQ(frames[k].sequence, k);
  }
}

TEST(Sources, ALivePipelineSaysItIsLive) {
  std::string error;
  auto s =
      open("gst:videotestsrc is-live=true num-buffers=2 ! video/x-raw,width=8,height=8", error);
  ASSERT_TRUE(s) << error;
  EXPECT_TRUE(s->live());
  EXPECT_EQ(read_all(*s).size(), 2u);
}

TEST(Sources, Mono16AndRgbComeConverted) {
  std::string error;
  auto s = open("gst:videotestsrc num-buffers=1 pattern=white ! video/x-raw,width=8,height=4",
                error, capture::PixelFormat::Mono16);
  ASSERT_TRUE(s) << error;
  auto frames = read_all(*s);
  ASSERT_EQ(frames.size(), 1u);
  ASSERT_EQ(frames[0].data.size(), 8u * 4u * 2u);
  uint16_t v;
  std::memcpy(&v, frames[0].data.data(), 2);
  EXPECT_GT(v, 60000);  // white
  s = open("gst:videotestsrc num-buffers=1 pattern=red ! video/x-raw,width=8,height=4", error,
           capture::PixelFormat::RGB8);
  ASSERT_TRUE(s) << error;
  frames = read_all(*s);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_GT(frames[0].data[0], 200);
  EXPECT_LT(frames[0].data[1], 40);
}

TEST(Sources, FileSourceReadsAVideoMadeFromTheBundledFramesFrameForFrame) {
  fs::path dir = fs::temp_directory_path() / ("fx9_capture_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string video = (dir / "left.mkv").string();
  std::string cmd = "gst-launch-1.0 -q multifilesrc location=" FX9_SOURCE_DIR
                    "/data/left0%d.jpg start-index=1 stop-index=3 caps=image/jpeg,framerate=10/1"
                    " ! jpegdec idct-method=islow ! videoconvert ! video/x-raw,format=GRAY8 ! "
                    "matroskamux ! filesink"
                    " location=" +
                    video;
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::string error;
  auto s = open("file:" + video, error);
  ASSERT_TRUE(s) << error;
  auto frames = read_all(*s);
  ASSERT_EQ(frames.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(frames[k].timestamp_ns, int64_t(k) * 100'000'000);
    rt::Image expected;
    ASSERT_EQ(
        rt::read_image(FX9_SOURCE_DIR "/data/left0" + std::to_string(k + 1) + ".jpg", expected),
        "");
    ASSERT_EQ(frames[k].width, expected.width);
    ASSERT_EQ(frames[k].height, expected.height);
    // The same JPEG decoded by jpegdec (islow, libjpeg's default IDCT) and by fx9: equal.
    size_t differ = 0;
    for (uint32_t y = 0; y < expected.height; ++y)
      for (uint32_t x = 0; x < expected.width; ++x)
        differ += frames[k].data[size_t(y) * expected.width + x] !=
                  uint8_t(std::lround(expected.at(x, y, 0) * 255.0f));
    EXPECT_EQ(differ, 0u) << "frame " << k;
  }
  fs::remove_all(dir);
}

TEST(Sources, BadSpecsAndMissingDevicesAreClearErrors) {
  std::string error;
  EXPECT_FALSE(open("left.avi", error));
  EXPECT_NE(error.find("not a source (file:PATH"), std::string::npos) << error;
  EXPECT_FALSE(open("file:/nonexistent/fx9.mkv", error));
  EXPECT_EQ(error, "file:/nonexistent/fx9.mkv: no such file");
  EXPECT_FALSE(open("file:" FX9_SOURCE_DIR "/data/README.md", error));
  EXPECT_NE(error.find("does not start"), std::string::npos) << error;
  EXPECT_FALSE(open("gst:nosuchelementfx9 ! fakesink", error));
  EXPECT_NE(error.find("does not parse"), std::string::npos) << error;
  EXPECT_NE(error.find("nosuchelementfx9"), std::string::npos) << error;
  EXPECT_FALSE(open("v4l2:/dev/video_fx9_absent", error));
  EXPECT_EQ(error.rfind("v4l2:/dev/video_fx9_absent: no such device", 0), 0u) << error;
  EXPECT_FALSE(open("gst:videotestsrc", error, capture::PixelFormat::BayerRGGB16));
  EXPECT_NE(error.find("no caps for bayer_rggb16"), std::string::npos) << error;
  EXPECT_FALSE(open("gst:", error));
  EXPECT_EQ(error, "gst:: gst: needs a pipeline");
}

TEST(Sources, AnAbsentGenICamCameraIsAClearError) {
  std::string error;
  EXPECT_FALSE(open("aravis:fx9-no-such-camera", error));
  if (capture::source_kind_available("aravis"))
    EXPECT_EQ(error.rfind("aravis:fx9-no-such-camera: no such camera", 0), 0u) << error;
  else
    EXPECT_NE(error.find("without Aravis"), std::string::npos) << error;
}

}  // namespace

namespace {

// Aravis's built-in fake GenICam camera, in process: frames with the camera's own timestamps.
TEST(Sources, TheAravisFakeCameraGivesFramesWithCameraTimestamps) {
  if (!capture::source_kind_available("aravis")) GTEST_SKIP() << "built without Aravis";
  std::string error;
  capture::SourceOptions o;
  o.frame_rate = 50;
  auto s = capture::open_source("aravis:fake", o, error);
  ASSERT_TRUE(s) << error;
  EXPECT_TRUE(s->live());
  capture::Frame a, b;
  ASSERT_EQ(s->read(a, error), capture::ReadStatus::Frame) << error;
  ASSERT_EQ(s->read(b, error), capture::ReadStatus::Frame) << error;
  EXPECT_EQ(a.clock, capture::TimestampClock::Camera);
  EXPECT_GT(a.width, 0u);
  EXPECT_EQ(a.data.size(), size_t(a.width) * a.height);
  EXPECT_GT(b.timestamp_ns, a.timestamp_ns);
  EXPECT_EQ(b.sequence, 1u);
  s->stop();
  EXPECT_EQ(s->read(a, error), capture::ReadStatus::End);
}

}  // namespace

namespace {

// The bundled chessboard frame k (1..13) of one side as 8-bit grey, as the fake camera sends it.
std::vector<uint8_t> bundled_grey(const char* side, int k) {
  char path[512];
  std::snprintf(path, sizeof path, "%s/data/%s%02d.jpg", FX9_SOURCE_DIR, side, k);
  rt::Image image;
  EXPECT_EQ(rt::read_image(path, image), "") << path;
  std::vector<uint8_t> grey(size_t(image.width) * image.height);
  for (size_t i = 0; i < grey.size(); ++i)
    grey[i] = uint8_t(std::lround(image.data[i * image.channels] * 255.0f));
  return grey;
}

// Two image-fed fake cameras (aravis:fake:IMAGES) at 20 fps as a rig, `right_offset_ns` added to
// the right camera's timestamps; runs until `pairs` are kept (0: for two seconds).
capture::SyncReport run_fake_rig(int64_t right_offset_ns, uint64_t pairs,
                                 std::vector<capture::FramePair>& kept) {
  capture::SourceOptions o;
  o.frame_rate = 20;
  std::string error;
  auto left = capture::open_source("aravis:fake:" FX9_SOURCE_DIR "/data/left%02d.jpg", o, error);
  EXPECT_TRUE(left) << error;
  o.timestamp_offset_ns = right_offset_ns;
  auto right = capture::open_source("aravis:fake:" FX9_SOURCE_DIR "/data/right%02d.jpg", o, error);
  EXPECT_TRUE(right) << error;
  if (!left || !right) return {};
  capture::CaptureOptions c;
  c.max_pairs = pairs;
  c.queue_pairs = 64;  // the test takes its time; no pair may drop for that
  capture::PairedCapture rig(std::move(left), std::move(right), c);
  rig.start();
  std::thread stopper;
  if (pairs == 0)
    stopper = std::thread([&] {
      std::this_thread::sleep_for(std::chrono::seconds(2));
      rig.stop("two seconds");
    });
  capture::FramePair p;
  while (rig.next(p)) kept.push_back(std::move(p));
  if (stopper.joinable()) stopper.join();
  return rig.report();
}

TEST(Sources, TwoFakeCamerasFedTheBundledPairsAreASynchronisedRig) {
  if (!capture::source_kind_available("aravis")) GTEST_SKIP() << "built without Aravis";
  std::vector<capture::FramePair> kept;
  capture::SyncReport r = run_fake_rig(0, 6, kept);
  ASSERT_GE(kept.size(), 6u) << capture::to_text(r);
  EXPECT_EQ(r.dropped_beyond_tolerance, 0u) << capture::to_text(r);
  EXPECT_EQ(r.max_abs_skew_ns, 0) << capture::to_text(r);
  EXPECT_EQ(r.clock_left, capture::TimestampClock::Camera);
  // Each pair is the bundled pair k of the instant both were made for, byte for byte: what
  // fx9 preprocess reads from the JPEG files, so its rectification of them is the same.
  for (const capture::FramePair& p : kept) {
    ASSERT_EQ(p.left.timestamp_ns, p.right.timestamp_ns);
    ASSERT_EQ(p.left.width, 640u);
    ASSERT_EQ(p.left.height, 480u);
    // The bundled pairs are 01..09 and 11..14: image k of the 13 is the instant's number mod 13.
    int k = int(p.left.timestamp_ns / 50000000 % 13) + 1;
    if (k >= 10) ++k;
    EXPECT_TRUE(p.left.data == bundled_grey("left", k)) << "left " << k;
    EXPECT_TRUE(p.right.data == bundled_grey("right", k)) << "right " << k;
  }
}

TEST(Sources, AFakeCameraShiftedPastTheToleranceLosesEveryPairCounted) {
  if (!capture::source_kind_available("aravis")) GTEST_SKIP() << "built without Aravis";
  // 200 us against the 125 us tolerance: every frame that met its partner is dropped with it.
  std::vector<capture::FramePair> kept;
  capture::SyncReport r = run_fake_rig(200000, 0, kept);
  EXPECT_TRUE(kept.empty());
  EXPECT_EQ(r.kept, 0u) << capture::to_text(r);
  EXPECT_GT(r.dropped_beyond_tolerance, 10u) << capture::to_text(r);
  // Counted exactly: every frame received is in a dropped pair or unmatched (the first and the
  // last, where one camera started or stopped a period before the other).
  EXPECT_EQ(r.frames_left, r.dropped_beyond_tolerance + r.unmatched_left) << capture::to_text(r);
  EXPECT_EQ(r.frames_right, r.dropped_beyond_tolerance + r.unmatched_right) << capture::to_text(r);
  EXPECT_EQ(r.max_abs_skew_ns, 0);  // over kept pairs, of which there are none
}

}  // namespace
