// fx9 preprocess: the thesis's stereo preprocessing as one command. A raw stereo pair (or two
// numbered sequences, or two folders) and a calibration in; undistorted + rectified images out,
// and proof.png, the picture that shows the rows line up.
//   fx9 preprocess --calib stereo.xml left.png right.png -o out/
//   fx9 preprocess --calib stereo.xml cam1/%05d.png cam2/%05d.png -o out/ --frames 0:500
//   fx9 preprocess --calib stereo.xml left.mkv right.mkv -o out/ --frames 100:200   (videos)
//   fx9 preprocess    (no arguments: calibrates the bundled chessboard pairs, runs on pair 01)
// Frames are decoded on one thread and written on another while the GPU works on the current
// one; its textures stay resident, so a sequence runs at the slowest of the three.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "capture/frame_image.h"
#include "capture/source.h"
#include "commands.h"
#include "frame_sequence.h"
#include "frame_timing.h"
#include "rectify_mode_args.h"
#include "vision/chessboard_calibration.h"
#include "vision/rectification_proof.h"
#include "vision/stereo_rectifier.h"

namespace fx9_tools {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct PreprocessArgs {
  std::vector<std::string> inputs;  // LEFT RIGHT
  std::string calibration, output, frames;
  std::string device = "osmesa";
  std::string effects_dir = bundled_effects_dir();
  RectifyModeArgs mode;
  bool scale = false, time = false, proof = false, no_proof = false;
  double alpha = -1;  // < 0: the calibration's rectified view (each image centre kept)
};

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string size_text(uint32_t w, uint32_t h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// The bundled chessboard pairs (data/, opencv-doc), calibrated, written to `path`.
std::string calibrate_bundled(const std::string& path, hostmath::StereoCalibrationFile& out) {
  std::cerr << "fx9 preprocess: calibrating the 13 bundled chessboard pairs (" << FX9_DATA_DIR << ")\n";
  auto c = vision::calibrate_bundled_pairs(FX9_DATA_DIR);
  if (!c) return c.error();
  out = *c;
  std::cerr << "fx9 preprocess: reprojection error " << out.stereo.rms << " px; wrote " << path << "\n";
  return hostmath::write_stereo_calibration(path, out.stereo, out.rectification);
}

struct LoadedFrame {
  rt::Image left, right;
  std::string error;
};

// LEFT and RIGHT as videos: `file:PATH`, or a file whose extension names a video container.
bool is_video(const std::string& input) {
  if (input.rfind("file:", 0) == 0) return true;
  static const char* kVideo[] = {".mkv", ".mp4", ".m4v", ".avi", ".mov", ".webm", ".ogv",
                                 ".ogg", ".mpg", ".mpeg", ".ts",  ".y4m", ".flv", ".wmv"};
  std::string ext = fs::path(input).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const char* v : kVideo)
    if (ext == v) return true;
  return false;
}

// Two videos decoded in step through fx9::capture's GStreamer source: frame n of one pairs with
// frame n of the other (frame-accurate, whatever their timestamps). Frames arrive as RGB; a video
// whose first frame is grey (every pixel r = g = b) is read as one channel, as a grey image file is.
class VideoPair {
 public:
  static std::unique_ptr<VideoPair> open(const std::string& left, const std::string& right, std::string& error) {
    auto v = std::unique_ptr<VideoPair>(new VideoPair);
    capture::SourceOptions options;
    options.format = capture::PixelFormat::RGB8;
    for (auto [spec, side] : {std::pair{&left, &v->left_}, std::pair{&right, &v->right_}}) {
      std::string s = spec->rfind("file:", 0) == 0 ? *spec : "file:" + *spec;
      *side = capture::open_source(s, options, error);
      if (!*side) return nullptr;
    }
    v->names_[0] = left;
    v->names_[1] = right;
    return v;
  }
  // The next pair into `out` (or out.error); false at the end of both videos. A video that ends
  // before the other is an error.
  bool next(LoadedFrame& out) {
    capture::Frame f[2];
    capture::ReadStatus st[2];
    std::string e[2];
    st[0] = left_->read(f[0], e[0]);
    st[1] = right_->read(f[1], e[1]);
    for (int k = 0; k < 2; ++k)
      if (st[k] == capture::ReadStatus::Error) {
        out.error = names_[k] + ": " + e[k];
        return true;
      }
    if (st[0] != st[1]) {
      int ended = st[0] == capture::ReadStatus::End ? 0 : 1;
      out.error = names_[ended] + " ends after " + std::to_string(count_) + " frames, " + names_[1 - ended] +
                  " goes on: the two videos must have as many frames";
      return true;
    }
    if (st[0] == capture::ReadStatus::End) return false;
    for (int k = 0; k < 2; ++k) {
      rt::Image img = capture::to_image(f[k]);
      if (count_ == 0) grey_[k] = is_grey(img);
      (k == 0 ? out.left : out.right) = grey_[k] ? img.with_channels(1) : std::move(img);
    }
    ++count_;
    return true;
  }
  size_t count() const { return count_; }  // pairs read so far

