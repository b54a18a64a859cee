#include "vision/gl_rectifier.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace vision {

namespace {

// A full-screen triangle from gl_VertexID; pixel (x, y) of the target is gl_FragCoord - 0.5 with
// row 0 first in memory, which is how the images are uploaded and read back (no flip anywhere).
const char* kVertexShader = R"(#version 450 core
void main() {
  vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  gl_Position = vec4(corner, 0.0, 1.0);
}
)";

// The same formulas as rectify.fx's ps_undistortRectify and undistort.fx's distortPixel.
const char* kFragmentShader = R"(#version 450 core
layout(std140, binding = 0) uniform Camera {
  vec4 h0, h1, h2;      // rectified -> original ideal pixel, columns (q = H * p)
  vec4 K;               // fx, fy, cx, cy
  vec4 radial;          // k1, k2, k3
  vec4 tangentialSize;  // p1, p2, width, height
};
layout(binding = 0) uniform sampler2D raw;
layout(location = 0) out vec4 color;
void main() {
  vec3 q = mat3(h0.xyz, h1.xyz, h2.xyz) * vec3(gl_FragCoord.xy - 0.5, 1.0);
  vec2 mu = (q.xy / q.z - K.zw) / K.xy;
  float r2 = dot(mu, mu);
  float radialFactor = 1.0 + r2 * (radial.x + r2 * (radial.y + r2 * radial.z));
  vec2 p = tangentialSize.xy;
  vec2 tangential = vec2(2.0 * p.x * mu.x * mu.y + p.y * (r2 + 2.0 * mu.x * mu.x),
                         p.x * (r2 + 2.0 * mu.y * mu.y) + 2.0 * p.y * mu.x * mu.y);
  vec2 source = (mu * radialFactor + tangential) * K.xy + K.zw;
  color = vec4(texture(raw, (source + 0.5) / tangentialSize.zw).rgb, 1.0);
}
)";

std::string compile(const rt::Gl& gl, GLenum stage, const char* source, GLuint& shader) {
  shader = gl.CreateShader(stage);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return "";
  char log[2048] = {};
  gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
  return std::string("hand-written GL shader: ") + log;
}

}  // namespace

std::unique_ptr<GlRectifier> GlRectifier::create(rt::Device& device,
                                                 const hostmath::StereoCalibrationFile& calibration,
                                                 std::string& error) {
  const rt::Gl& gl = device.gl();
  std::unique_ptr<GlRectifier> r(new GlRectifier(device));
  r->width_ = uint32_t(calibration.stereo.first.size.width);
  r->height_ = uint32_t(calibration.stereo.first.size.height);
  GLuint vs = 0, fs = 0;
  error = compile(gl, GL_VERTEX_SHADER, kVertexShader, vs);
  if (error.empty()) error = compile(gl, GL_FRAGMENT_SHADER, kFragmentShader, fs);
  if (error.empty()) {
    r->program_ = gl.CreateProgram();
    gl.AttachShader(r->program_, vs);
    gl.AttachShader(r->program_, fs);
    gl.LinkProgram(r->program_);
    GLint ok = 0;
    gl.GetProgramiv(r->program_, GL_LINK_STATUS, &ok);
    if (!ok) error = "hand-written GL program does not link";
  }
  if (vs) gl.DeleteShader(vs);
  if (fs) gl.DeleteShader(fs);
  if (!error.empty()) return nullptr;

  gl.GenVertexArrays(1, &r->vao_);
  gl.GenTextures(2, r->raw_.data());
  gl.GenTextures(2, r->target_.data());
  gl.GenFramebuffers(2, r->framebuffer_.data());
  gl.GenBuffers(2, r->uniforms_.data());
  for (int k = 0; k < 2; ++k) {
    // The raw image samples as rectify.fx's linearBorderSampler: bilinear, black border.
    gl.BindTexture(GL_TEXTURE_2D, r->raw_[k]);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    gl.BindTexture(GL_TEXTURE_2D, r->target_[k]);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, GLsizei(r->width_), GLsizei(r->height_), 0, GL_RGBA,
                  GL_UNSIGNED_BYTE, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, r->framebuffer_[k]);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, r->target_[k], 0);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      error = "hand-written GL framebuffer is incomplete";
      return nullptr;
    }

    const auto& cam = k == 0 ? calibration.stereo.first : calibration.stereo.second;
    hostmath::Mat3 H = k == 0 ? calibration.rectification.rectified_to_original1()
                              : calibration.rectification.rectified_to_original2();
    float block[24] = {};
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row) block[4 * col + row] = float(H(row, col));
    const float rest[12] = {float(cam.K(0, 0)),       float(cam.K(1, 1)),
                            float(cam.K(0, 2)),       float(cam.K(1, 2)),
                            float(cam.distortion.k1), float(cam.distortion.k2),
                            float(cam.distortion.k3), 0.0f,
                            float(cam.distortion.p1), float(cam.distortion.p2),
                            float(r->width_),         float(r->height_)};
    std::copy(rest, rest + 12, block + 12);
    gl.BindBuffer(GL_UNIFORM_BUFFER, r->uniforms_[k]);
    gl.BufferData(GL_UNIFORM_BUFFER, sizeof block, block, GL_STATIC_DRAW);
  }
  gl.BindBuffer(GL_UNIFORM_BUFFER, 0);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  error = rt::take_gl_errors(gl);
  if (!error.empty()) return nullptr;
  return r;
}

