#include "runtime/renderer.h"

#include <cmath>
#include <cstring>

#include "d3d9_decode.h"
#include "fx/states.h"

namespace rt {

namespace {
// D3DRENDERSTATETYPE values used here.
enum : uint32_t {
  RS_ZENABLE = 7,
  RS_FILLMODE = 8,
  RS_ZWRITEENABLE = 14,
  RS_SRCBLEND = 19,
  RS_DESTBLEND = 20,
  RS_CULLMODE = 22,
  RS_ZFUNC = 23,
  RS_DITHERENABLE = 26,
  RS_ALPHABLENDENABLE = 27,
  RS_STENCILENABLE = 52,
  RS_STENCILFAIL = 53,
  RS_STENCILZFAIL = 54,
  RS_STENCILPASS = 55,
  RS_STENCILFUNC = 56,
  RS_STENCILREF = 57,
  RS_STENCILMASK = 58,
  RS_STENCILWRITEMASK = 59,
  RS_MULTISAMPLEANTIALIAS = 161,
  RS_MULTISAMPLEMASK = 162,
  RS_COLORWRITEENABLE = 168,
  RS_BLENDOP = 171,
  RS_SCISSORTESTENABLE = 174,
  RS_SLOPESCALEDEPTHBIAS = 175,
  RS_ANTIALIASEDLINEENABLE = 176,
  RS_TWOSIDEDSTENCILMODE = 185,
  RS_CCW_STENCILFAIL = 186,
  RS_CCW_STENCILZFAIL = 187,
  RS_CCW_STENCILPASS = 188,
  RS_CCW_STENCILFUNC = 189,
  RS_COLORWRITEENABLE1 = 190,
  RS_BLENDFACTOR = 193,
  RS_SRGBWRITEENABLE = 194,
  RS_DEPTHBIAS = 195,
  RS_SEPARATEALPHABLENDENABLE = 206,
  RS_SRCBLENDALPHA = 207,
  RS_DESTBLENDALPHA = 208,
  RS_BLENDOPALPHA = 209,
};
}  // namespace

RenderStates::RenderStates() {
  for (const fx::StateInfo& s : fx::render_states()) values_.at(s.d3d_id) = s.default_value;
}

float RenderStates::get_float(uint32_t id) const {
  float f;
  uint32_t v = get(id);
  std::memcpy(&f, &v, 4);
  return f;
}

std::optional<ScopedGlState> Renderer::keep_application_state() const {
  return keep_gl_state_if(!device_.owns_context() && holding_gl_ == 0, gl());
}

void Renderer::reclaim_gl() {
  gl().ClipControl(GL_UPPER_LEFT, GL_ZERO_TO_ONE);
  // ShadeMode = FLAT takes the first vertex's colours in D3D9 (flat varyings read it).
  gl().ProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
  bind_framebuffer();
  apply_viewport(viewport_);
  apply_scissor_rect(scissor_.left, scissor_.top, scissor_.right, scissor_.bottom);
  invalidate_gl_state();
}

Renderer::Renderer(Device& device) : device_(device) {
  auto kept = keep_application_state();
  const Gl& g = gl();
  g.GenFramebuffers(1, &fbo_);
  g.GenVertexArrays(1, &vao_);
  g.GenBuffers(1, &vbo_);
  g.BindVertexArray(vao_);
  g.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  g.BufferData(GL_ARRAY_BUFFER, 4 * 6 * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
  g.BindVertexArray(0);
}

Renderer::~Renderer() {
  const Gl& g = gl();
  g.DeleteFramebuffers(1, &fbo_);
  if (depth_rb_) g.DeleteRenderbuffers(1, &depth_rb_);
  g.DeleteVertexArrays(1, &vao_);
  g.DeleteBuffers(1, &vbo_);
}

void Renderer::bind_framebuffer() {
  const Gl& g = gl();
  g.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  GLenum bufs[4];
  for (uint32_t i = 0; i < 4; ++i) {
    Texture* t = targets_[i];
    g.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D, t ? t->id() : 0,
                           0);
    bufs[i] = t ? GL_COLOR_ATTACHMENT0 + i : GL_NONE;
  }
  g.DrawBuffers(4, bufs);
  g.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_rb_);
}

