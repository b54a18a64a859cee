// fx9 capture: the thesis's live stage. Two sources (cameras, video files, GStreamer pipelines)
// read on their own threads, their frames paired by timestamp within --sync-us, each pair
// undistorted and rectified on the GPU by fx9 preprocess's rectifier (vision::StereoRectifier)
// and written; a status line while it runs and a sync report at the end (--json too).
//   fx9 capture --left aravis:cam0 --right aravis:cam1 --calib rig.xml -o out/ --format bayer_rggb8
//   fx9 capture --left file:left.mkv --right file:right.mkv --calib rig.xml -o out/ --frames 100
// Ctrl-C (SIGINT) or SIGTERM ends the run cleanly: the pairs in flight are written whole, the
// report printed, exit code 0. A source that fails ends it with exit code 1.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>

#include "capture/capture.h"
#include "capture/frame_image.h"
#include "commands.h"
#include "hostmath/calibration_io.h"
#include "rectify_mode_args.h"
#include "runtime/device.h"
#include "vision/stereo_rectifier.h"

namespace fx9_tools {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct CaptureArgs {
  std::string left, right, calibration, output, format = "mono8", demosaic = "malvar";
  std::string device = "osmesa";
  std::string effects_dir = bundled_effects_dir();
  uint64_t frames = 0;
  double sync_us = 125;
  bool json = false, grey = false;
  RectifyModeArgs mode;
  double exposure_us = -1, gain_db = -1, fps = -1;
  bool trigger = false;
};

struct PairTimes {
  uint64_t index;
  int64_t left_ns, right_ns;
};

// Writes the file through a temporary and a rename, so it is whole or absent.
std::string write_text_file(const fs::path& path, const std::string& text) {
  fs::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) return path.string() + ": cannot write";
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  return ec ? path.string() + ": " + ec.message() : "";
}

std::string pair_name(const std::string& dir, const char* side, uint64_t index) {
  char name[48];
  std::snprintf(name, sizeof name, "%s_rect_%06llu.png", side, (unsigned long long)index);
  return (fs::path(dir) / name).string();
}

// "  12.5 pairs/s  kept 120  dropped 3  skew mean 12.1 us max 80.0 us" over itself on a terminal.
class StatusLine {
 public:
  StatusLine() : on_(isatty(STDERR_FILENO)) {}
  void update(const capture::SyncReport& r, bool force = false) {
    if (!on_) return;
    auto now = Clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    std::fprintf(stderr,
                 "\r  %.1f pairs/s  kept %llu  dropped %llu  skew mean %.1f us max %.1f us ", r.fps,
                 (unsigned long long)r.delivered_pairs(), (unsigned long long)r.dropped_pairs(),
                 r.mean_abs_skew_ns / 1000.0, double(r.max_abs_skew_ns) / 1000.0);
  }
  void end() {
    if (on_) std::fprintf(stderr, "\n");
  }

 private:
  bool on_;
  Clock::time_point last_{};
};