 private:
  VideoPair() = default;
  static bool is_grey(const rt::Image& img) {
    if (img.channels < 3) return img.channels == 1;
    for (size_t i = 0; i + 2 < img.data.size(); i += img.channels)
      if (img.data[i] != img.data[i + 1] || img.data[i] != img.data[i + 2]) return false;
    return true;
  }
  std::unique_ptr<capture::FrameSource> left_, right_;
  std::string names_[2];
  bool grey_[2] = {false, false};
  size_t count_ = 0;
};

LoadedFrame load_frame(const StereoFrame& frame, const hostmath::ImageSize& expected, bool scale) {
  LoadedFrame f;
  for (auto [path, image] : {std::pair{&frame.left, &f.left}, std::pair{&frame.right, &f.right}}) {
    f.error = rt::read_image(*path, *image);
    if (!f.error.empty()) return f;
    if (!scale && (int(image->width) != expected.width || int(image->height) != expected.height)) {
      f.error = *path + ": " + size_text(image->width, image->height) +
                ", the calibration is for " +
                size_text(uint32_t(expected.width), uint32_t(expected.height)) +
                " (--scale resamples to its size)";
      return f;
    }
  }
  return f;
}

struct OutputNames {
  std::string left, right, proof;
};

OutputNames output_names(const std::string& folder, const StereoFrame& frame, bool sequence) {
  fs::path dir(folder);
  if (!sequence)
    return {(dir / "left_rect.png").string(), (dir / "right_rect.png").string(),
            (dir / "proof.png").string()};
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_%06ld.png", frame.number);
  return {(dir / ("left_rect" + std::string(suffix))).string(),
          (dir / ("right_rect" + std::string(suffix))).string(),
          (dir / ("proof" + std::string(suffix))).string()};
}

// "[=====>     ] 12/100 frames  23.4 fps  ETA 0:04" on a terminal, nothing otherwise.
class Progress {
 public:
  explicit Progress(size_t total)
      : total_(total), on_(isatty(STDERR_FILENO) && total > 1), t0_(Clock::now()) {}
  void update(size_t done) {
    if (!on_) return;
    double s = ms_since(t0_) / 1000.0, fps = s > 0 ? double(done) / s : 0;
    long eta = fps > 0 ? long(double(total_ - done) / fps + 0.5) : 0;
    int filled = int(30.0 * double(done) / double(total_));
    std::string bar(size_t(filled), '=');
    if (filled < 30) bar += '>' + std::string(size_t(29 - filled), ' ');
    std::fprintf(stderr, "\r[%s] %zu/%zu frames  %.1f fps  ETA %ld:%02ld ", bar.c_str(), done,
                 total_, fps, eta / 60, eta % 60);
    if (done == total_) std::fprintf(stderr, "\n");
  }