std::string Renderer::set_render_target(uint32_t index, Texture* target) {
  auto kept = keep_application_state();
  if (index >= 4) return "render target index " + std::to_string(index) + " is not 0..3";
  if (target && target->type() != TextureType::Tex2D) return "a render target must be a 2D texture";
  if (index == 0 && !target) return "render target 0 cannot be removed";
  targets_[index] = target;
  bind_framebuffer();
  invalidate_gl_state();  // the alpha write mask depends on the target's format
  if (index == 0) set_viewport({0, 0, target->width(), target->height(), 0.0f, 1.0f});
  return "";
}

std::string Renderer::set_depth_stencil(uint32_t width, uint32_t height) {
  auto kept = keep_application_state();
  const Gl& g = gl();
  if (depth_rb_) g.DeleteRenderbuffers(1, &depth_rb_);
  depth_rb_ = 0;
  depth_w_ = width;
  depth_h_ = height;
  if (width && height) {
    g.GenRenderbuffers(1, &depth_rb_);
    g.BindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
    g.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, GLsizei(width), GLsizei(height));
    g.BindRenderbuffer(GL_RENDERBUFFER, 0);
  }
  bind_framebuffer();
  invalidate_gl_state();  // depth and stencil tests depend on the buffer being there
  return take_gl_errors(g);
}

std::string Renderer::check_framebuffer() {
  bind_framebuffer();
  GLenum s = gl().CheckFramebufferStatus(GL_FRAMEBUFFER);
  if (s == GL_FRAMEBUFFER_COMPLETE) return "";
  return "the render target set is not usable (framebuffer status 0x" + std::to_string(s) + ")";
}

void Renderer::set_viewport(const Viewport& v) {
  auto kept = keep_application_state();
  apply_viewport(v);
}

void Renderer::apply_viewport(const Viewport& v) {
  viewport_ = v;
  // With GL_UPPER_LEFT the window origin is the top-left corner, as D3D9's viewport X, Y.
  gl().Viewport(GLint(v.x), GLint(v.y), GLsizei(v.width), GLsizei(v.height));
  gl().DepthRange(v.min_z, v.max_z);
}

void Renderer::set_scissor_rect(uint32_t left, uint32_t top, uint32_t right, uint32_t bottom) {
  auto kept = keep_application_state();
  apply_scissor_rect(left, top, right, bottom);
}

void Renderer::apply_scissor_rect(uint32_t left, uint32_t top, uint32_t right, uint32_t bottom) {
  scissor_ = {left, top, right, bottom};
  gl().Scissor(GLint(left), GLint(top), GLsizei(right > left ? right - left : 0),
               GLsizei(bottom > top ? bottom - top : 0));
}

void Renderer::clear(uint32_t flags, uint32_t color, float z, uint32_t stencil) {
  clear_float(flags, DecodeColor(color), z, stencil);
}