int run_capture(const CaptureArgs& a) {
  if (a.left.empty() || a.right.empty()) return fail("give both sources: --left SRC --right SRC");
  if (a.calibration.empty())
    return fail("give the stereo calibration: --calib FILE (fx9 calibrate -o writes one)");
  if (!(a.sync_us > 0)) return fail("--sync-us takes a tolerance above 0 microseconds");
  vision::RectifyMode mode;
  if (std::string e = rectify_mode(a.mode, mode); !e.empty()) return fail(e);
  capture::SourceOptions so;
  if (!capture::parse_pixel_format(a.format, so.format))
    return fail("--format '" + a.format +
                "': expected mono8, mono16, rgb8, bayer_rggb8 .. bayer_gbrg8 or bayer_rggb16 .. "
                "bayer_gbrg16");
  if (a.demosaic != "malvar" && a.demosaic != "bilinear")
    return fail("--demosaic '" + a.demosaic + "': expected malvar or bilinear");
  so.exposure_us = a.exposure_us;
  so.gain_db = a.gain_db;
  so.frame_rate = a.fps;
  so.hardware_trigger = a.trigger;
  rt::DeviceKind kind;
  if (!rt::parse_device_kind(a.device, kind))
    return fail("unknown device '" + a.device + "' (expected osmesa or egl)");
  auto calibration = hostmath::read_stereo_calibration(a.calibration);
  if (!calibration) return fail(calibration.error());
  // The GPU first: a broken effect or device fails before any camera starts.
  std::string error;
  auto device = rt::create_device(kind, error);
  if (!device) return fail("cannot create the " + a.device + " device: " + error);
  rt::Renderer renderer(*device);
  auto rectifier =
      vision::StereoRectifier::create(renderer, a.effects_dir, *calibration, mode, error);
  if (!rectifier) return fail(error);
  std::unique_ptr<capture::Demosaicer> demosaicer;
  if (capture::is_bayer(so.format)) {
    demosaicer =
        capture::Demosaicer::create(renderer, a.effects_dir,
                                    a.demosaic == "bilinear" ? capture::DemosaicMethod::Bilinear
                                                             : capture::DemosaicMethod::Malvar,
                                    a.grey, error);
    if (!demosaicer) return fail(error);
  }

  auto left = capture::open_source(a.left, so, error);
  if (!left) return fail(error);
  auto right = capture::open_source(a.right, so, error);
  if (!right) return fail(error);
  if (!a.output.empty()) {
    std::error_code ec;
    fs::create_directories(a.output, ec);
    if (ec || !fs::is_directory(a.output))
      return fail(a.output + ": cannot create the output folder");
  }

  capture::StopOnSignals signals;
  capture::CaptureOptions co;
  co.tolerance_ns = int64_t(a.sync_us * 1000.0 + 0.5);
  co.max_pairs = a.frames;
  capture::PairedCapture run(std::move(left), std::move(right), co);
  const hostmath::ImageSize expected = calibration->stereo.first.size;
  const char* sides[2] = {"left", "right"};
  const std::string specs[2] = {a.left, a.right};
  std::vector<PairTimes> times;
  std::future<std::string> writing;
  StatusLine status;
  std::string failure;
  uint64_t written = 0;
  double latency_sum_ms = 0, latency_max_ms = 0;

  run.start();
  capture::FramePair pair;
  while (failure.empty() && run.next(pair)) {
    rt::Image out[2];
    const capture::Frame* frames[2] = {&pair.left, &pair.right};
    for (int k = 0; k < 2 && failure.empty(); ++k) {
      const capture::Frame& f = *frames[k];
      if (int(f.width) != expected.width || int(f.height) != expected.height) {
        failure = specs[k] + ": " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                  " frames, the calibration is for " + std::to_string(expected.width) + "x" +
                  std::to_string(expected.height);
        break;
      }
      rt::Image image;
      if (demosaicer) {
        std::string e = demosaicer->run(f);
        if (!e.empty()) {
          failure = specs[k] + ": " + e;
          break;
        }
        image = demosaicer->read_back();
      } else {
        image = capture::to_image(f);
      }
      // The same steps as fx9 preprocess: upload, render, read back; grey stays grey.
      std::string e = rectifier->upload(k, image);
      if (e.empty()) e = rectifier->render(k);
      if (!e.empty()) {
        failure = std::string(sides[k]) + " pair " + std::to_string(pair.index) + ": " + e;
        break;
      }
      out[k] = rectifier->read_back(k).with_channels(image.channels == 1 ? 1 : 3);
    }
    if (!failure.empty()) break;
    int64_t now =
        std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
            .count();
    double latency_ms = double(now - std::max(pair.left.arrival_ns, pair.right.arrival_ns)) / 1e6;
    latency_sum_ms += latency_ms;
    latency_max_ms = std::max(latency_max_ms, latency_ms);
    if (!a.output.empty()) {
      if (writing.valid() && !(failure = writing.get()).empty()) break;
      uint64_t index = pair.index;
      writing = std::async(
          std::launch::async,
          [dir = a.output, index](rt::Image l, rt::Image r) {
            std::string e = rt::write_image(pair_name(dir, "left", index), l);
            return e.empty() ? rt::write_image(pair_name(dir, "right", index), r) : e;
          },
          std::move(out[0]), std::move(out[1]));
      times.push_back({index, pair.left.timestamp_ns, pair.right.timestamp_ns});
    }
    ++written;
    status.update(run.report());
  }
  if (!failure.empty()) run.stop("failed");
  // The pair being written finishes before the report: every file whole.
  if (writing.valid()) {
    std::string e = writing.get();
    if (failure.empty()) failure = e;
  }
  capture::SyncReport report = run.report();
  // Rectified on the host, handed to the writer (not yet on disk).
  report.latency_mean_ms = written ? latency_sum_ms / double(written) : 0;
  report.latency_max_ms = latency_max_ms;
  status.update(report, true);
  status.end();
  if (!a.output.empty()) {
    std::string csv = "pair,left_ns,right_ns,skew_ns\n";
    for (const PairTimes& t : times)
      csv += std::to_string(t.index) + "," + std::to_string(t.left_ns) + "," +
             std::to_string(t.right_ns) + "," + std::to_string(t.left_ns - t.right_ns) + "\n";
    std::string e = write_text_file(fs::path(a.output) / "pairs.csv", csv);
    if (e.empty())
      e = write_text_file(fs::path(a.output) / "sync.json", capture::to_json(report) + "\n");
    if (failure.empty()) failure = e;
  }
  if (a.json)
    std::cout << capture::to_json(report) << "\n";
  else
    std::cerr << "fx9 capture: " << written << " rectified pairs ("
              << vision::rectify_mode_name(mode) << ", " << rectifier->width() << "x"
              << rectifier->height() << ")" << (a.output.empty() ? "" : " -> " + a.output + "/")
              << "\n"
              << capture::to_text(report);
  if (!run.error().empty()) return fail(run.error());
  if (!failure.empty()) return fail(failure);
  return 0;
}

}  // namespace

