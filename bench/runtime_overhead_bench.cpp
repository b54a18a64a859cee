// The effect runtime against hand-written GL running the same passes in one process: the
// thesis's grey -> horizontal Gaussian -> vertical Gaussian chain at 450x375 on a stereo pair
// (two images), ping-ponging between float targets, each pass reading the previous one. The
// hand-written path uses the same GLSL (from the translator) with its uniforms, textures and
// samplers set up once, so the difference is what the runtime adds per pass: state
// evaluation, parameter packing, sampler setup. Prints medians and the ratio.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "runtime/effect.h"

namespace {

constexpr uint32_t kW = 450, kH = 375;
const char* kTechniques[] = {"aLive_GreyConversion", "aLive_HorizontalConvolution",
                             "aLive_VerticalConvolution"};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct HandPass {
  GLuint program = 0, ubo[2] = {0, 0};
  GLint pos = -1, uv = -1;
  std::vector<std::pair<GLuint, GLuint>> units;  // unit, sampler object
};

}  // namespace

int main(int argc, char** argv) {
  int frames = argc > 1 ? std::atoi(argv[1]) : 200;
  std::string error;
  auto device = rt::create_device(rt::DeviceKind::OSMesa, error);
  if (!device) {
    std::fprintf(stderr, "no device: %s\n", error.c_str());
    return 1;
  }
  const rt::Gl& gl = device->gl();
  rt::Renderer renderer(*device);
  fx::CompileOptions options;
  options.preprocess.include_dirs = {FX9_SOURCE_DIR "/effects"};
  auto effect = rt::Effect::create_from_file(renderer, FX9_SOURCE_DIR "/effects/harris_pipeline.fx",
                                             options, error);
  if (!effect) {
    std::fprintf(stderr, "%s", error.c_str());
    return 1;
  }
  // Two input images (a stereo pair) and two ping-pong targets.
  rt::Image img(kW, kH, 4);
  for (size_t i = 0; i < img.data.size(); ++i)
    img.data[i] = float((i * 2654435761u) % 1000) / 1000.0f;
  rt::Texture inputs[2] = {
      rt::Texture(*device, rt::TextureType::Tex2D, rt::Format::A8R8G8B8, kW, kH),
      rt::Texture(*device, rt::TextureType::Tex2D, rt::Format::A8R8G8B8, kW, kH)};
  (void)inputs[0].upload(img);
  (void)inputs[1].upload(img);
  rt::Texture ping[2] = {
      rt::Texture(*device, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, kW, kH),
      rt::Texture(*device, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, kW, kH)};
  rt::Handle input = effect->parameter_by_name(rt::kNoHandle, "inputImage");

  auto runtime_frame = [&]() {
    for (rt::Texture& source : inputs) {
      rt::Texture* read = &source;
      for (int t = 0; t < 3; ++t) {
        rt::Texture* write = &ping[t % 2];
        (void)renderer.set_render_target(0, write);
        (void)effect->set_texture(input, read);
        (void)effect->set_technique(effect->technique_by_name(kTechniques[t]));
        uint32_t passes;
        (void)effect->begin(&passes);
        (void)effect->begin_pass(0);
        (void)effect->draw_quad();
        (void)effect->end_pass();
        (void)effect->end();
        read = write;
      }
    }
    float px[4];
    gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);  // waits for the chain
  };

  // The hand-written path: the same programs, uniform blocks packed once by the runtime's
  // first frame and copied here, then plain GL calls per pass.
  runtime_frame();
  std::vector<HandPass> hand(3);
  const fx::CompiledEffect& compiled = effect->compiled();
  for (int t = 0; t < 3; ++t) {
    const fx::PassProgram* prog = nullptr;
    for (const auto& tr : compiled.techniques)
      if (tr.name == kTechniques[t]) prog = &*tr.passes[0];
    auto compile = [&](GLenum stage, const std::string& src) {
      GLuint s = gl.CreateShader(stage);
      const char* text = src.c_str();
      gl.ShaderSource(s, 1, &text, nullptr);
      gl.CompileShader(s);
      return s;
    };
    HandPass& h = hand[size_t(t)];
    h.program = gl.CreateProgram();
    GLuint vs = compile(GL_VERTEX_SHADER, prog->vertex.glsl),
           ps = compile(GL_FRAGMENT_SHADER, prog->pixel.glsl);
    gl.AttachShader(h.program, vs);
    gl.AttachShader(h.program, ps);
    gl.LinkProgram(h.program);
    gl.DeleteShader(vs);
    gl.DeleteShader(ps);
    // Uniforms: the D3D9 parameters' values at their reflected offsets (all float here).
    for (int stage = 0; stage < 2; ++stage) {
      const fx::StageReflection& r = stage == 0 ? prog->vertex.reflection : prog->pixel.reflection;
      std::vector<uint8_t> block(r.globals.size, 0);
      for (const fx::UniformField& f : r.globals.fields) {
        float v[16] = {};
        if (f.name == "fx9_RenderTargetSize") {
          float s[4] = {float(kW), float(kH), 1.0f / kW, 1.0f / kH};
          std::memcpy(v, s, sizeof s);
        } else if (!f.internal) {
          rt::Handle p = effect->parameter_by_name(rt::kNoHandle, f.name);
          (void)effect->get_float_array(p, v, 16);
        }
        uint32_t count = f.array_size ? f.array_size : 1;
        for (uint32_t e = 0; e < count; ++e)
          for (uint32_t c = 0; c < f.cols; ++c) {
            float x = v[f.array_size ? e : c];
            std::memcpy(&block[f.offset + e * f.array_stride + c * 4], &x, 4);
          }
      }
      gl.GenBuffers(1, &h.ubo[stage]);
      gl.BindBuffer(GL_UNIFORM_BUFFER, h.ubo[stage]);
      gl.BufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.size()), block.data(), GL_STATIC_DRAW);
    }
    for (const fx::SamplerBinding& b : prog->pixel.reflection.samplers) {
      GLuint s;
      gl.GenSamplers(1, &s);
      gl.SamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      gl.SamplerParameteri(s, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      gl.SamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      gl.SamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      gl.SamplerParameteri(s, 0x8A48 /* GL_TEXTURE_SRGB_DECODE_EXT */,
                           0x8A4A /* GL_SKIP_DECODE_EXT */);
      h.units.push_back({b.unit, s});
    }
    for (const fx::StageInput& in : prog->vertex.reflection.inputs) {
      if (in.semantic == "POSITION0") h.pos = GLint(in.location);
      if (in.semantic == "TEXCOORD0") h.uv = GLint(in.location);
    }
  }
  GLuint fbo, vao, vbo;
  gl.GenFramebuffers(1, &fbo);
  gl.GenVertexArrays(1, &vao);
  gl.GenBuffers(1, &vbo);
  const float quad[4][6] = {{-1 - 1.0f / kW, 1 + 1.0f / kH, 0, 1, 0, 0},
                            {1 - 1.0f / kW, 1 + 1.0f / kH, 0, 1, 1, 0},
                            {-1 - 1.0f / kW, -1 + 1.0f / kH, 0, 1, 0, 1},
                            {1 - 1.0f / kW, -1 + 1.0f / kH, 0, 1, 1, 1}};
  gl.BindVertexArray(vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.BufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  gl.BindVertexArray(0);
  auto hand_frame = [&]() {
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.BindVertexArray(vao);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_CULL_FACE);
    for (rt::Texture& source : inputs) {
      rt::Texture* read = &source;
      for (int t = 0; t < 3; ++t) {
        rt::Texture* write = &ping[t % 2];
        HandPass& h = hand[size_t(t)];
        gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, write->id(),
                                0);
        gl.Viewport(0, 0, kW, kH);
        gl.UseProgram(h.program);
        gl.BindBufferBase(GL_UNIFORM_BUFFER, 0, h.ubo[0]);
        gl.BindBufferBase(GL_UNIFORM_BUFFER, 1, h.ubo[1]);
        for (auto [unit, sampler] : h.units) {
          gl.ActiveTexture(GL_TEXTURE0 + unit);
          gl.BindTexture(GL_TEXTURE_2D, read->id());
          gl.BindSampler(unit, sampler);
        }
        gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
        if (h.pos >= 0) {
          gl.EnableVertexAttribArray(GLuint(h.pos));
          gl.VertexAttribPointer(GLuint(h.pos), 4, GL_FLOAT, GL_FALSE, 24, nullptr);
        }
        if (h.uv >= 0) {
          gl.EnableVertexAttribArray(GLuint(h.uv));
          gl.VertexAttribPointer(GLuint(h.uv), 2, GL_FLOAT, GL_FALSE, 24,
                                 reinterpret_cast<const void*>(16));
        }
        gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
        read = write;
      }
    }
    float px[4];
    gl.ReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, px);
  };
  // Check that both paths compute the same image before timing them.
  runtime_frame();
  rt::Image a = ping[0].download();
  hand_frame();
  rt::Image b = ping[0].download();
  double worst = 0;
  for (size_t i = 0; i < a.data.size(); ++i)
    worst = std::max(worst, double(std::abs(a.data[i] - b.data[i])));
  std::vector<double> rt_ms, hand_ms;
  for (int i = 0; i < 10; ++i) runtime_frame(), hand_frame();
  for (int i = 0; i < frames; ++i) {
    // Interleaved, so drift in machine load affects both alike.
    auto t0 = std::chrono::steady_clock::now();
    runtime_frame();
    auto t1 = std::chrono::steady_clock::now();
    hand_frame();
    auto t2 = std::chrono::steady_clock::now();
    rt_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    hand_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  double r = median(rt_ms), h = median(hand_ms);
  std::printf("device: %s\n", device->description().c_str());
  std::printf(
      "chain: grey -> Gaussian H -> Gaussian V, %ux%u, stereo pair (6 passes per frame), %d "
      "frames\n",
      kW, kH, frames);
  std::printf("max difference between the two paths' images: %g\n", worst);
  std::printf("hand-written GL: %.3f ms per frame (median)\n", h);
  std::printf("effect runtime:  %.3f ms per frame (median)\n", r);
  std::printf("runtime / hand-written: %.3f (overhead %+.1f %%)\n", r / h, (r / h - 1) * 100);
  return 0;
}
