// fx9 corners: the thesis's GPU Harris detector (effects/harris_pipeline.fx) on one image, with
// the corner list and a picture of them.
//   fx9 corners data/aloeL.jpg --size 450x375 -o corners.txt --overlay corners.png
// grey -> Prewitt products -> Gaussian H -> Gaussian V -> cornerness -> non-maximal suppression
// run on the GPU; the corners are read back with their response, optionally refined to
// sub-pixel positions by a quadratic fit of the response, and drawn as circles over the image.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "commands.h"
#include "frame_timing.h"
#include "fx9/atomic_file.h"
#include "runtime/chain.h"
#include "runtime/effect.h"
#include "runtime/image.h"
#include "vision/canvas.h"
#include "vision/harris_detector.h"

namespace fx9_tools {

namespace {

struct CornersArgs {
  std::string image;
  std::string size;
  std::string output;
  std::string overlay;
  std::string effects_dir = bundled_effects_dir();
  std::string nms = "circle";
  std::string gaussian = "exact";
  std::string device = "osmesa";
  float k = 0.04f;
  float threshold = 5e-6f;
  float radius = 2;
  bool subpixel = false;
  bool time = false;
};

int corners(const CornersArgs& a) {
  rt::DeviceKind kind;
  if (!rt::parse_device_kind(a.device, kind))
    return fail("unknown device '" + a.device + "' (expected osmesa or egl)");
  if (a.nms != "circle" && a.nms != "rect")
    return fail("--nms takes circle or rect, got '" + a.nms + "'");
  if (!(a.radius >= 1 && a.radius <= 8)) return fail("--radius takes 1..8 pixels");
  if (a.gaussian != "exact" && a.gaussian != "bilinear")
    return fail("--gaussian takes exact or bilinear, got '" + a.gaussian + "'");
  if (a.output.empty() && a.overlay.empty())
    return fail("give -o corners.txt and/or --overlay picture.png");
  rt::Image input;
  std::string err = rt::read_image(a.image, input);
  if (!err.empty()) return fail(err);
  uint32_t width = input.width, height = input.height;
  if (!a.size.empty()) {
    std::string why;
    if (!parse_size(a.size, width, height, why)) return fail(why);
  }
  std::string error;
  auto device = rt::create_device(kind, error);
  if (!device) return fail("cannot create the " + a.device + " device: " + error);
  rt::Renderer renderer(*device);
  auto detector = vision::HarrisDetector::create(renderer, a.effects_dir, error);
  if (!detector) {
    std::cerr << error;
    return 1;
  }
  vision::HarrisOptions options;
  options.k = a.k, options.threshold = a.threshold, options.radius = a.radius;
  options.circle = a.nms == "circle", options.bilinear_gaussian = a.gaussian == "bilinear";
  options.subpixel = a.subpixel, options.width = width, options.height = height;
  std::vector<vision::Corner> found;
  err = detector->detect(input, options, found);
  if (!err.empty()) return fail(a.image + ": " + err);
  if (a.time) {
    // Warm (the first run compiled the shaders); then frames with the GPU finished after each.
    constexpr int kFrames = 20;
    FrameTiming t;
    err = time_frames(*device, {&detector->effect()}, kFrames, [&] { return detector->rerun(); }, t);
    if (!err.empty()) return fail(err);
    std::cerr << "fx9: " << device->description() << "\n";
    for (const std::string& step : detector->steps())
      std::cerr << "  " << step << ": " << t.gpu_ms[step] << " ms (GPU timer query, mean)\n";
    std::cerr << "  pipeline: " << t.median_ms() << " ms per frame, " << 1000.0 / t.median_ms()
              << " fps (median wall clock of " << kFrames << " frames, GPU finished, " << width << "x"
              << height << "; on llvmpipe the timer queries see flushes, the wall clock the work)\n";
  }

  double sx = double(input.width) / width, sy = double(input.height) / height;
  std::cerr << "fx9: " << found.size() << " corners in " << a.image << " (processed at " << width
            << "x" << height << ", " << a.nms << " suppression radius " << a.radius << ", k " << a.k
            << ", threshold " << a.threshold << ")";
  std::cerr << "\n";

  if (!a.output.empty()) {
    std::ostringstream text;
    text << "# fx9 corners: x y response, in pixels of " << a.image << " (" << input.width << "x"
         << input.height << "), strongest first\n";
    text.precision(9);
    for (const vision::Corner& c : found) text << c.x << " " << c.y << " " << c.response << "\n";
    if (!fx9::write_file_atomically(a.output, text.str()))
      return fail("cannot write " + a.output + ": " + std::strerror(errno));
  }
  if (!a.overlay.empty()) {
    vision::Canvas pic(input.width, input.height, {0, 0, 0});
    pic.paste(input, 0, 0);
    // The 50 strongest in yellow, the rest in red; rings and lines grow with the image.
    const vision::Colour red{1, 0.15, 0.15, 0.9}, yellow{1, 1, 0, 0.95};
    double r = std::max(3.0, 4.0 * std::max(sx, sy)), line = std::max(1.5, 1.5 * std::max(sx, sy));
    for (size_t i = found.size(); i-- > 0;)  // the strongest drawn last, on top
      pic.circle(found[i].x, found[i].y, r, i < 50 ? yellow : red, line);
    err = rt::write_image(a.overlay, pic.image());
    if (!err.empty()) return fail(err);
  }
  return 0;
}

}  // namespace

void register_corners(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CornersArgs>();
  CLI::App* cmd = app.add_subcommand(
      "corners",
      "Harris corners of an image on the GPU (the thesis's pipeline): a list and a picture");
  cmd->add_option("image", args->image, "input image (.png, .jpg, .pgm, .ppm, .pfm)")->required();
  cmd->add_option("-o,--output", args->output, "corner list: x y response per line");
  cmd->add_option("--overlay", args->overlay, "the image with the corners drawn (.png)");
  cmd->add_option("--size", args->size, "process at WxH (default: the image's size)");
  cmd->add_option("--k", args->k, "Harris k in det - k trace^2 (default 0.04)");
  cmd->add_option("--threshold", args->threshold, "minimum response (default 5e-6)");
  cmd->add_option("--radius", args->radius, "non-maximal suppression radius, 1..8 (default 2)");
  cmd->add_option("--nms", args->nms, "suppression window: circle (default) or rect (the thesis)");
  cmd->add_option("--gaussian", args->gaussian,
                  "exact (5 fetches, default) or bilinear (the same kernel in 3 fetches)");
  cmd->add_flag("--subpixel", args->subpixel,
                "refine positions by a quadratic fit of the response");
  cmd->add_option("--effects", args->effects_dir, "folder holding harris_pipeline.fx");
  cmd->add_option("--device", args->device, "osmesa (default) or egl");
  cmd->add_flag("--time", args->time, "print per-technique GPU times and the frame rate");
  cmd->callback([args, &exit_code] { exit_code = corners(*args); });
}

}  // namespace fx9_tools