void register_capture(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CaptureArgs>();
  CLI::App* cmd = app.add_subcommand(
      "capture",
      "grab two cameras (or video files), pair their frames by timestamp and rectify each pair "
      "on the GPU as fx9 preprocess does, with a sync report");
  cmd->add_option("--left", args->left,
                  "left source: file:PATH, gst:'PIPELINE', v4l2:/dev/videoN, aravis:NAME or "
                  "aravis:fake:IMAGES (a fake camera showing those images)");
  cmd->add_option("--right", args->right, "right source, as --left");
  cmd->add_option("--calib", args->calibration,
                  "stereo calibration (OpenCV XML or YAML as fx9 calibrate writes)");
  cmd->add_option("-o,--output", args->output,
                  "folder for left_rect_NNNNNN.png, right_rect_NNNNNN.png, pairs.csv and sync.json "
                  "(none: rectify and report only)");
  cmd->add_option("--frames", args->frames, "stop after N kept pairs (0: until a source ends)");
  cmd->add_option("--sync-us", args->sync_us,
                  "the most two frames' timestamps may differ to be a pair (default 125 us)");
  cmd->add_flag("--json", args->json, "the sync report as JSON on stdout");
  cmd->add_option("--format", args->format,
                  "pixel format asked of the sources: mono8 (default), mono16, rgb8, "
                  "bayer_rggb8 .. bayer_gbrg8, bayer_rggb16 .. bayer_gbrg16 (Bayer: demosaiced "
                  "on the GPU by bayer.fx)");
  cmd->add_option("--demosaic", args->demosaic, "Bayer: malvar (default) or bilinear");
  cmd->add_flag("--grey", args->grey, "Bayer: grey output (the corner path) instead of colour");
  add_rectify_mode_args(*cmd, args->mode);
  cmd->add_option("--exposure-us", args->exposure_us, "aravis: exposure time");
  cmd->add_option("--gain-db", args->gain_db, "aravis: gain");
  cmd->add_option("--fps", args->fps, "aravis: frame rate");
  cmd->add_flag("--trigger", args->trigger, "aravis: hardware trigger on Line0 (synchronised rig)");
  cmd->add_option("--device", args->device, "osmesa (default) or egl");
  cmd->add_option("--effects", args->effects_dir, "folder holding rectify.fx and bayer.fx");
  cmd->callback([args, &exit_code] { exit_code = run_capture(*args); });
}

}  // namespace fx9_tools
