// fx9 inside an application's own window and GL context (GLFW): the thesis's separable Gaussian
// (effects/gaussian.fx, two passes) on an image, drawn into the window with present(); the
// arrow keys change sigma, the title shows each pass's GPU time.
//   window_example IMAGE [--frames N --screenshot window.png --offscreen texture.png]
// With --frames it closes itself after N frames and writes what the window showed and what the
// render target held (tests/examples/window_test.sh compares the two under Xvfb).
#define GLFW_INCLUDE_NONE  // GL comes through fx9's loaded entry points (device->gl())
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "runtime/effect.h"

namespace {

float sigma = 1.0f;

void on_key(GLFWwindow*, int key, int, int action, int) {
  if (action == GLFW_RELEASE) return;
  if (key == GLFW_KEY_UP) sigma = std::min(sigma * 1.25f, 8.0f);
  if (key == GLFW_KEY_DOWN) sigma = std::max(sigma / 1.25f, 0.2f);
}

// The effect's five taps for `sigma`, normalised to sum 1.
void set_weights(rt::Effect& fx) {
  float w[5], sum = 0;
  for (int i = 0; i < 5; ++i)
    sum += w[i] = std::exp(-float((i - 2) * (i - 2)) / (2 * sigma * sigma));
  for (const char* axis : {"horConv", "verConv"}) {
    (void)fx.set_float_array(
        fx.parameter_by_name(rt::kNoHandle, std::string(axis) + "_weightDistribution"), w, 5);
    (void)fx.set_float(
        fx.parameter_by_name(rt::kNoHandle, std::string(axis) + "_normalisationFactor"), 1 / sum);
  }
}

bool run(rt::Effect& fx, const char* technique) {
  uint32_t passes = 0;
  if (!fx.set_technique(fx.technique_by_name(technique)) || !fx.begin(&passes)) return false;
  for (uint32_t p = 0; p < passes; ++p)
    if (!fx.begin_pass(p) || !fx.draw_quad() || !fx.end_pass()) return false;
  return bool(fx.end());
}

int fail(const std::string& message) {
  std::fprintf(stderr, "window_example: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2)
    return fail("usage: window_example IMAGE [--frames N --screenshot F --offscreen F]");
  int frames = 0;
  std::string screenshot, offscreen;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--frames")) frames = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--screenshot")) screenshot = argv[i + 1];
    if (!std::strcmp(argv[i], "--offscreen")) offscreen = argv[i + 1];
  }
  rt::Image image;
  std::string error = rt::read_image(argv[1], image);
  if (!error.empty()) return fail(error);

  if (!glfwInit()) return fail("glfwInit failed (no display?)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  const int width = int(image.width), height = int(image.height);
  GLFWwindow* window = glfwCreateWindow(width, height, "fx9", nullptr, nullptr);
  if (!window) return glfwTerminate(), fail("no GL 4.5 core window");
  glfwMakeContextCurrent(window);
  glfwSetKeyCallback(window, on_key);
  int status = 0;
  {
    // fx9 on the window's context: entry points through GLFW's loader.
    auto device = rt::create_device_for_current_context(
        [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }, error);
    if (!device) return fail(error);
    rt::Renderer renderer(*device);
    fx::CompileOptions options;
    options.preprocess.include_dirs = {EFFECTS_DIR};
    auto fx = rt::Effect::create_from_file(renderer, EFFECTS_DIR "/gaussian.fx", options, error);
    if (!fx) return fail(error);
    const rt::Format f = rt::Format::A8R8G8B8;
    rt::Texture input(*device, rt::TextureType::Tex2D, f, image.width, image.height);
    rt::Texture across(*device, rt::TextureType::Tex2D, f, image.width, image.height);
    rt::Texture blurred(*device, rt::TextureType::Tex2D, f, image.width, image.height);
    if (!(error = input.upload(image)).empty()) return fail(error);
    (void)fx->set_float(fx->parameter_by_name(rt::kNoHandle, "horConv_horTexelStride"),
                        1.0f / width);
    (void)fx->set_float(fx->parameter_by_name(rt::kNoHandle, "verConv_verTexelStride"),
                        1.0f / height);
    fx->set_timing(true);
    rt::Handle source = fx->parameter_by_name(rt::kNoHandle, "inputImage");
    for (int frame = 0; !glfwWindowShouldClose(window) && (frames == 0 || frame < frames);
         ++frame) {
      set_weights(*fx);
      bool ok =
          fx->set_texture(source, &input).ok && renderer.set_render_target(0, &across).empty() &&
          run(*fx, "aLive_HorizontalConvolution") && fx->set_texture(source, &across).ok &&
          renderer.set_render_target(0, &blurred).empty() && run(*fx, "aLive_VerticalConvolution");
      if (!ok) return fail("drawing the Gaussian failed");
      // The application's own drawing would go here; fx9 left its GL state alone.
      const rt::Gl& gl = device->gl();
      gl.ClearColor(0.2f, 0.2f, 0.2f, 1);
      gl.Clear(GL_COLOR_BUFFER_BIT);
      if (!(error = renderer.present(blurred, 0, 0, uint32_t(height))).empty()) return fail(error);
      std::string title =
          "fx9: Gaussian, sigma " + std::to_string(sigma).substr(0, 4) + " (arrows)";
      for (const rt::PassTiming& t : fx->take_timings())
        title += ", " + t.technique.substr(6) + " " + std::to_string(t.milliseconds).substr(0, 5) +
                 " ms";
      glfwSetWindowTitle(window, title.c_str());
      if (frames > 0 && frame == frames - 1 && !screenshot.empty()) {
        // What the window shows: GL's rows bottom first, turned to D3D9's top first.
        rt::Image shot(image.width, image.height, 4);
        std::vector<uint8_t> bytes(size_t(width) * height * 4);
        gl.ReadBuffer(GL_BACK);
        gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
        gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        for (int y = 0; y < height; ++y)
          for (int x = 0; x < width * 4; ++x)
            shot.data[size_t(y) * width * 4 + x] =
                bytes[size_t(height - 1 - y) * width * 4 + x] / 255.0f;
        if (!(error = rt::write_image(screenshot, shot.with_channels(3))).empty())
          return fail(error);
        if (!offscreen.empty() &&
            !(error = rt::write_image(offscreen, blurred.download().with_channels(3))).empty())
          return fail(error);
      }
      glfwSwapBuffers(window);
      glfwPollEvents();
    }
  }  // fx9's objects before the context
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}
