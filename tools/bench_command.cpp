// fx9 bench: the thesis's measurement on this machine. Stand-alone preprocessing (distortion
// correction + rectification of both images, three ways), the full free-viewpoint pipeline
// (stereo matching + view synthesis) with and without it, and the frame-rate drop, beside the
// thesis's figures; with the llvmpipe copy floor as the yardstick of what any pass costs, and
// the fused pass written by hand in GL (fx9's runtime overhead) and OpenCV's CPU remap (where
// built with OpenCV) as ratios.
//   fx9 bench [--size 450x375] [--runs 20] [--json bench.json] [--plot bench.png]
//             [--compare old.json] [--device osmesa|egl]
// Every figure is a wall-clock time with the GPU finished (glFinish), min / median / max over
// --runs after --warmup; per-technique GPU times come from timer queries (on llvmpipe those
// see flushes, not rasterisation, so the wall clock is the figure to quote).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "bench_plot.h"
#include "commands.h"
#include "fx9/atomic_file.h"
#include "vision/chessboard_calibration.h"
#include "vision/copy_floor.h"
#include "vision/gl_rectifier.h"
#ifdef FX9_HAVE_OPENCV
#include "vision/opencv_rectifier.h"
#endif
#include "vision/stereo_matcher.h"
#include "vision/stereo_rectifier.h"
#include "vision/view_synthesizer.h"

