// fx9 inside an application's own GL context: the test creates an OSMesa context with a window-
// sized colour buffer (fx9 creates none), sets GL state an application might have, and checks
// that an effect draws D3D9's picture, that End() puts every piece of that state back, and that
// present() puts the picture into the default framebuffer the right way up. Also: fx9 translate
// --target glsl330 and es300 output run by hand on contexts without glClipControl.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fx/targets.h"
#include "runtime/effect.h"
#include "runtime/gl_state.h"

namespace {

void* osmesa_proc(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

constexpr uint32_t kWindowW = 64, kWindowH = 48, kW = 40, kH = 30;

// Each pixel shows its D3D9 texture coordinate: u in red, v in green (v = 0 on the top row).
const char* kGradient = R"(
float4 vs(float4 p : POSITION, inout float2 uv : TEXCOORD0) : POSITION { return p; }
float4 ps(float2 uv : TEXCOORD0) : COLOR { return float4(uv, 0.25, 1); }
technique Gradient { pass P0 { VertexShader = compile vs_3_0 vs(); PixelShader = compile ps_3_0 ps();
                               AlphaBlendEnable = false; ZEnable = false; CullMode = NONE; } }
)";

class ApplicationContext : public ::testing::Test {
 protected:
  void SetUp() override {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           4,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           5,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    ASSERT_TRUE(context_);
    window_.assign(size_t(kWindowW) * kWindowH * 4, 0);
    ASSERT_TRUE(OSMesaMakeCurrent(context_, window_.data(), GL_UNSIGNED_BYTE, kWindowW, kWindowH));
    ASSERT_EQ(gl_.load(osmesa_proc), "");
    set_application_state();
  }
  void TearDown() override {
    fx_.reset(), renderer_.reset(), device_.reset();  // fx9's objects before the context
    if (context_) OSMesaDestroyContext(context_);
  }

  // fx9 on the test's context, with the gradient effect.
  void start_fx9() {
    std::string error;
    device_ = rt::create_device_for_current_context(osmesa_proc, error);
    ASSERT_TRUE(device_) << error;
    renderer_ = std::make_unique<rt::Renderer>(*device_);
    fx_ = rt::Effect::create_from_memory(*renderer_, "gradient.fx", kGradient, {}, error);
    ASSERT_TRUE(fx_) << error;
  }

  // State an application leaves between frames, none of it fx9's defaults.
  void set_application_state() {
    gl_.GenVertexArrays(1, &app_vao_);
    gl_.BindVertexArray(app_vao_);
    gl_.GenBuffers(1, &app_buffer_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, app_buffer_);
    gl_.BufferData(GL_ARRAY_BUFFER, 1024, nullptr, GL_STATIC_DRAW);
    gl_.BindBufferRange(GL_UNIFORM_BUFFER, 1, app_buffer_, 256, 512);
    gl_.GenTextures(2, app_textures_);
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindTexture(GL_TEXTURE_2D, app_textures_[0]);
    gl_.ActiveTexture(GL_TEXTURE3);
    gl_.BindTexture(GL_TEXTURE_2D, app_textures_[1]);
    gl_.GenSamplers(1, &app_sampler_);
    gl_.BindSampler(2, app_sampler_);
    gl_.ActiveTexture(GL_TEXTURE5);
    gl_.Viewport(3, 4, 20, 10);
    gl_.Scissor(1, 2, 30, 20);
    gl_.Enable(GL_SCISSOR_TEST);
    gl_.Enable(GL_BLEND);
    gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_GREATER);
    gl_.Enable(GL_CULL_FACE);
    gl_.CullFace(GL_FRONT);
    gl_.ColorMaski(0, GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    gl_.ClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 2);
    gl_.VertexAttrib4f(3, 1, 2, 3, 4);
  }