 private:
  size_t total_;
  bool on_;
  Clock::time_point t0_;
};

// Writes one frame's pictures; the proof's row check is printed for a single pair.
std::string write_frame(const OutputNames& names, const rt::Image& left, const rt::Image& right,
                        bool proof, bool print_rows) {
  std::string e = rt::write_image(names.left, left);
  if (e.empty()) e = rt::write_image(names.right, right);
  if (!e.empty() || !proof) return e;
  vision::RowCheck rows = vision::check_rows(left, right);
  if (print_rows)
    std::printf(
        "rows: %zu features matched between the rectified images, vertical disparity median %.3f "
        "px, "
        "mean %.3f px, max %.3f px\n",
        rows.matches.size(), rows.median_dy, rows.mean_dy, rows.max_dy);
  return rt::write_image(names.proof, vision::rectification_proof(left, right, rows));
}

// Per-pass GPU times and the stereo pairs per second with both images resident.
std::string print_timing(rt::Device& device, vision::StereoRectifier& rectifier,
                         vision::RectifyMode mode) {
  constexpr int kFrames = 20;
  FrameTiming t;
  std::string e = time_frames(device, {&rectifier.effect()}, kFrames, [&] {
    std::string err = rectifier.render(0);
    return err.empty() ? rectifier.render(1) : err;
  }, t);
  if (!e.empty()) return e;
  std::cerr << "fx9: " << device.description() << "\n";
  for (const auto& [technique, ms] : t.gpu_ms)
    std::cerr << "  " << technique << ": " << ms / 2 << " ms per image (GPU timer query, mean)\n";
  std::cerr << "  " << vision::rectify_mode_name(mode) << ", both images: " << t.median_ms()
            << " ms, " << 1000.0 / t.median_ms() << " stereo pairs/s (median wall clock of "
            << kFrames << ", textures resident, GPU finished, "
            << size_text(rectifier.width(), rectifier.height())
            << "; on llvmpipe the timer queries see flushes, the wall clock the work)\n";
  return "";
}

int preprocess(PreprocessArgs a) {
  vision::RectifyMode mode;
  if (std::string e = rectify_mode(a.mode, mode); !e.empty()) return fail(e);
  rt::DeviceKind kind;
  if (!rt::parse_device_kind(a.device, kind))
    return fail("unknown device '" + a.device + "' (expected osmesa or egl)");
  if (a.proof && a.no_proof) return fail("--proof and --no-proof exclude each other");
  if (a.alpha != -1 && !(a.alpha >= 0 && a.alpha <= 1)) return fail("--alpha takes 0..1");

  hostmath::StereoCalibrationFile calibration;
  if (a.inputs.empty()) {
    if (!a.calibration.empty()) return fail("--calib needs LEFT RIGHT images");
    if (a.output.empty()) a.output = "out/preprocess";
    std::error_code ec;
    fs::create_directories(a.output, ec);
    if (ec) return fail(a.output + ": cannot create the folder: " + ec.message());
    std::string e =
        calibrate_bundled((fs::path(a.output) / "stereo_calibration.xml").string(), calibration);
    if (!e.empty()) return fail(e);
    a.inputs = {std::string(FX9_DATA_DIR) + "/left01.jpg",
                std::string(FX9_DATA_DIR) + "/right01.jpg"};
  } else {
    if (a.inputs.size() != 2)
      return fail("give LEFT RIGHT: two images, two numbered patterns or two folders");
    if (a.calibration.empty())
      return fail("give the stereo calibration: --calib FILE (fx9 calibrate -o writes one)");
    if (a.output.empty()) return fail("give the output folder: -o FOLDER");
    auto c = hostmath::read_stereo_calibration(a.calibration);
    if (!c) return fail(c.error());
    calibration = *c;
  }

  if (a.alpha >= 0) {
    const auto& s = calibration.stereo;
    auto fitted = hostmath::fit_rectified_view(calibration.rectification, s.first.K, s.first.distortion,
                                               s.second.K, s.second.distortion, s.first.size, a.alpha);
    if (!fitted) return fail("--alpha: " + fitted.error());
    calibration.rectification = *fitted;
  }

  FrameList list;
  FrameRange range;
  std::string e;
  if (!a.frames.empty() && !(e = parse_frame_range(a.frames, range)).empty()) return fail(e);
  std::unique_ptr<VideoPair> videos;
  std::vector<StereoFrame> frames;
  LoadedFrame first_video_frame;  // the first pair of the slice, read to check there is one
  if (is_video(a.inputs[0]) || is_video(a.inputs[1])) {
    if (!is_video(a.inputs[0]) || !is_video(a.inputs[1]))
      return fail("give two videos or two image inputs, not one of each");
    videos = VideoPair::open(a.inputs[0], a.inputs[1], e);
    if (!videos) return fail(e);
    // --frames START: decode and pass over the first START pairs.
    bool more = true;
    while (more && videos->count() <= range.start) {
      first_video_frame = LoadedFrame();
      more = videos->next(first_video_frame);
      if (!first_video_frame.error.empty()) return fail(first_video_frame.error);
    }
    if (!more)
      return fail(a.frames.empty() ? std::string("the videos have no frames")
                                   : "--frames " + a.frames + " selects none of the videos' " +
                                         std::to_string(videos->count()) + " frames");
    list.sequence = true;
  } else {
    e = list_stereo_frames(a.inputs[0], a.inputs[1], list);
    if (!e.empty()) return fail(e);
    if (range.start >= list.frames.size())
      return fail("--frames " + a.frames + " selects none of the " + std::to_string(list.frames.size()) + " frames");
    frames.assign(list.frames.begin() + long(range.start),
                  list.frames.begin() + long(std::min(range.end, list.frames.size())));
  }
  bool proof = list.sequence ? a.proof : !a.no_proof;
  std::error_code ec;
  fs::create_directories(a.output, ec);
  if (ec || !fs::is_directory(a.output))
    return fail(a.output + ": cannot create the output folder");

  std::string error;
  auto device = rt::create_device(kind, error);
  if (!device) return fail("cannot create the " + a.device + " device: " + error);
  rt::Renderer renderer(*device);
  auto rectifier =
      vision::StereoRectifier::create(renderer, a.effects_dir, calibration, mode, error);
  if (!rectifier) {
    std::cerr << error;
    return 1;
  }

  const hostmath::ImageSize expected = calibration.stereo.first.size;
  // Pair i of the run (images: from the list; videos: the next pair, in order), checked against
  // the calibration's size; nullopt past the last.
  const size_t wanted = videos ? range.end - range.start : frames.size();
  bool first_read = true;
  auto load = [&](size_t i) -> std::optional<LoadedFrame> {
    if (i >= wanted) return std::nullopt;
    if (!videos) return load_frame(frames[i], expected, a.scale);
    LoadedFrame f;
    if (first_read) {
      first_read = false;
      f = std::move(first_video_frame);
    } else if (!videos->next(f)) {
      return std::nullopt;
    }
    if (!f.error.empty() || a.scale) return f;
    for (int k = 0; k < 2; ++k) {
      const rt::Image& img = k == 0 ? f.left : f.right;
      if (int(img.width) != expected.width || int(img.height) != expected.height) {
        f.error = a.inputs[size_t(k)] + ": frames of " + size_text(img.width, img.height) + ", the calibration is for " +
                  size_text(uint32_t(expected.width), uint32_t(expected.height)) + " (--scale resamples to its size)";
        break;
      }
    }
    return f;
  };
  auto frame_at = [&](size_t i) {
    return videos ? StereoFrame{a.inputs[0], a.inputs[1], long(range.start + i)} : frames[i];
  };
  Progress progress(videos ? 0 : frames.size());
  auto t0 = Clock::now();
  std::future<std::optional<LoadedFrame>> next = std::async(std::launch::async, load, size_t(0));
  std::future<std::string> writing;
  // Outstanding reads and writes finish before an error returns (no thread outlives the run,
  // every file written is whole).
  auto stop = [&](const std::string& why) {
    if (next.valid()) next.wait();
    std::string w = writing.valid() ? writing.get() : "";
    return fail(why.empty() ? w : why);
  };
  size_t done = 0;
  for (size_t i = 0;; ++i) {
    std::optional<LoadedFrame> loaded = next.get();
    if (!loaded) break;
    LoadedFrame& f = *loaded;
    if (!f.error.empty()) return stop(f.error);
    next = std::async(std::launch::async, load, i + 1);
    rt::Image out[2];
    for (int k = 0; k < 2; ++k) {
      e = rectifier->upload(k, k == 0 ? f.left : f.right);
      if (e.empty()) e = rectifier->render(k);
      if (!e.empty()) return stop(frame_at(i).left + ": " + e);
      // Grey cameras give grey files (a third of the bytes to compress and write).
      out[k] = rectifier->read_back(k).with_channels((k == 0 ? f.left : f.right).channels == 1 ? 1 : 3);
    }
    if (writing.valid() && !(e = writing.get()).empty()) return stop(e);
    writing = std::async(std::launch::async, write_frame,
                         output_names(a.output, frame_at(i), list.sequence), std::move(out[0]),
                         std::move(out[1]), proof, !list.sequence);
    progress.update(++done);
  }
  if (writing.valid() && !(e = writing.get()).empty()) return stop(e);
  double total_ms = ms_since(t0);
  std::cerr << "fx9 preprocess: " << done << (done == 1 ? " stereo pair" : " stereo pairs") << " ("
            << vision::rectify_mode_name(mode) << ", "
            << size_text(rectifier->width(), rectifier->height()) << ") -> " << a.output << "/";
  if (!list.sequence) std::cerr << " left_rect.png right_rect.png" << (proof ? " proof.png" : "");
  std::cerr << "\n";
  if (a.time) {
    if (done > 1)
      std::cerr << "  whole run: " << double(done) * 1000.0 / total_ms
                << " stereo pairs/s with decoding, upload, readback and PNG writing\n";
    e = print_timing(*device, *rectifier, mode);
    if (!e.empty()) return fail(e);
  }
  return 0;
}

}  // namespace

