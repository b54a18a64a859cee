// fx9 stereo and fx9 synthesize. stereo: a dense disparity map of a rectified pair on the GPU
// (effects/stereo.fx), written as a picture a person can read (a colour map with a legend, or grey
// scaled to the search range), optionally as raw floats, and scored against a ground truth when one
// is given.
//   fx9 stereo data/aloeL.jpg data/aloeR.jpg --size 427x370 --disparities 72 -o disparity.png
//   --colormap
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "commands.h"
#include "frame_timing.h"
#include "vision/canvas.h"
#include "vision/stereo_matcher.h"
#include "vision/view_synthesizer.h"

namespace fx9_tools {

namespace {

struct StereoArgs {
  std::string left, right, output, raw, size, gt;
  std::string device = "osmesa";
  std::string effects_dir = bundled_effects_dir();
  int disparities = 64, radius = 4;
  float consistency = 1.0f;
  double gt_scale = 0;  // 0: processed width / GT width (x 255 for 8-bit files)
  bool colormap = false, no_fill = false, time = false;
};

// A perceptually ordered colour map (dark blue -> teal -> green -> yellow, as viridis runs),
// piecewise linear between five anchors.
vision::Colour map_colour(double t) {
  static const double anchors[5][3] = {{0.267, 0.005, 0.329},
                                       {0.230, 0.322, 0.546},
                                       {0.128, 0.567, 0.551},
                                       {0.369, 0.789, 0.383},
                                       {0.993, 0.906, 0.144}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  int i = std::min(3, int(t));
  double f = t - i;
  return {anchors[i][0] + f * (anchors[i + 1][0] - anchors[i][0]),
          anchors[i][1] + f * (anchors[i + 1][1] - anchors[i][1]),
          anchors[i][2] + f * (anchors[i + 1][2] - anchors[i][2])};
}

// The disparity colour-mapped (rejected pixels black) with a legend bar on the right.
rt::Image colour_picture(const rt::Image& d, int disparities) {
  const uint32_t bar = 70;
  rt::Image mapped(d.width, d.height, 3);
  for (uint32_t y = 0; y < d.height; ++y)
    for (uint32_t x = 0; x < d.width; ++x) {
      double v = d.at(x, y, 0);
      vision::Colour c =
          v < 0 ? vision::Colour{0, 0, 0} : map_colour(v / std::max(1, disparities - 1));
      mapped.at(x, y, 0) = float(c.r), mapped.at(x, y, 1) = float(c.g),
                      mapped.at(x, y, 2) = float(c.b);
    }
  vision::Canvas canvas(d.width + bar, std::max<uint32_t>(d.height, 120), {0.1, 0.1, 0.1});
  canvas.paste(mapped, 0, 0);
  const double top = 22, bottom = canvas.height() - 12, x0 = d.width + 8;
  for (double y = top; y <= bottom; y += 1) {
    double t = 1 - (y - top) / (bottom - top);
    canvas.line(x0, y, x0 + 14, y, map_colour(t), 1.2);
  }
  canvas.text(d.width + 4, 14, "px", {1, 1, 1}, 12);
  for (int k = 0; k <= 4; ++k) {
    double t = k / 4.0, y = bottom - t * (bottom - top);
    char label[16];
    std::snprintf(label, sizeof label, "%.0f", t * (disparities - 1));
    canvas.line(x0 + 14, y, x0 + 18, y, {1, 1, 1}, 1);
    canvas.text(x0 + 21, y + 4, label, {1, 1, 1}, 11);
  }
  return canvas.image();
}

// Reads, checks and (with --size) resizes a rectified pair; "" or the error.
std::string load_pair(const StereoArgs& a, rt::Image& left, rt::Image& right, uint32_t& width,
                      uint32_t& height) {
  std::string e = rt::read_image(a.left, left);
  if (e.empty()) e = rt::read_image(a.right, right);
  if (!e.empty()) return e;
  if (left.width != right.width || left.height != right.height)
    return a.left + " is " + std::to_string(left.width) + "x" + std::to_string(left.height) + ", " +
           a.right + " " + std::to_string(right.width) + "x" + std::to_string(right.height) +
           ": a rectified pair has one size";
  width = left.width, height = left.height;
  if (!a.size.empty() && !parse_size(a.size, width, height, e)) return e;
  if (a.disparities < 1 || uint32_t(a.disparities) >= width)
    return "--disparities must lie in 1.." + std::to_string(width - 1) +
           " (the processed image is " + std::to_string(width) + " pixels wide), got " +
           std::to_string(a.disparities);
  if (a.radius < 0 || a.radius > 16) return "--radius takes 0..16";
  if (width != left.width || height != left.height) {
    left = vision::resize_image(left, width, height);
    right = vision::resize_image(right, width, height);
  }
  return "";
}

int stereo(const StereoArgs& a) {
  rt::DeviceKind kind;
  if (!rt::parse_device_kind(a.device, kind))
    return fail("unknown device '" + a.device + "' (expected osmesa or egl)");
  if (a.output.empty() && a.raw.empty())
    return fail("give -o disparity.png and/or --raw disparity.pfm");
  rt::Image left, right, gt;
  uint32_t width = 0, height = 0;
  std::string e = load_pair(a, left, right, width, height);
  if (!e.empty()) return fail(e);
  if (!a.gt.empty()) {
    e = rt::read_image(a.gt, gt);
    if (!e.empty()) return fail(e);
  }

  auto device = rt::create_device(kind, e);
  if (!device) return fail("cannot create the " + a.device + " device: " + e);
  rt::Renderer renderer(*device);
  auto matcher = vision::StereoMatcher::create(renderer, a.effects_dir, width, height, e);
  if (!matcher) {
    std::cerr << e;
    return 1;
  }
  vision::StereoOptions o;
  o.disparities = a.disparities, o.radius = a.radius, o.consistency = a.consistency,
  o.fill = !a.no_fill;
  rt::Image disparity;
  e = matcher->match(left, right, o, disparity);
  if (!e.empty()) return fail(e);
  std::cerr << "fx9 stereo: " << width << "x" << height << ", disparities 0.." << a.disparities - 1
            << ", window " << 2 * a.radius + 1 << "x" << 2 * a.radius + 1
            << (o.fill ? ", holes filled" : "") << "\n";
  if (!a.gt.empty()) {
    // 8-bit files (Middlebury's PNGs) hold disparities as grey levels, PFM as floats.
    bool floats = a.gt.size() > 4 && a.gt.compare(a.gt.size() - 4, 4, ".pfm") == 0;
    double scale = a.gt_scale > 0 ? a.gt_scale : (floats ? 1.0 : 255.0) * width / gt.width;
    vision::DisparityQuality q = vision::disparity_quality(disparity, gt, scale);
    std::printf(
        "bad pixels (error > 1 px): %.2f %%, (> 2 px): %.2f %%, mean error %.2f px, over %zu "
        "pixels with "
        "ground truth (%s)\n",
        100 * q.bad1, 100 * q.bad2, q.mean_error, q.pixels, a.gt.c_str());
  }
  if (a.time) {
    constexpr int kFrames = 10;
    FrameTiming t;
    e = time_frames(*device, {&matcher->effect()}, kFrames, [&] { return matcher->rerun(); }, t);
    if (!e.empty()) return fail(e);
    std::cerr << "fx9: " << device->description() << "\n";
    for (const auto& [technique, ms] : t.gpu_ms)
      std::cerr << "  " << technique << ": " << ms << " ms per frame (GPU timer queries, all its passes)\n";
    std::cerr << "  matching: " << t.median_ms() << " ms, " << 1000.0 / t.median_ms() << " fps (median wall clock of "
              << kFrames << ", GPU finished; on llvmpipe the timer queries see flushes, the wall clock the work)\n";
  }
  if (!a.raw.empty() && !(e = rt::write_image(a.raw, disparity)).empty()) return fail(e);
  if (!a.output.empty()) {
    rt::Image picture = a.colormap ? colour_picture(disparity, a.disparities) : disparity;
    if (!a.colormap)
      for (float& v : picture.data) v = v < 0 ? 0 : v / float(std::max(1, a.disparities - 1));
    if (!(e = rt::write_image(a.output, picture)).empty()) return fail(e);
  }
  return 0;
}

struct SynthesizeArgs {
  StereoArgs pair;
  float alpha = 0.5f;
  std::string from = "both", reference;
};

int synthesize(const SynthesizeArgs& s) {
  const StereoArgs& a = s.pair;
  rt::DeviceKind kind;
  if (!rt::parse_device_kind(a.device, kind))
    return fail("unknown device '" + a.device + "' (expected osmesa or egl)");
  if (a.output.empty()) return fail("give -o view.png");
  if (!(s.alpha >= 0 && s.alpha <= 1))
    return fail("--alpha takes 0..1 (0 the left camera, 1 the right)");
  if (s.from != "both" && s.from != "left" && s.from != "right")
    return fail("--from takes both, left or right, got '" + s.from + "'");
  rt::Image left, right, reference;
  uint32_t width = 0, height = 0;
  std::string e = load_pair(a, left, right, width, height);
  if (!e.empty()) return fail(e);
  if (!s.reference.empty()) {
    if (!(e = rt::read_image(s.reference, reference)).empty()) return fail(e);
    if (reference.width != width || reference.height != height)
      reference = vision::resize_image(reference, width, height);
  }
  auto device = rt::create_device(kind, e);
  if (!device) return fail("cannot create the " + a.device + " device: " + e);
  rt::Renderer renderer(*device);
  auto matcher = vision::StereoMatcher::create(renderer, a.effects_dir, width, height, e);
  auto synthesizer =
      matcher ? vision::ViewSynthesizer::create(renderer, a.effects_dir, width, height, e)
              : nullptr;
  if (!synthesizer) {
    std::cerr << e;
    return 1;
  }
  vision::StereoOptions o;
  o.disparities = a.disparities, o.radius = a.radius, o.consistency = a.consistency,
  o.right_view = true;
  rt::Image disparity;
  if (!(e = matcher->match(left, right, o, disparity)).empty()) return fail(e);
  vision::SynthesisOptions so;
  so.alpha = s.alpha, so.use_left = s.from != "right", so.use_right = s.from != "left";
  if (!(e = synthesizer->render(*matcher, a.disparities, so)).empty()) return fail(e);
  rt::Image view = synthesizer->read_back();
  std::cerr << "fx9 synthesize: " << width << "x" << height << ", view at alpha " << s.alpha
            << " from " << (s.from == "both" ? "both cameras" : s.from + " camera") << "\n";
  if (!s.reference.empty())
    std::printf(
        "PSNR against %s: %.2f dB (the %u columns either side a camera cannot see left out)\n",
        s.reference.c_str(), vision::psnr(view, reference, uint32_t(a.disparities)),
        unsigned(a.disparities));
  if (a.time) {
    constexpr int kFrames = 10;
    FrameTiming t;
    e = time_frames(*device, {&matcher->effect(), &synthesizer->effect()}, kFrames, [&] {
      std::string err = matcher->rerun();
      return err.empty() ? synthesizer->render(*matcher, a.disparities, so) : err;
    }, t);
    if (!e.empty()) return fail(e);
    std::cerr << "fx9: " << device->description() << "\n  matching + synthesis: " << t.median_ms() << " ms, "
              << 1000.0 / t.median_ms() << " fps (median wall clock of " << kFrames << ", GPU finished)\n";
  }
  if (!(e = rt::write_image(a.output, view)).empty()) return fail(e);
  return 0;
}

void add_pair_options(CLI::App* cmd, StereoArgs& a) {
  cmd->add_option("left", a.left, "left image (rectified)")->required();
  cmd->add_option("right", a.right, "right image (rectified)")->required();
  cmd->add_option("--disparities", a.disparities, "search 0..N-1 pixels (default 64)");
  cmd->add_option("--radius", a.radius, "box window radius, 0..16 (default 4: 9x9)");
  cmd->add_option("--consistency", a.consistency,
                  "left-right check tolerance in pixels (default 1)");
  cmd->add_option("--size", a.size,
                  "process at WxH (area-averaged; disparities are in its pixels)");
  cmd->add_flag("--time", a.time, "print GPU times and the frame rate");
  cmd->add_option("--device", a.device, "osmesa (default) or egl");
  cmd->add_option("--effects", a.effects_dir, "folder holding stereo.fx and synthesis.fx");
}

}  // namespace

void register_synthesize(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SynthesizeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "synthesize", "a view between the two cameras of a rectified pair, on the GPU");
  add_pair_options(cmd, args->pair);
  cmd->add_option("-o,--output", args->pair.output, "the synthesized view (.png)");
  cmd->add_option("--alpha", args->alpha,
                  "the view's position: 0 the left camera, 1 the right (default 0.5)");
  cmd->add_option("--from", args->from,
                  "both (default), left or right: which cameras the view is made from");
  cmd->add_option("--reference", args->reference,
                  "an image of the same view (e.g. the right image at --alpha 1 "
                  "--from left): print the PSNR");
  cmd->callback([args, &exit_code] { exit_code = synthesize(*args); });
}

void register_stereo(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<StereoArgs>();
  CLI::App* cmd =
      app.add_subcommand("stereo", "dense disparity of a rectified stereo pair on the GPU");
  add_pair_options(cmd, *args);
  cmd->add_option("-o,--output", args->output,
                  "disparity picture (.png): grey over the search range, or --colormap");
  cmd->add_flag("--colormap", args->colormap,
                "a colour map with a legend in pixels (rejected pixels black)");
  cmd->add_option("--raw", args->raw, "the disparities as floats in pixels (.pfm)");
  cmd->add_flag("--no-fill", args->no_fill,
                "leave pixels that fail the left-right check out (black, -1 raw)");
  cmd->add_option("--gt", args->gt,
                  "ground-truth disparity image (Middlebury: 8-bit, 0 unknown): print bad pixels");
  cmd->add_option(
      "--gt-scale", args->gt_scale,
      "processed-image disparity per GT unit (default width / GT width, x 255 for 8-bit files)");
  cmd->callback([args, &exit_code] { exit_code = stereo(*args); });
}

}  // namespace fx9_tools