  // A few pieces read straight from GL, independent of capture_gl_state.
  struct Spot {
    GLint vao, array_buffer, active_texture, framebuffer, viewport[4], clip_origin;
    GLboolean blend, depth_test;
  };
  Spot spot() const {
    Spot s{};
    gl_.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &s.vao);
    gl_.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &s.array_buffer);
    gl_.GetIntegerv(GL_ACTIVE_TEXTURE, &s.active_texture);
    gl_.GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &s.framebuffer);
    gl_.GetIntegerv(GL_VIEWPORT, s.viewport);
    gl_.GetIntegerv(GL_CLIP_ORIGIN, &s.clip_origin);
    s.blend = gl_.IsEnabled(GL_BLEND);
    s.depth_test = gl_.IsEnabled(GL_DEPTH_TEST);
    return s;
  }
  void expect_application_spot(const Spot& s) const {
    EXPECT_EQ(s.vao, GLint(app_vao_));
    EXPECT_EQ(s.array_buffer, GLint(app_buffer_));
    EXPECT_EQ(s.active_texture, GLint(GL_TEXTURE5));
    EXPECT_EQ(s.framebuffer, 0);
    EXPECT_EQ(s.viewport[0], 3);
    EXPECT_EQ(s.viewport[3], 10);
    EXPECT_EQ(s.clip_origin, GLint(GL_LOWER_LEFT));  // GL's default, which fx9 must not keep
    EXPECT_TRUE(s.blend);
    EXPECT_TRUE(s.depth_test);
  }

  // Draws the gradient into `target` with fx9 on the current context.
  void draw_gradient(rt::Renderer& renderer, rt::Effect& fx, rt::Texture& target,
                     uint32_t flags = 0) {
    ASSERT_EQ(renderer.set_render_target(0, &target), "");
    ASSERT_TRUE(fx.set_technique(fx.technique_by_name("Gradient")).ok);
    uint32_t passes = 0;
    ASSERT_TRUE(fx.begin(&passes, flags).ok);
    ASSERT_TRUE(fx.begin_pass(0).ok);
    rt::Status s = fx.draw_quad();
    EXPECT_TRUE(s.ok) << s.message;
    ASSERT_TRUE(fx.end_pass().ok);
    ASSERT_TRUE(fx.end().ok);
  }

  OSMesaContext context_ = nullptr;
  std::unique_ptr<rt::Device> device_;
  std::unique_ptr<rt::Renderer> renderer_;
  std::unique_ptr<rt::Effect> fx_;
  std::vector<uint8_t> window_;
  rt::Gl gl_;
  GLuint app_vao_ = 0, app_buffer_ = 0, app_textures_[2] = {}, app_sampler_ = 0;
};

TEST_F(ApplicationContext, NeedsAContext) {
  std::string error;
  EXPECT_FALSE(rt::create_device_for_current_context(nullptr, error));
  EXPECT_NE(error.find("GetProcAddress"), std::string::npos) << error;
}

TEST_F(ApplicationContext, EffectDrawsD3D9sPictureAndEndPutsEveryStateBack) {
  const rt::GlState before = rt::capture_gl_state(gl_);
  std::string error;
  auto device = rt::create_device_for_current_context(osmesa_proc, error);
  ASSERT_TRUE(device) << error;
  EXPECT_FALSE(device->owns_context());
  EXPECT_EQ(device->description().rfind("application context: ", 0), 0u);
  {
    rt::Renderer renderer(*device);
    auto fx = rt::Effect::create_from_memory(renderer, "gradient.fx", kGradient, {}, error);
    ASSERT_TRUE(fx) << error;
    rt::Texture target(*device, rt::TextureType::Tex2D, rt::Format::A32B32G32R32F, kW, kH);
    EXPECT_EQ(rt::capture_gl_state(gl_).differences(before), "") << "after creating fx9's objects";

    draw_gradient(renderer, *fx, target);
    const rt::GlState after = rt::capture_gl_state(gl_);
    EXPECT_EQ(after.differences(before), "");
    EXPECT_TRUE(after == before);
    expect_application_spot(spot());

    // D3D9's picture despite the application's lower-left clip origin: texel centres at
    // (i + 0.5) / size, row 0 on top. Float target: exact up to float rounding.
    rt::Image img = target.download();
    EXPECT_EQ(rt::capture_gl_state(gl_).differences(before), "") << "after download";
    float worst = 0;
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) {
        worst = std::max(worst, std::abs(img.at(x, y, 0) - (x + 0.5f) / kW));
        worst = std::max(worst, std::abs(img.at(x, y, 1) - (y + 0.5f) / kH));
      }
    EXPECT_LT(worst, 1e-5f);
  }
  EXPECT_EQ(rt::capture_gl_state(gl_).differences(before), "") << "after destroying them";
}