void Renderer::clear_float(uint32_t flags, const std::array<float, 4>& color, float z,
                           uint32_t stencil) {
  auto kept = keep_application_state();
  const Gl& g = gl();
  g.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  // D3D9 clears the viewport rectangle (and the scissor rect when scissoring is on), ignoring
  // the colour write mask.
  g.Enable(GL_SCISSOR_TEST);
  if (states_.get(RS_SCISSORTESTENABLE)) {
    g.Scissor(GLint(std::max(scissor_.left, viewport_.x)),
              GLint(std::max(scissor_.top, viewport_.y)),
              GLsizei(std::min(scissor_.right, viewport_.x + viewport_.width) -
                      std::max(scissor_.left, viewport_.x)),
              GLsizei(std::min(scissor_.bottom, viewport_.y + viewport_.height) -
                      std::max(scissor_.top, viewport_.y)));
  } else {
    g.Scissor(GLint(viewport_.x), GLint(viewport_.y), GLsizei(viewport_.width),
              GLsizei(viewport_.height));
  }
  GLbitfield mask = 0;
  if (flags & kClearTarget) {
    for (GLuint i = 0; i < 4; ++i) g.ColorMaski(i, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    g.ClearColor(color[0], color[1], color[2], color[3]);
    mask |= GL_COLOR_BUFFER_BIT;
  }
  if ((flags & kClearTarget) && x_alpha_targets()) {
    // X8R8G8B8 targets hold alpha 1 whatever the clear colour says (see apply_states).
    g.Clear(GL_COLOR_BUFFER_BIT);
    mask &= ~GLbitfield(GL_COLOR_BUFFER_BIT);
    for (GLuint i = 0; i < 4; ++i) g.ColorMaski(i, GL_FALSE, GL_FALSE, GL_FALSE, x_alpha_target(i));
    g.ClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    g.Clear(GL_COLOR_BUFFER_BIT);
  }
  if ((flags & kClearZBuffer) && depth_rb_) {
    g.DepthMask(GL_TRUE);
    g.ClearDepth(z);
    mask |= GL_DEPTH_BUFFER_BIT;
  }
  if ((flags & kClearStencil) && depth_rb_) {
    g.StencilMaskSeparate(GL_FRONT_AND_BACK, 0xffffffffu);
    g.ClearStencil(GLint(stencil));
    mask |= GL_STENCIL_BUFFER_BIT;
  }
  g.Clear(mask);
  set_scissor_rect(scissor_.left, scissor_.top, scissor_.right, scissor_.bottom);
  invalidate_gl_state();  // Clear changed the masks and the scissor test
  apply_states();
}

void Renderer::apply_states() {
  const Gl& g = gl();
  const RenderStates& s = states_;
  g.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  if (applied_valid_ && applied_ == states_) return;
  applied_ = states_;
  applied_valid_ = true;
  bool has_depth = depth_rb_ != 0;
  // Depth: D3D9 with no depth buffer neither tests nor writes.
  if (has_depth && s.get(RS_ZENABLE))
    g.Enable(GL_DEPTH_TEST);
  else
    g.Disable(GL_DEPTH_TEST);
  g.DepthMask(s.get(RS_ZWRITEENABLE) ? GL_TRUE : GL_FALSE);
  g.DepthFunc(DecodeCompare(s.get(RS_ZFUNC)));
  g.PolygonMode(GL_FRONT_AND_BACK, DecodeFillMode(s.get(RS_FILLMODE)));
  // Winding: D3D9 calls clockwise-on-screen triangles front faces; with GL_UPPER_LEFT GL's
  // orientation is computed in the same y-down window space (verified by the culling tests).
  g.FrontFace(GL_CW);
  switch (s.get(RS_CULLMODE)) {
    case 1:
      g.Disable(GL_CULL_FACE);
      break;
    case 2:  // cull clockwise = cull front
      g.Enable(GL_CULL_FACE);
      g.CullFace(GL_FRONT);
      break;
    default:  // CCW: cull counter-clockwise = cull back
      g.Enable(GL_CULL_FACE);
      g.CullFace(GL_BACK);
      break;
  }
  // Blending.
  if (s.get(RS_ALPHABLENDENABLE))
    g.Enable(GL_BLEND);
  else
    g.Disable(GL_BLEND);
  auto factors = [](uint32_t src, uint32_t dst, GLenum& gs, GLenum& gd) {
    gs = DecodeBlend(src);
    gd = DecodeBlend(dst);
    if (src == 12) gd = GL_ONE_MINUS_SRC_ALPHA;  // BOTHSRCALPHA
    if (src == 13) gd = GL_SRC_ALPHA;            // BOTHINVSRCALPHA
  };
  GLenum cs, cd, as, ad;
  factors(s.get(RS_SRCBLEND), s.get(RS_DESTBLEND), cs, cd);
  GLenum cop = DecodeBlendOp(s.get(RS_BLENDOP)), aop = cop;
  if (s.get(RS_SEPARATEALPHABLENDENABLE)) {
    factors(s.get(RS_SRCBLENDALPHA), s.get(RS_DESTBLENDALPHA), as, ad);
    aop = DecodeBlendOp(s.get(RS_BLENDOPALPHA));
  } else {
    as = cs;
    ad = cd;
  }
  g.BlendFuncSeparate(cs, cd, as, ad);
  g.BlendEquationSeparate(cop, aop);
  auto bf = DecodeColor(s.get(RS_BLENDFACTOR));
  g.BlendColor(bf[0], bf[1], bf[2], bf[3]);
  // Colour writes per target.
  const uint32_t cw[4] = {s.get(RS_COLORWRITEENABLE), s.get(RS_COLORWRITEENABLE1),
                          s.get(RS_COLORWRITEENABLE1 + 1), s.get(RS_COLORWRITEENABLE1 + 2)};
  // A target without alpha (X8R8G8B8) keeps the alpha 1 its clear wrote, so DESTALPHA blending
  // reads 1 there, as the drivers do (issue 20).
  for (GLuint i = 0; i < 4; ++i)
    g.ColorMaski(i, (cw[i] & 1) != 0, (cw[i] & 2) != 0, (cw[i] & 4) != 0, (cw[i] & 8) != 0 && !x_alpha_target(i));
  // Stencil: clockwise (GL front) faces use the plain ops, counter-clockwise ones the CCW_ ops
  // when two-sided stencil is on.
  if (has_depth && s.get(RS_STENCILENABLE))
    g.Enable(GL_STENCIL_TEST);
  else
    g.Disable(GL_STENCIL_TEST);
  GLint ref = GLint(s.get(RS_STENCILREF));
  GLuint mask = s.get(RS_STENCILMASK);
  bool two_sided = s.get(RS_TWOSIDEDSTENCILMODE) != 0;
  g.StencilFuncSeparate(GL_FRONT, DecodeCompare(s.get(RS_STENCILFUNC)), ref, mask);
  g.StencilOpSeparate(GL_FRONT, DecodeStencilOp(s.get(RS_STENCILFAIL)),
                      DecodeStencilOp(s.get(RS_STENCILZFAIL)),
                      DecodeStencilOp(s.get(RS_STENCILPASS)));
  uint32_t bf_func = two_sided ? RS_CCW_STENCILFUNC : RS_STENCILFUNC;
  g.StencilFuncSeparate(GL_BACK, DecodeCompare(s.get(bf_func)), ref, mask);
  g.StencilOpSeparate(GL_BACK,
                      DecodeStencilOp(s.get(two_sided ? RS_CCW_STENCILFAIL : RS_STENCILFAIL)),
                      DecodeStencilOp(s.get(two_sided ? RS_CCW_STENCILZFAIL : RS_STENCILZFAIL)),
                      DecodeStencilOp(s.get(two_sided ? RS_CCW_STENCILPASS : RS_STENCILPASS)));
  g.StencilMaskSeparate(GL_FRONT_AND_BACK, s.get(RS_STENCILWRITEMASK));
  if (s.get(RS_SCISSORTESTENABLE))
    g.Enable(GL_SCISSOR_TEST);
  else
    g.Disable(GL_SCISSOR_TEST);
  // Depth bias: D3D9 gives it in normalized depth units; GL's units are 1/2^24 for D24.
  float bias = s.get_float(RS_DEPTHBIAS), slope = s.get_float(RS_SLOPESCALEDEPTHBIAS);
  if (bias != 0.0f || slope != 0.0f) {
    g.Enable(GL_POLYGON_OFFSET_FILL);
    g.PolygonOffset(slope, bias * float((1 << 24) - 1));
  } else {
    g.Disable(GL_POLYGON_OFFSET_FILL);
  }
  if (s.get(RS_SRGBWRITEENABLE))
    g.Enable(GL_FRAMEBUFFER_SRGB);
  else
    g.Disable(GL_FRAMEBUFFER_SRGB);
  if (s.get(RS_DITHERENABLE))
    g.Enable(GL_DITHER);
  else
    g.Disable(GL_DITHER);
  if (s.get(RS_MULTISAMPLEANTIALIAS))
    g.Enable(GL_MULTISAMPLE);
  else
    g.Disable(GL_MULTISAMPLE);
  if (s.get(RS_ANTIALIASEDLINEENABLE))
    g.Enable(GL_LINE_SMOOTH);
  else
    g.Disable(GL_LINE_SMOOTH);
  if (s.get(RS_MULTISAMPLEMASK) != 0xffffffffu) {
    g.Enable(GL_SAMPLE_MASK);
    g.SampleMaski(0, s.get(RS_MULTISAMPLEMASK));
  } else {
    g.Disable(GL_SAMPLE_MASK);
  }
}

std::string Renderer::present(const Texture& image, uint32_t x, uint32_t y,
                              uint32_t window_height) {
  return blit_window(image, x, y, window_height, true);
}

std::string Renderer::capture_window(Texture& image, uint32_t x, uint32_t y,
                                     uint32_t window_height) {
  return blit_window(image, x, y, window_height, false);
}

std::string Renderer::blit_window(const Texture& image, uint32_t x, uint32_t y,
                                  uint32_t window_height, bool to_window) {
  if (image.type() != TextureType::Tex2D) return "only a 2D texture goes to or from the window";
  if (y + image.height() > window_height)
    return "the image (" + std::to_string(image.height()) + " rows from row " + std::to_string(y) +
           ") does not fit the window's " + std::to_string(window_height) + " rows";
  auto kept = keep_application_state();
  const Gl& g = gl();
  GLuint fbo = 0;
  g.GenFramebuffers(1, &fbo);
  g.BindFramebuffer(to_window ? GL_READ_FRAMEBUFFER : GL_DRAW_FRAMEBUFFER, fbo);
  g.FramebufferTexture2D(to_window ? GL_READ_FRAMEBUFFER : GL_DRAW_FRAMEBUFFER,
                         GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, image.id(), 0);
  g.BindFramebuffer(to_window ? GL_DRAW_FRAMEBUFFER : GL_READ_FRAMEBUFFER, 0);
  if (to_window) {
    g.ReadBuffer(GL_COLOR_ATTACHMENT0);
  } else {
    const GLenum attachment = GL_COLOR_ATTACHMENT0;
    g.DrawBuffers(1, &attachment);
  }
  // Bytes as they are (fx9's 8-bit textures are sRGB-capable storage, read raw by default); no
  // scissor or masks in a blit's way.
  g.Disable(GL_FRAMEBUFFER_SRGB);
  g.Disable(GL_SCISSOR_TEST);
  g.ColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // Texture row 0 is the top row; the window's row 0 is its bottom: swapped ends flip.
  const GLint w = GLint(image.width()), h = GLint(image.height());
  const GLint x0 = GLint(x), top = GLint(window_height - y), bottom = top - h;
  if (to_window)
    g.BlitFramebuffer(0, 0, w, h, x0, top, x0 + w, bottom, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  else
    g.BlitFramebuffer(x0, top, x0 + w, bottom, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  g.DeleteFramebuffers(1, &fbo);
  invalidate_gl_state();
  if (!kept) {  // fx9's own context: back to its framebuffer and raster state
    bind_framebuffer();
    apply_states();
  }
  return take_gl_errors(g);
}

Image Renderer::read_target(uint32_t index) {
  auto kept = keep_application_state();
  Texture* t = targets_.at(index);
  if (!t) return {};
  const Gl& g = gl();
  g.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  g.ReadBuffer(GL_COLOR_ATTACHMENT0 + index);
  const FormatInfo& fi = decode_format(t->format());
  Image out(t->width(), t->height(), fi.channels);
  g.PixelStorei(GL_PACK_ALIGNMENT, 1);
  g.ReadPixels(0, 0, GLsizei(t->width()), GLsizei(t->height()), fi.format, GL_FLOAT,
               out.data.data());
  return out;
}

std::string Renderer::set_transform(uint32_t state, const float matrix[16]) {
  if (!(state == 2 || state == 3 || (state >= 16 && state <= 23) || (state >= 256 && state <= 259)))
    return "SetTransform: state " + std::to_string(state) +
           " is not D3DTS_VIEW, D3DTS_PROJECTION, D3DTS_TEXTURE0..7 or D3DTS_WORLDMATRIX(0..3)";
  std::copy(matrix, matrix + 16, transforms_[state].begin());
  return "";
}

const std::array<float, 16>& Renderer::transform(uint32_t state) const {
  static const std::array<float, 16> kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  auto it = transforms_.find(state);
  return it == transforms_.end() ? kIdentity : it->second;
}

std::string Renderer::set_texture(uint32_t stage, Texture* texture) {
  if (stage >= textures_.size())
    return "SetTexture: stage " + std::to_string(stage) + " is out of range 0..15";
  textures_[stage] = texture;
  return "";
}

namespace {

template <typename Reg, typename Value, size_t N>
std::string set_registers(const char* call, std::array<Reg, N>& regs,
                          std::array<uint64_t, N>& stamps, uint32_t start, uint32_t count,
                          uint64_t stamp, const Value& write) {
  if (uint64_t(start) + count > N)
    return std::string(call) + ": registers " + std::to_string(start) + ".." +
           std::to_string(uint64_t(start) + count - 1) + " are out of range 0.." +
           std::to_string(N - 1);
  for (uint32_t r = 0; r < count; ++r) {
    write(regs[start + r], r);
    stamps[start + r] = stamp;
  }
  return "";
}

}  // namespace

std::string Renderer::set_shader_constant_f(ShaderStage stage, uint32_t start, const float* data,
                                            uint32_t count) {
  ShaderConstants& c = stage == ShaderStage::Vertex ? vs_constants_ : ps_constants_;
  return set_registers("SetShaderConstantF", c.f, c.f_stamp, start, count, next_stamp(),
                       [&](std::array<float, 4>& reg, uint32_t r) {
                         for (int k = 0; k < 4; ++k) reg[size_t(k)] = data[r * 4 + uint32_t(k)];
                       });
}

std::string Renderer::set_shader_constant_i(ShaderStage stage, uint32_t start,
                                            const int32_t* data, uint32_t count) {
  ShaderConstants& c = stage == ShaderStage::Vertex ? vs_constants_ : ps_constants_;
  return set_registers("SetShaderConstantI", c.i, c.i_stamp, start, count, next_stamp(),
                       [&](std::array<int32_t, 4>& reg, uint32_t r) {
                         for (int k = 0; k < 4; ++k) reg[size_t(k)] = data[r * 4 + uint32_t(k)];
                       });
}

std::string Renderer::set_shader_constant_b(ShaderStage stage, uint32_t start, const bool* data,
                                            uint32_t count) {
  ShaderConstants& c = stage == ShaderStage::Vertex ? vs_constants_ : ps_constants_;
  return set_registers("SetShaderConstantB", c.b, c.b_stamp, start, count, next_stamp(),
                       [&](bool& reg, uint32_t r) { reg = data[r]; });
}

}  // namespace rt