namespace fx9_tools {

namespace {

using Clock = std::chrono::steady_clock;

struct BenchArgs {
  std::string size = "450x375", json, compare, calibration, plot;
  std::string device = "osmesa";
  std::string effects_dir = bundled_effects_dir();
  int runs = 20, warmup = 3, disparities = 64;
};

// The thesis's figures (GeForce 7900 GTX, 450x375): distortion correction + rectification
// stand-alone, the whole application, and the drop the preprocessing cost it.
constexpr double kThesisStandaloneFps = 3691, kThesisPipelineFps = 43.9, kThesisDropPercent = 1.32;

struct Figure {
  std::string name, what;
  double min = 0, median = 0, max = 0;  // ms
};

class Bench {
 public:
  Bench(rt::Device& device, int runs, int warmup) : device_(device), runs_(runs), warmup_(warmup) {}
  // Times `frame` (which returns "" or an error); the figure is appended.
  std::string measure(const std::string& name, const std::string& what,
                      const std::function<std::string()>& frame) {
    return measure_interleaved({{name, what, frame}});
  }
  struct Job {
    std::string name, what;
    std::function<std::string()> frame;
  };
  // The jobs in turn, run after run, so that drift in the machine (clock, other load) falls on
  // all of them alike: what comparing two close figures needs. A figure per job.
  std::string measure_interleaved(const std::vector<Job>& jobs) {
    std::vector<std::vector<double>> ms(jobs.size());
    for (int i = 0; i < warmup_ + runs_; ++i)
      for (size_t j = 0; j < jobs.size(); ++j) {
        auto t0 = Clock::now();
        std::string e = jobs[j].frame();
        if (!e.empty()) return jobs[j].name + ": " + e;
        device_.gl().Finish();
        if (i >= warmup_)
          ms[j].push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
    for (size_t j = 0; j < jobs.size(); ++j) {
      std::sort(ms[j].begin(), ms[j].end());
      figures_.push_back(
          {jobs[j].name, jobs[j].what, ms[j].front(), ms[j][ms[j].size() / 2], ms[j].back()});
      std::cerr << "bench: " << jobs[j].name << ": " << ms[j][ms[j].size() / 2] << " ms\n";
    }
    return "";
  }
  const Figure& last() const { return figures_.back(); }
  // The median of the figure named `name` (0 when there is none).
  double median(const std::string& name) const {
    for (const Figure& f : figures_)
      if (f.name == name) return f.median;
    return 0;
  }
  const std::vector<Figure>& figures() const { return figures_; }

 private:
  rt::Device& device_;
  int runs_, warmup_;
  std::vector<Figure> figures_;
};

// How far two 8-bit renders of the same picture lie apart, in grey levels over every channel.
struct LevelDifference {
  double sum = 0, max = 0;
  size_t count = 0;
  void add(const rt::Image& a, const rt::Image& b) {
    for (size_t i = 0; i < std::min(a.data.size(), b.data.size()); ++i) {
      double d = std::abs(double(a.data[i]) - double(b.data[i])) * 255.0;
      sum += d, max = std::max(max, d), ++count;
    }
  }
  double mean() const { return count ? sum / double(count) : 0; }
};

const char* const kHandWrittenGl = "preprocessing, fused, hand-written GL";
const char* const kOpenCv = "preprocessing, OpenCV remap on the CPU";

double fps(double ms) {
  return ms > 0 ? 1000.0 / ms : 0;
}

int bench(const BenchArgs& a) {
  rt::DeviceKind kind;
  if (!rt::parse_device_kind(a.device, kind))
    return fail("unknown device '" + a.device + "' (expected osmesa or egl)");
  uint32_t width, height;
  std::string e;
  if (!parse_size(a.size, width, height, e)) return fail(e);
  if (a.runs < 1 || a.warmup < 0) return fail("--runs takes 1 or more, --warmup 0 or more");
  if (a.disparities < 1 || uint32_t(a.disparities) >= width)
    return fail("--disparities must lie in 1.." + std::to_string(width - 1));
  if (!a.plot.empty() && !(e = gnuplot_missing()).empty()) return fail(e);
  nlohmann::json old;
  if (!a.compare.empty()) {
    std::ifstream in(a.compare);
    old = nlohmann::json::parse(in, nullptr, false);
    if (!in || old.is_discarded() || !old.contains("figures"))
      return fail(a.compare + ": not an fx9 bench JSON file");
  }

  // The bundled chessboard pair 01 and its calibration, resampled to the bench size.
  hostmath::StereoCalibrationFile calibration;
  if (!a.calibration.empty()) {
    auto c = hostmath::read_stereo_calibration(a.calibration);
    if (!c) return fail(c.error());
    calibration = *c;
  } else {
    std::cerr << "bench: calibrating the bundled chessboard pairs (--calib FILE skips this)\n";
    auto c = vision::calibrate_bundled_pairs(FX9_DATA_DIR);
    if (!c) return fail(c.error());
    calibration = *c;
  }
  calibration.stereo = hostmath::scale_calibration(calibration.stereo, {int(width), int(height)});
  auto rect = hostmath::rectify_calibrated(calibration.stereo);
  if (!rect) return fail(rect.error());
  calibration.rectification = *rect;
  rt::Image raw[2];
  for (int k = 0; k < 2; ++k) {
    e = rt::read_image(std::string(FX9_DATA_DIR) + (k ? "/right01.jpg" : "/left01.jpg"), raw[k]);
    if (!e.empty()) return fail(e);
    raw[k] = vision::resize_image(raw[k].with_channels(3), width, height);
  }

  auto device = rt::create_device(kind, e);
  if (!device) return fail("cannot create the " + a.device + " device: " + e);
  rt::Renderer renderer(*device);
  Bench b(*device, a.runs, a.warmup);
  std::map<std::string, double> gpu_ms;
  auto take_gpu = [&](rt::Effect& fx, int frames) {
    for (const rt::PassTiming& t : fx.take_timings())
      gpu_ms[t.technique] += t.milliseconds / frames;
  };

  // The copy floor: both images through one point-sampled pass each.
  auto copy = vision::CopyFloor::create(renderer, width, height, e);
  if (!copy) return fail(e);
  for (int k = 0; k < 2; ++k)
    if (!(e = copy->upload(k, raw[k])).empty()) return fail(e);
  e = b.measure("copy floor", "a point-sampled copy of both images (the least a pass costs)",
                [&] { return copy->render(); });
  if (!e.empty()) return fail(e);
  const double floor_ms = b.last().median;

  // Stand-alone preprocessing of both images, textures resident: fx9's three ways, the fused one
  // written by hand in GL, and OpenCV's remap on the CPU; in turn, run after run.
  std::unique_ptr<vision::StereoRectifier> rectifiers[3];
  std::vector<Bench::Job> jobs;
  for (vision::RectifyMode mode :
       {vision::RectifyMode::Fused, vision::RectifyMode::TwoPass, vision::RectifyMode::Map}) {
    auto& r = rectifiers[int(mode)];
    r = vision::StereoRectifier::create(renderer, a.effects_dir, calibration, mode, e);
    if (!r) return fail(e);
    for (int k = 0; k < 2; ++k)
      if (!(e = r->upload(k, raw[k])).empty()) return fail(e);
    r->effect().set_timing(true);
    jobs.push_back({std::string("preprocessing, ") + vision::rectify_mode_name(mode),
                    "distortion correction + rectification of both images, textures resident",
                    [&r] {
                      std::string err = r->render(0);
                      return err.empty() ? r->render(1) : err;
                    }});
  }
  auto by_hand = vision::GlRectifier::create(*device, calibration, e);
  if (!by_hand) return fail(e);
  for (int k = 0; k < 2; ++k) by_hand->upload(k, raw[k]);
  jobs.push_back({kHandWrittenGl, "the fused pass written directly in GL 4.5, textures resident",
                  [&] {
                    std::string err = by_hand->render(0);
                    if (err.empty()) err = by_hand->render(1);
                    renderer.invalidate_gl_state();  // the hand-written pass changed GL state
                    return err;
                  }});
#ifdef FX9_HAVE_OPENCV
  vision::OpenCvRectifier opencv(calibration);
  for (int k = 0; k < 2; ++k) opencv.set_image(k, raw[k]);
  jobs.push_back({kOpenCv,
                  "cv::remap of both images on the CPU (" + vision::OpenCvRectifier::description() +
                      "), maps made once",
                  [&] {
                    opencv.rectify(0);
                    opencv.rectify(1);
                    return std::string();
                  }});
#endif
  if (!(e = b.measure_interleaved(jobs)).empty()) return fail(e);
  for (auto& r : rectifiers) {
    take_gpu(r->effect(), a.runs + a.warmup);
    r->effect().set_timing(false);
  }
  std::unique_ptr<vision::StereoRectifier>& fused = rectifiers[int(vision::RectifyMode::Fused)];
  const double standalone_ms = b.median("preprocessing, fused");
  // The paths agree (what makes their times comparable): largest difference from fx9's fused
  // output in grey levels; OpenCV's fixed-point maps round positions to 1/32 pixel.
  std::map<std::string, LevelDifference> agreement;
  for (int k = 0; k < 2; ++k) {
    if (!(e = fused->render(k)).empty()) return fail(e);
    rt::Image ours = fused->read_back(k);
    if (!(e = by_hand->render(k)).empty()) return fail(e);
    renderer.invalidate_gl_state();
    agreement[kHandWrittenGl].add(ours, by_hand->read_back(k));
#ifdef FX9_HAVE_OPENCV
    opencv.rectify(k);
    agreement[kOpenCv].add(ours, opencv.result(k));
#endif
  }
  e = b.measure("preprocessing, fused, with upload + readback",
                "both images uploaded, rectified and read back", [&] {
                  for (int k = 0; k < 2; ++k) {
                    std::string err = fused->upload(k, raw[k]);
                    if (err.empty()) err = fused->render(k);
                    if (!err.empty()) return err;
                    fused->read_back(k);
                  }
                  return std::string();
                });
  if (!e.empty()) return fail(e);

  // The full pipeline on the rectified pair: matching + synthesis, then with the
  // preprocessing in front (the raw pair rectified on the GPU each frame).
  for (int k = 0; k < 2; ++k)
    if (!(e = fused->render(k)).empty()) return fail(e);
  rt::Image rectified[2] = {fused->read_back(0), fused->read_back(1)};
  auto matcher = vision::StereoMatcher::create(renderer, a.effects_dir, width, height, e);
  auto synthesizer =
      matcher ? vision::ViewSynthesizer::create(renderer, a.effects_dir, width, height, e)
              : nullptr;
  if (!synthesizer) return fail(e);
  vision::StereoOptions so;
  so.disparities = a.disparities, so.right_view = true;
  rt::Image disparity;
  if (!(e = matcher->match(rectified[0], rectified[1], so, disparity)).empty()) return fail(e);
  vision::SynthesisOptions vo;
  matcher->effect().set_timing(true);
  synthesizer->effect().set_timing(true);
  // With and without in turn: the preprocessing is a percent or so of the frame, well inside
  // the run-to-run spread of a measurement made alone.
  e = b.measure_interleaved(
      {{"pipeline without preprocessing",
        "stereo matching + view synthesis at alpha 0.5 of the rectified pair",
        [&] {
          std::string err = matcher->rerun();
          return err.empty() ? synthesizer->render(*matcher, a.disparities, vo) : err;
        }},
       {"pipeline with preprocessing",
        "the raw pair rectified (fused) on the GPU, then matching + synthesis", [&] {
          std::string err = fused->render(0);
          if (err.empty()) err = fused->render(1);
          if (err.empty()) err = matcher->match_resident(fused->target(0), fused->target(1), so);
          return err.empty() ? synthesizer->render(*matcher, a.disparities, vo) : err;
        }}});
  if (!e.empty()) return fail(e);
  // Timer queries of both runs, halved: one frame of each.
  for (rt::Effect* fx : {&matcher->effect(), &synthesizer->effect()})
    for (const rt::PassTiming& t : fx->take_timings())
      gpu_ms[t.technique] += t.milliseconds / (2 * (a.runs + a.warmup));
  fused->effect().take_timings();
  const double without_ms = b.median("pipeline without preprocessing"),
               with_ms = b.median("pipeline with preprocessing");
  const double drop = 100.0 * (fps(without_ms) - fps(with_ms)) / fps(without_ms);

  // The table.
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::string thread_text = threads
                                ? std::string(threads) + " (LP_NUM_THREADS)"
                                : std::to_string(std::thread::hardware_concurrency()) + " (cores)";
  std::printf(
      "fx9 bench: %s\n  %ux%u stereo pair (data/left01 + right01 resampled), %d disparities, %d "
      "runs after %d "
      "warm-up, rasteriser threads %s\n\n",
      device->description().c_str(), width, height, a.disparities, a.runs, a.warmup,
      thread_text.c_str());
  std::printf("%-46s %9s %9s %9s %10s %9s\n", "", "min ms", "median", "max ms", "fps", "x floor");
  for (const Figure& f : b.figures())
    std::printf("%-46s %9.3f %9.3f %9.3f %10.1f %9.2f\n", f.name.c_str(), f.min, f.median, f.max,
                fps(f.median), f.median / floor_ms);
  std::printf("\n%-46s %12s %12s\n", "", "this machine", "thesis");
  std::printf("%-46s %12.1f %12.1f\n", "preprocessing stand-alone, fps", fps(standalone_ms),
              kThesisStandaloneFps);
  std::printf("%-46s %12.1f %12.1f\n", "full pipeline with preprocessing, fps", fps(with_ms),
              kThesisPipelineFps);
  std::printf("%-46s %11.2f%% %11.2f%%\n", "frame-rate drop from the preprocessing", drop,
              kThesisDropPercent);
  std::printf("%-46s %11.2f%%\n", "  expected from the parts (stand-alone / pipeline)",
              100.0 * standalone_ms / with_ms);
  const Figure& w = b.last();
  const double spread = 100.0 * (w.max - w.min) / (2 * w.median);
  if (spread > std::abs(drop))
    std::printf(
        "  (the pipeline's runs spread +-%.0f %%, more than the drop: the measured drop is within "
        "the noise\n"
        "   here; the parts' ratio is the figure to quote, or raise --runs)\n",
        spread);
  std::printf(
      "(thesis: GeForce 7900 GTX, 450x375; its pipeline was aLive's matching + synthesis)\n");

  // The same preprocessing done other ways, as ratios of the fused effect's median.
  std::printf("\n%-46s %12s %22s\n", "against fx9's fused effect", "fx9 / this",
              "output vs fx9 (levels)");
  nlohmann::json ratios;
  for (const char* other : {kHandWrittenGl, kOpenCv}) {
    double ms = b.median(other);
    if (ms <= 0) {
      std::printf("%-46s %12s\n", other, "not built (no OpenCV)");
      continue;
    }
    const LevelDifference& d = agreement[other];
    std::printf("%-46s %11.2fx %10.2f mean %4.0f max\n", other, standalone_ms / ms, d.mean(), d.max);
    ratios[other] = {{"fx9_fused_over_this", standalone_ms / ms},
                     {"mean_levels_apart", d.mean()},
                     {"max_levels_apart", d.max}};
  }
  std::printf(
      "  (hand-written GL: fx9's runtime overhead per pass is the ratio above 1; OpenCV: the\n"
      "   CPU's own remap, no upload or readback, for what the GPU path competes with)\n");
  std::printf(
      "\nGPU time per technique (timer queries, mean per frame; llvmpipe: flushes, not the "
      "work):\n");
  for (const auto& [technique, ms] : gpu_ms)
    std::printf("  %-40s %8.3f ms\n", technique.c_str(), ms);

  nlohmann::json out;
  out["fx9_bench"] = 1;
  out["device"] = device->description();
  out["threads"] = thread_text;
  out["size"] = {width, height};
  out["disparities"] = a.disparities;
  out["runs"] = a.runs;
  for (const Figure& f : b.figures())
    out["figures"].push_back({{"name", f.name},
                              {"what", f.what},
                              {"min_ms", f.min},
                              {"median_ms", f.median},
                              {"max_ms", f.max},
                              {"fps", fps(f.median)}});
  out["gpu_ms"] = gpu_ms;
  out["against_fused"] = ratios;
  out["pipeline"] = {
      {"fps_without_preprocessing", fps(without_ms)},
      {"fps_with_preprocessing", fps(with_ms)},
      {"drop_percent", drop},
      {"expected_drop_percent", 100.0 * standalone_ms / with_ms},
      {"spread_percent", 100.0 * (b.last().max - b.last().min) / (2 * b.last().median)}};
  out["thesis"] = {{"standalone_fps", kThesisStandaloneFps},
                   {"pipeline_fps", kThesisPipelineFps},
                   {"drop_percent", kThesisDropPercent}};
  if (!old.is_null()) {
    std::printf("\nagainst %s (median ms, old -> new):\n", a.compare.c_str());
    for (const Figure& f : b.figures())
      for (const auto& o : old["figures"])
        if (o.value("name", "") == f.name && o.contains("median_ms")) {
          double before = o["median_ms"].get<double>();
          std::printf("  %-46s %9.3f -> %9.3f  (%+.1f %%)\n", f.name.c_str(), before, f.median,
                      before > 0 ? 100.0 * (f.median - before) / before : 0.0);
        }
  }
  if (!a.json.empty() && !fx9::write_file_atomically(a.json, out.dump(2) + "\n"))
    return fail("cannot write " + a.json);
  if (!a.plot.empty()) {
    std::vector<PlotBar> bars;
    for (const Figure& f : b.figures()) {
      unsigned rgb = f.name == "copy floor"                           ? 0x999999
                     : f.name == kHandWrittenGl || f.name == kOpenCv ? 0xdd8833
                     : f.name.rfind("pipeline", 0) == 0               ? 0x44aa77
                                                                     : 0x4477aa;
      bars.push_back({f.name, f.min, f.median, f.max, rgb});
    }
    char title[512];
    std::snprintf(title, sizeof title, "fx9 bench, %ux%u, %d disparities\n%s, rasteriser threads %s", width,
                  height, a.disparities, device->description().c_str(), thread_text.c_str());
    if (!(e = plot_bench(bars, title, a.plot)).empty()) return fail(e);
    std::cerr << "bench: chart written to " << a.plot << "\n";
  }
  return 0;
}

}  // namespace

void register_bench(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench",
                                     "the thesis's measurement: preprocessing stand-alone and in "
                                     "front of stereo matching + view synthesis");
  cmd->add_option("--size", args->size, "the stereo pair's size (default 450x375, the thesis's)");
  cmd->add_option("--runs", args->runs, "timed runs per figure (default 20)");
  cmd->add_option("--warmup", args->warmup, "untimed runs first (default 3)");
  cmd->add_option("--disparities", args->disparities,
                  "the pipeline's disparity range (default 64)");
  cmd->add_option("--calib", args->calibration,
                  "a stereo calibration (default: calibrate the bundled pairs)");
  cmd->add_option("--json", args->json, "write every figure as JSON");
  cmd->add_option("--plot", args->plot, "draw the figures as a PNG chart (needs gnuplot)");
  cmd->add_option("--compare", args->compare,
                  "an earlier --json file: print the change of each figure");
  cmd->add_option("--device", args->device, "osmesa (default) or egl");
  cmd->add_option("--effects", args->effects_dir, "folder holding the effects");
  cmd->callback([args, &exit_code] { exit_code = bench(*args); });
}

}  // namespace fx9_tools