TEST_F(ApplicationContext, DoNotSaveStateLeavesFx9sState) {
  const rt::GlState before = rt::capture_gl_state(gl_);
  ASSERT_NO_FATAL_FAILURE(start_fx9());
  rt::Device* device = device_.get();
  rt::Renderer& renderer = *renderer_;
  rt::Effect* fx = fx_.get();
  rt::Texture target(*device, rt::TextureType::Tex2D, rt::Format::A8R8G8B8, kW, kH);
  draw_gradient(renderer, *fx, target, rt::kDoNotSaveState);
  // D3DXFX_DONOTSAVESTATE: the caller keeps what the effect set (D3D9's clip conventions here).
  GLint origin = 0;
  gl_.GetIntegerv(GL_CLIP_ORIGIN, &origin);
  EXPECT_EQ(origin, GLint(GL_UPPER_LEFT));
  EXPECT_FALSE(rt::capture_gl_state(gl_) == before);
}

TEST_F(ApplicationContext, PresentPutsRowZeroAtTheTopOfTheWindow) {
  ASSERT_NO_FATAL_FAILURE(start_fx9());
  rt::Device* device = device_.get();
  rt::Renderer& renderer = *renderer_;
  rt::Effect* fx = fx_.get();
  rt::Texture target(*device, rt::TextureType::Tex2D, rt::Format::A8R8G8B8, kW, kH);
  draw_gradient(renderer, *fx, target);
  // The application's frame so far: the window cleared to grey level 7.
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl_.ClearColor(7 / 255.0f, 7 / 255.0f, 7 / 255.0f, 1);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
  const rt::GlState before = rt::capture_gl_state(gl_);
  const uint32_t left = 5, top = 7;
  ASSERT_EQ(renderer.present(target, left, top, kWindowH), "");
  EXPECT_EQ(rt::capture_gl_state(gl_).differences(before), "");
  gl_.Finish();
  rt::Image picture = target.download();
  // OSMesa's buffer holds GL's rows bottom first: window row r (from the top) is buffer row
  // kWindowH - 1 - r. The picture is there byte for byte, the rest untouched.
  int wrong = 0, untouched = 0;
  for (uint32_t r = 0; r < kWindowH; ++r)
    for (uint32_t x = 0; x < kWindowW; ++x) {
      const uint8_t* px = &window_[(size_t(kWindowH - 1 - r) * kWindowW + x) * 4];
      bool inside = x >= left && x < left + kW && r >= top && r < top + kH;
      if (!inside) {
        untouched += px[0] == 7 && px[1] == 7;
        continue;
      }
      for (uint32_t c = 0; c < 3; ++c)
        wrong += px[c] != std::lround(picture.at(x - left, r - top, c) * 255.0f);
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(untouched, int(kWindowW * kWindowH - kW * kH));
  // And back: what the window shows there, read into a texture, is the picture again.
  rt::Texture copy(*device, rt::TextureType::Tex2D, rt::Format::A8R8G8B8, kW, kH);
  ASSERT_EQ(renderer.capture_window(copy, left, top, kWindowH), "");
  rt::Image back = copy.download();
  EXPECT_EQ(back.data, picture.data);
  EXPECT_NE(renderer.present(target, 0, 40, kWindowH), "");  // 30 rows from row 40 do not fit
}

// What the GLSL 3.30 / ES targets promise a host without glClipControl: the vertex stage flips y
// and remaps z itself, so a framebuffer object's row 0 is D3D9's top row; the flip mirrors the
// winding, so D3D9's front faces (clockwise on screen) are GL's counter-clockwise ones
// (glFrontFace(GL_CCW), GL's default; measured: GL_CW culls the wrong side). Drawn with plain
// GL / GLES on a context whose clip control is the default, as a porter's host would.
struct PlainGlRun {
  bool drawn_with_front_culled = true;
  float worst = 1e9f;  // largest |colour - D3D9's texture coordinate| over the target
};

PlainGlRun draw_target_gradient(const rt::Gl& gl, fx::Target target, GLenum internal_format) {
  PlainGlRun run;
  fx::CompileOptions options;
  options.translate.use_cache = false;
  auto result = fx::compile_effect_source("gradient.fx", kGradient, options);
  EXPECT_TRUE(result->ok()) << result->format_diagnostics();
  if (!result->ok()) return run;
  const fx::PassProgram& pass = *result->techniques.at(0).passes.at(0);
  std::string error;
  auto vs = fx::cross_compile(pass.vertex, target, error);
  auto ps = vs ? fx::cross_compile(pass.pixel, target, error) : std::nullopt;
  EXPECT_TRUE(ps) << error;
  if (!ps) return run;
  GLuint program = gl.CreateProgram();
  for (const auto& [stage, text] :
       {std::pair{GL_VERTEX_SHADER, vs->text}, {GL_FRAGMENT_SHADER, ps->text}}) {
    GLuint shader = gl.CreateShader(GLenum(stage));
    const char* source = text.c_str();
    gl.ShaderSource(shader, 1, &source, nullptr);
    gl.CompileShader(shader);
    GLint ok = 0;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    EXPECT_TRUE(ok) << text;
    gl.AttachShader(program, shader);
    gl.DeleteShader(shader);
  }
  gl.LinkProgram(program);
  GLint linked = 0;
  gl.GetProgramiv(program, GL_LINK_STATUS, &linked);
  EXPECT_TRUE(linked);
  // No binding layouts in these versions: the host binds the blocks by name (the file says so).
  const float vs_block[4] = {float(kW), float(kH), 1.0f / kW, 1.0f / kH};  // fx9_RenderTargetSize
  const float ps_block[4] = {0, 0, 0, 0};                                  // fx9_AlphaTest: off
  GLuint blocks[2];
  gl.GenBuffers(2, blocks);
  const char* names[2] = {"fx9_VSGlobals", "fx9_PSGlobals"};
  for (GLuint i = 0; i < 2; ++i) {
    gl.BindBuffer(GL_UNIFORM_BUFFER, blocks[i]);
    gl.BufferData(GL_UNIFORM_BUFFER, 16, i == 0 ? vs_block : ps_block, GL_STATIC_DRAW);
    GLuint index = gl.GetUniformBlockIndex(program, names[i]);
    EXPECT_NE(index, GL_INVALID_INDEX) << names[i];
    gl.UniformBlockBinding(program, index, i);
    gl.BindBufferBase(GL_UNIFORM_BUFFER, i, blocks[i]);
  }
  // D3D9's full-screen quad in clip space, texture coordinates 0..1 from the top left; as a strip
  // TL, TR, BL, BR: clockwise on D3D9's screen, so front faces.
  const float quad[4][6] = {
      {-1, 1, 0, 1, 0, 0}, {1, 1, 0, 1, 1, 0}, {-1, -1, 0, 1, 0, 1}, {1, -1, 0, 1, 1, 1}};
  GLuint vao = 0, vbo = 0;
  gl.GenVertexArrays(1, &vao);
  gl.BindVertexArray(vao);
  gl.GenBuffers(1, &vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.BufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
  GLint position = gl.GetAttribLocation(program, "a_POSITION0");
  GLint uv = gl.GetAttribLocation(program, "a_TEXCOORD0");
  EXPECT_GE(position, 0);
  EXPECT_GE(uv, 0);
  gl.VertexAttribPointer(GLuint(position), 4, GL_FLOAT, GL_FALSE, 24, nullptr);
  gl.VertexAttribPointer(GLuint(uv), 2, GL_FLOAT, GL_FALSE, 24, reinterpret_cast<void*>(16));
  gl.EnableVertexAttribArray(GLuint(position));
  gl.EnableVertexAttribArray(GLuint(uv));

  const bool bytes = internal_format == GL_RGBA8;
  GLuint texture = 0, fbo = 0;
  gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), kW, kH, 0, GL_RGBA,
                bytes ? GL_UNSIGNED_BYTE : GL_FLOAT, nullptr);
  gl.GenFramebuffers(1, &fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  const GLenum attachment = GL_COLOR_ATTACHMENT0;
  gl.DrawBuffers(1, &attachment);
  EXPECT_EQ(gl.CheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  for (GLenum cap : {GL_SCISSOR_TEST, GL_BLEND, GL_DEPTH_TEST}) gl.Disable(cap);
  gl.ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.Viewport(0, 0, kW, kH);
  gl.UseProgram(program);
  gl.Enable(GL_CULL_FACE);
  gl.FrontFace(GL_CCW);
  std::vector<float> pixels(size_t(kW) * kH * 4);
  std::vector<uint8_t> raw(size_t(kW) * kH * 4);
  auto draw = [&](GLenum culled) {
    gl.CullFace(culled);
    gl.ClearColor(bytes ? 1.0f : -1.0f, 1.0f, 1.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    if (bytes) {
      gl.ReadPixels(0, 0, kW, kH, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
      for (size_t i = 0; i < raw.size(); ++i) pixels[i] = raw[i] / 255.0f;
    } else {
      gl.ReadPixels(0, 0, kW, kH, GL_RGBA, GL_FLOAT, pixels.data());
    }
  };
  draw(GL_FRONT);  // D3D9's front faces culled: the clear colour stays
  run.drawn_with_front_culled = pixels[0] != (bytes ? 1.0f : -1.0f);
  draw(GL_BACK);  // D3D9's default culling (counter-clockwise): the quad is drawn
  // D3D9 draws the -1..1 quad with pixel i at coordinate i / size (the half-pixel offset the
  // vertex epilogue reproduces); memory row 0 is the top row.
  run.worst = 0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = 0; x < kW; ++x) {
      const float* p = &pixels[(size_t(y) * kW + x) * 4];
      run.worst =
          std::max({run.worst, std::abs(p[0] - float(x) / kW), std::abs(p[1] - float(y) / kH)});
    }
  GLuint buffers[3] = {blocks[0], blocks[1], vbo};
  gl.DeleteBuffers(3, buffers);
  gl.DeleteVertexArrays(1, &vao);
  gl.DeleteFramebuffers(1, &fbo);
  gl.DeleteTextures(1, &texture);
  gl.DeleteProgram(program);
  return run;
}

TEST_F(ApplicationContext, Glsl330OutputDrawsD3D9sPictureWithoutClipControl) {
  GLint origin = 0;
  gl_.GetIntegerv(GL_CLIP_ORIGIN, &origin);
  ASSERT_EQ(origin, GLint(GL_LOWER_LEFT));  // no D3D9 conventions from the context
  PlainGlRun run = draw_target_gradient(gl_, fx::Target::Glsl330, GL_RGBA32F);
  EXPECT_FALSE(run.drawn_with_front_culled);
  EXPECT_LT(run.worst, 1e-4f);  // float target: float rounding only
}

// The same for --target es300 on a GLES 3.0 context (Mesa's EGL, surfaceless): the WebGL 2 path.
TEST(GlesContext, Es300OutputDrawsD3D9sPicture) {
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  ASSERT_TRUE(get_platform_display);
  EGLDisplay display =
      get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  ASSERT_NE(display, EGL_NO_DISPLAY);
  ASSERT_TRUE(eglInitialize(display, nullptr, nullptr));
  ASSERT_TRUE(eglBindAPI(EGL_OPENGL_ES_API));
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0,
                                    EGL_NONE};
  // No config: surfaceless, everything renders into FBOs (EGL_KHR_no_config_context).
  EGLContext context =
      eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attribs);
  ASSERT_NE(context, EGL_NO_CONTEXT);
  ASSERT_TRUE(eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context));
  rt::Gl gl;
  gl.load([](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); });
  // (GLES lacks some 4.5 entry points rt::Gl lists; the ones used here are all in ES 3.0.)
  const char* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  ASSERT_TRUE(version && std::string(version).rfind("OpenGL ES 3", 0) == 0) << version;
  PlainGlRun run = draw_target_gradient(gl, fx::Target::Es300, GL_RGBA8);
  EXPECT_FALSE(run.drawn_with_front_culled);
  EXPECT_LE(run.worst, 0.5f / 255.0f + 1e-6f);  // 8-bit target: rounding to the nearest level
  eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, context);
  eglBindAPI(EGL_OPENGL_API);  // the thread's API back to desktop GL for later EGL devices
}

}  // namespace