void register_preprocess(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PreprocessArgs>();
  CLI::App* cmd = app.add_subcommand("preprocess",
                                     "undistort + rectify a stereo pair or two sequences on the "
                                     "GPU, with a picture that proves it");
  cmd->add_option("images", args->inputs,
                  "LEFT RIGHT: two images, two numbered patterns (left_%04d.png), two folders or two "
                  "videos (file:PATH or .mkv, .mp4, ...; frame n pairs with frame n); "
                  "none: the bundled "
                  "sample pair, calibrated from the bundled chessboard pairs");
  cmd->add_option("--calib", args->calibration,
                  "stereo calibration (OpenCV XML as fx9 calibrate writes)");
  cmd->add_option("-o,--output", args->output,
                  "output folder (default with no images: out/preprocess)");
  cmd->add_option("--frames", args->frames, "START:END of a sequence (positions, END excluded)");
  add_rectify_mode_args(*cmd, args->mode);
  cmd->add_option("--alpha", args->alpha,
                  "0..1 as OpenCV's stereoRectify: 0 only valid pixels in view, 1 every raw pixel kept "
                  "(default: each image centre kept at the calibration's focal length)");
  cmd->add_flag("--scale", args->scale,
                "accept images of another size than the calibration's, resampled");
  cmd->add_flag("--proof", args->proof, "sequences: write proof_NNNNNN.png for every frame");
  cmd->add_flag("--no-proof", args->no_proof, "a pair: skip proof.png");
  cmd->add_flag("--time", args->time, "print per-pass GPU times and stereo pairs per second");
  cmd->add_option("--device", args->device, "osmesa (default) or egl");
  cmd->add_option("--effects", args->effects_dir, "folder holding rectify.fx");
  cmd->callback([args, &exit_code] { exit_code = preprocess(*args); });
}

}  // namespace fx9_tools