GlRectifier::~GlRectifier() {
  const rt::Gl& gl = device_.gl();
  gl.DeleteProgram(program_);
  gl.DeleteVertexArrays(1, &vao_);
  gl.DeleteTextures(2, raw_.data());
  gl.DeleteTextures(2, target_.data());
  gl.DeleteFramebuffers(2, framebuffer_.data());
  gl.DeleteBuffers(2, uniforms_.data());
}

void GlRectifier::upload(int camera, const rt::Image& raw) {
  const rt::Gl& gl = device_.gl();
  rt::Image rgba = raw.with_channels(4);
  std::vector<uint8_t> bytes(rgba.data.size());
  std::transform(rgba.data.begin(), rgba.data.end(), bytes.begin(),
                 [](float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); });
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.BindTexture(GL_TEXTURE_2D, raw_[size_t(camera)]);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, GLsizei(raw.width), GLsizei(raw.height), 0, GL_RGBA,
                GL_UNSIGNED_BYTE, bytes.data());
  gl.BindTexture(GL_TEXTURE_2D, 0);
}

std::string GlRectifier::render(int camera) {
  const rt::Gl& gl = device_.gl();
  const size_t k = size_t(camera);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_[k]);
  const GLenum attachment = GL_COLOR_ATTACHMENT0;
  gl.DrawBuffers(1, &attachment);
  gl.Viewport(0, 0, GLsizei(width_), GLsizei(height_));
  // Whatever an earlier draw left: no blending, tests, culling or masks.
  for (GLenum cap : {GL_BLEND, GL_DEPTH_TEST, GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_CULL_FACE})
    gl.Disable(cap);
  gl.ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  gl.UseProgram(program_);
  gl.BindBufferBase(GL_UNIFORM_BUFFER, 0, uniforms_[k]);
  gl.ActiveTexture(GL_TEXTURE0);
  gl.BindTexture(GL_TEXTURE_2D, raw_[k]);
  gl.BindSampler(0, 0);  // a sampler object left on unit 0 would override the texture's own
  gl.BindVertexArray(vao_);
  gl.DrawArrays(GL_TRIANGLES, 0, 3);
  return rt::take_gl_errors(gl);
}

rt::Image GlRectifier::read_back(int camera) {
  const rt::Gl& gl = device_.gl();
  std::vector<uint8_t> bytes(size_t(width_) * height_ * 4);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_[size_t(camera)]);
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, GLsizei(width_), GLsizei(height_), GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  rt::Image out(width_, height_, 3);
  for (size_t i = 0; i < size_t(width_) * height_; ++i)
    for (size_t c = 0; c < 3; ++c) out.data[i * 3 + c] = bytes[i * 4 + c] / 255.0f;
  return out;
}

}  // namespace vision
