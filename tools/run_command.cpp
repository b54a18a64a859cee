// fx9 run: renders one technique (or a chain of them) to an image file.
//   fx9 run effects/grey.fx -t aLive_GreyConversion --tex inputImage=in.png -o grey.png
//   fx9 run effects/gaussian.fx -t aLive_HorizontalConvolution -t aLive_VerticalConvolution
//       --tex inputImage=in.png --format R32F -o blurred.pfm --time
// With several -t, each technique reads the previous one's output through --chain-texture.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <map>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "fx/token.h"
#include "runtime/chain.h"
#include "runtime/effect.h"
#include "runtime/image.h"
#include "runtime/texture_file.h"
#include "scene/effect_scene.h"
#include "scene_args.h"
#include "vision/effects.h"

namespace fx9_tools {

namespace {

struct RunArgs {
  SceneArgs scene;  // the effect, its textures and values, the mesh and the camera
  std::vector<std::string> techniques;
  std::string output;
  std::string size;
  std::string format = "A8R8G8B8";
  std::string device = "osmesa";
  std::string chain_texture = "inputImage";
  bool time = false, bindings = false;
  int repeat = 20;
};

bool split(const std::string& s, std::string& name, std::string& value) {
  size_t eq = s.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  name = s.substr(0, eq);
  value = s.substr(eq + 1);
  return true;
}

// --device and --format: "" or what is wrong with them.
std::string device_and_format(const RunArgs& a, rt::DeviceKind& kind, rt::Format& format) {
  if (!rt::parse_device_kind(a.device, kind))
    return "unknown device '" + a.device + "' (expected osmesa or egl)";
  if (!rt::parse_format(a.format, format))
    return "unknown format '" + a.format +
           "' (expected A8R8G8B8, X8R8G8B8, L8, R32F, G32R32F, A16B16G16R16F or A32B32G32R32F)";
  return "";
}

int run_chain(const RunArgs& a) {
  rt::DeviceKind kind;
  rt::Format format;
  if (std::string e = device_and_format(a, kind, format); !e.empty()) return fail(e);
  // Everything that can fail on the user's input is checked before anything is written.
  // Texture files (DDS with its levels, cube maps and volumes, TGA, HDR, EXR, PNG, ...).
  std::vector<std::pair<std::string, rt::TextureData>> images;
  for (const std::string& t : a.scene.textures) {
    std::string name, path;
    if (!split(t, name, path)) return fail("--tex takes NAME=image, got '" + t + "'");
    rt::TextureData data;
    std::string err = rt::read_texture_file(path, data);
    if (!err.empty()) return fail(err);
    images.push_back({name, std::move(data)});
  }
  uint32_t width = 0, height = 0;
  if (!a.size.empty()) {
    std::string why;
    if (!parse_size(a.size, width, height, why)) return fail(why);
  } else if (!images.empty()) {
    width = images[0].second.width;
    height = images[0].second.height;
  } else {
    return fail("give --size WxH or an input texture with --tex");
  }
  std::string error;
  auto device = rt::create_device(kind, error);
  if (!device) return fail("cannot create the " + a.device + " device: " + error);
  rt::Renderer renderer(*device);
  fx::CompileOptions options;
  options.preprocess.include_dirs = a.scene.effect.include_dirs;
  for (const std::string& d : a.scene.effect.defines)
    options.preprocess.defines.push_back(fx::parse_define(d));
  std::string diagnostics;
  auto effect = rt::Effect::create_from_file(renderer, a.scene.effect.file, options, diagnostics);
  std::cerr << diagnostics;
  if (!effect) return 1;
  std::vector<rt::Handle> techniques;
  for (const std::string& t : a.techniques) {
    rt::Handle h = effect->technique_by_name(t);
    if (h == rt::kNoHandle) return fail("no technique named '" + t + "' in " + a.scene.effect.file);
    techniques.push_back(h);
  }
  if (techniques.empty()) {
    rt::Handle h = effect->find_next_valid_technique();
    if (h == rt::kNoHandle) return fail("no valid technique in " + a.scene.effect.file);
    techniques.push_back(h);
  }
  for (rt::Handle t : techniques) {
    rt::Status s = effect->validate_technique(t);
    if (!s) return fail(s.message);
  }
  const fx::Effect& ast = *effect->compiled().effect;
  auto sampler_stage = [&](const fx::Variable& sampler) {
    return scene::sampler_stage(*effect, sampler);
  };
  std::vector<std::unique_ptr<rt::Texture>> owned;
  for (auto& [name, data] : images) {
    std::string err;
    owned.push_back(rt::create_texture(*device, data, err));
    if (!owned.back()) return fail(name + ": " + err);
    // NAME is a texture parameter, a sampler (its texture, or its device stage), or s0..s15.
    std::string target = name;
    std::optional<uint32_t> stage;
    if (name.size() >= 2 && (name[0] == 's' || name[0] == 'S') &&
        name.find_first_not_of("0123456789", 1) == std::string::npos && !ast.find_variable(name))
      stage = fx::parse_bounded_uint(name.substr(1), 15);
    else if (const fx::Variable* v = ast.find_variable(name); v && v->type.base == fx::BaseType::Sampler) {
      if (const fx::Expr* t = fx::sampler_texture(*v))
        target = fx::expr_to_hlsl(*t);
      else
        stage = sampler_stage(*v);
    }
    if (stage) {
      std::string e = renderer.set_texture(*stage, owned.back().get());
      if (!e.empty()) return fail("--tex " + name + ": " + e);
      continue;
    }
    rt::Handle h = effect->parameter_by_name(rt::kNoHandle, target);
    if (h == rt::kNoHandle)
      return fail("no texture parameter, sampler or sampler stage (s0..s15) named '" + name + "' (from --tex)");
    rt::Status s = effect->set_texture(h, owned.back().get());
    if (!s) return fail("--tex " + name + ": " + s.message);
  }
  for (const std::string& set : a.scene.sets) {
    std::string name, value;
    if (!split(set, name, value)) return fail("--set takes NAME=VALUE, got '" + set + "'");
    rt::Handle h = effect->parameter_by_name(rt::kNoHandle, name);
    if (h == rt::kNoHandle) return fail("no parameter named '" + name + "' (from --set)");
    auto desc = effect->describe(h);
    rt::Status s;
    if (desc->type == "string") {
      s = effect->set_string(h, value);
    } else {
      std::vector<float> nums;
      if (!scene::parse_set_value(value, nums))
        return fail("--set " + name + ": '" + value +
                    "' is not a number or a comma-separated list");
      s = effect->set_float_array(h, nums.data(), nums.size());
    }
    if (!s) return fail("--set " + name + ": " + s.message);
  }
  // Every texture a technique samples must have an image (the chained one comes from the
  // previous technique).
  for (size_t i = 0; i < techniques.size(); ++i) {
    size_t t_index = size_t(techniques[i] - effect->technique(0));
    const auto& passes = effect->compiled().techniques[t_index].passes;
    const fx::Technique* tech = ast.find_technique(effect->technique_name(techniques[i]));
    for (size_t p = 0; p < passes.size(); ++p) {
      const auto& pass = passes[p];
      if (!pass) continue;
      for (const fx::StageReflection* r : {&pass->vertex.reflection, &pass->pixel.reflection})
        for (const fx::SamplerBinding& b : r->samplers) {
          const fx::Variable* sampler = ast.find_variable(b.name);
          if (!sampler) continue;
          const fx::Expr* t = fx::sampler_texture(*sampler);
          auto stage = t ? std::nullopt : sampler_stage(*sampler);
          // A stage sampler reads what the pass binds there with Texture[n] / Sampler[n].
          if (stage && tech && p < tech->passes.size())
            t = fx::pass_stage_texture(ast, tech->passes[p], *stage);
          if (!t) {
            if (stage && !renderer.texture(*stage))
              return fail("technique '" + effect->technique_name(techniques[i]) + "' samples '" + b.name +
                          "', which reads sampler stage s" + std::to_string(*stage) + " and has no image: give --tex " +
                          b.name + "=FILE (or s" + std::to_string(*stage) + "=FILE)");
            continue;
          }
          std::string tex = fx::expr_to_hlsl(*t);
          bool chained = i > 0 && tex == a.chain_texture;
          if (!chained && !effect->get_texture(effect->parameter_by_name(rt::kNoHandle, tex)))
            return fail("technique '" + effect->technique_name(techniques[i]) + "' samples texture '" + tex +
                        "' (through " + b.name + "), which has no image: give --tex " + tex + "=FILE");
        }
    }
  }
  // Ping-pong targets: each technique renders into write() and the next one reads it.
  rt::PingPong targets(*device, format, width, height);
  rt::Handle chain = effect->parameter_by_name(rt::kNoHandle, a.chain_texture);
  if (techniques.size() > 1 && chain == rt::kNoHandle)
    return fail("chaining techniques needs a texture parameter '" + a.chain_texture +
                "' (see --chain-texture)");
  effect->set_timing(a.time);
  // `finished`: wait for the GPU after each technique and add its wall time there.
  auto render_all = [&](std::vector<double>* finished = nullptr) -> std::string {
    for (size_t i = 0; i < techniques.size(); ++i) {
      auto t0 = std::chrono::steady_clock::now();
      if (i > 0) {
        targets.swap();
        rt::Status s = effect->set_texture(chain, &targets.read());
        if (!s) return s.message;
      }
      std::string err = targets.bind(renderer);
      if (!err.empty()) return err;
      renderer.clear(rt::kClearTarget, 0, 1.0f, 0);
      err = vision::draw_technique(*effect, techniques[i]);
      if (!err.empty()) return err;
      if (finished) {
        device->gl().Finish();
        (*finished)[i] +=
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
      }
    }
    return "";
  };
  std::string err = render_all();
  if (!err.empty()) return fail(err);
  if (a.time) {
    // Warm-up done above (llvmpipe compiles shaders on first use); now measured repeats.
    (void)effect->take_timings();
    std::vector<double> wall;
    std::map<std::string, std::vector<double>> per_pass;
    for (int r = 0; r < a.repeat; ++r) {
      auto t0 = std::chrono::steady_clock::now();
      err = render_all();
      if (!err.empty()) return fail(err);
      (void)renderer.read_target(0);  // waits for the GPU
      wall.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      for (const rt::PassTiming& t : effect->take_timings())
        per_pass[t.technique + "/" + t.pass].push_back(t.milliseconds);
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    // Per technique, waiting for the GPU after each: what each costs on its own. (On llvmpipe
    // the timer queries see when work is flushed, not when it is rasterised, so these wall
    // times are the ones to read there; on a GPU the two agree.)
    std::vector<double> finished(techniques.size(), 0.0);
    for (int r = 0; r < a.repeat; ++r) {
      err = render_all(&finished);
      if (!err.empty()) return fail(err);
    }
    (void)effect->take_timings();
    std::cerr << "fx9: " << device->description() << "\n";
    for (size_t i = 0; i < techniques.size(); ++i) {
      std::string name = effect->technique_name(techniques[i]);
      std::string gpu;
      for (auto& [pass, times] : per_pass)
        if (pass.rfind(name + "/", 0) == 0)
          gpu += " " + pass.substr(name.size() + 1) + " " + std::to_string(median(times)) + " ms";
      std::cerr << "  " << name << ": " << finished[i] / a.repeat
                << " ms wall (mean, finished after it); GPU timer query:" << gpu << "\n";
    }
    double w = median(wall);
    std::cerr << "  total: " << w << " ms per frame, " << 1000.0 / w
              << " fps (median wall clock of " << a.repeat << " pipelined frames incl. readback, "
              << width << "x" << height << ")\n";
  }
  // The last technique's target holds the result.
  rt::Image result = renderer.read_target(0);
  err = rt::write_image(a.output, result.channels == 2 ? result.with_channels(3) : result);
  if (!err.empty()) return fail(err);
  return 0;
}

// One technique as its host drew it (scene::EffectScene): the mesh for passes that transform
// vertices, the screen quad for the others, standard semantics bound from the camera, textures
// from annotations (placeholders where missing), the effect's DXSAS script.
int run_scene(const RunArgs& a) {
  rt::DeviceKind kind;
  rt::Format format;
  if (std::string e = device_and_format(a, kind, format); !e.empty()) return fail(e);
  SceneArgs sa = a.scene;
  if (!a.techniques.empty()) sa.technique = a.techniques[0];
  scene::SceneOptions options;
  fx::CompileOptions compile;
  if (std::string e = scene_options(sa, options, compile); !e.empty()) return fail(e);
  options.default_image = default_image();
  uint32_t width = 640, height = 480;
  if (!a.size.empty()) {
    std::string why;
    if (!parse_size(a.size, width, height, why)) return fail(why);
  } else if (!options.textures.empty()) {
    // The first image's size, as before meshes: a post-processing effect keeps its input's size.
    rt::TextureData first;
    if (std::string e = rt::read_texture_file(options.textures[0].second, first); !e.empty())
      return fail(e);
    width = first.width;
    height = first.height;
  }
  std::string error;
  auto device = rt::create_device(kind, error);
  if (!device) return fail("cannot create the " + a.device + " device: " + error);
  rt::Renderer renderer(*device);
  std::string diagnostics;
  auto s = scene::EffectScene::load(renderer, sa.effect.file, compile, options, diagnostics);
  std::cerr << diagnostics;
  if (!s) return 1;
  if (a.bindings) std::cout << scene::format_bindings(s->bindings());
  rt::Texture target(*device, rt::TextureType::Tex2D, format, width, height);
  scene::FrameState frame;
  frame.camera = scene::OrbitCamera::framing(s->mesh_center(), s->mesh_radius());
  sa.apply_camera(frame);
  s->effect().set_timing(a.time);
  if (std::string e = s->render(target, frame); !e.empty()) return fail(e);
  if (a.time) {
    (void)s->effect().take_timings();
    std::vector<double> wall;
    std::map<std::string, std::vector<double>> per_pass;
    for (int r = 0; r < a.repeat; ++r) {
      auto t0 = std::chrono::steady_clock::now();
      if (std::string e = s->render(target, frame); !e.empty()) return fail(e);
      device->gl().Finish();
      wall.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      for (const rt::PassTiming& t : s->effect().take_timings())
        per_pass[t.pass].push_back(t.milliseconds);
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    std::cerr << "fx9: " << device->description() << "\n";
    for (auto& [pass, times] : per_pass)
      std::cerr << "  " << pass << ": " << median(times) << " ms GPU timer query\n";
    double w = median(wall);
    std::cerr << "  total: " << w << " ms per frame, " << 1000.0 / w << " fps (median wall clock of "
              << a.repeat << " frames, each finished, " << width << "x" << height << ")\n";
  }
  rt::Image result = renderer.read_target(0);
  error = rt::write_image(a.output, result.channels == 2 ? result.with_channels(3) : result);
  if (!error.empty()) return fail(error);
  return 0;
}

int run(const RunArgs& a) { return a.techniques.size() > 1 ? run_chain(a) : run_scene(a); }

}  // namespace

std::string default_image() {
  std::error_code ec;
  std::string bundled = std::string(FX9_DATA_DIR) + "/aloeL.jpg";
  return std::filesystem::exists(bundled, ec) ? bundled : "";
}

void register_run(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd =
      app.add_subcommand("run", "render a technique (or a chain of techniques) to an image");
  add_scene_args(*cmd, args->scene, false);
  cmd->add_option("-t,--technique", args->techniques, "technique to run; repeat to chain")
      ->take_all();
  cmd->add_flag("--bindings", args->bindings,
                "print what each parameter was bound to (semantic, annotation, name) or kept");
  cmd->add_option("-o,--output", args->output, "output image (.png, .pgm, .ppm, .pfm)")->required();
  cmd->add_option("--size", args->size,
                  "render target size WxH (default: the first --tex image's)");
  cmd->add_option("--format", args->format, "render target format (D3DFMT name)");
  cmd->add_option("--device", args->device, "osmesa (default) or egl");
  cmd->add_option("--chain-texture", args->chain_texture,
                  "texture parameter a chained technique reads");
  cmd->add_flag("--time", args->time, "print GPU time per pass (GL timer queries) and frame rate");
  cmd->add_option("--repeat", args->repeat, "frames measured with --time")
      ->check(CLI::Range(1, 100000));
  cmd->callback([args, &exit_code] { exit_code = run(*args); });
}

}  // namespace fx9_tools
