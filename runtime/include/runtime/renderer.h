// The device-level state an effect draws with, modelled on IDirect3DDevice9: render targets
// (COLOR0..3), a depth-stencil buffer, the viewport, the scissor rect, the render-state block,
// Clear, and a screen quad with D3D9's texel mapping.
#pragma once

#include <array>
#include <map>
#include <cstdint>
#include <string>
#include <vector>

#include <optional>

#include "runtime/device.h"
#include "runtime/gl_state.h"
#include "runtime/texture.h"

namespace rt {

struct Viewport {  // D3DVIEWPORT9
  uint32_t x = 0, y = 0, width = 0, height = 0;
  float min_z = 0.0f, max_z = 1.0f;
};

// D3D9 render states by D3DRENDERSTATETYPE, floats stored as their bits (as D3D9 does).
class RenderStates {
 public:
  RenderStates();  // D3D9's defaults
  uint32_t get(uint32_t id) const { return values_.at(id); }
  float get_float(uint32_t id) const;
  void set(uint32_t id, uint32_t v) { values_.at(id) = v; }
  bool operator==(const RenderStates&) const = default;

 private:
  std::array<uint32_t, 256> values_{};
};

enum class ShaderStage { Vertex, Pixel };

// A vertex as fx9 draws them (DrawPrimitiveUP): a position (clip space for shader vertex stages,
// XYZRHW screen pixels for generated ones) and TEXCOORD0.
struct QuadVertex {
  float x, y, z, w, u, v;
};

// One element of a user vertex (DrawPrimitiveUP with a vertex declaration): a D3D9 semantic
// (POSITION0, NORMAL0, COLOR0, TEXCOORD1, ...) and its float count (1..4). A vertex is the
// elements' floats in order; shader inputs no element feeds read D3D9's defaults.
struct VertexElement {
  std::string semantic;
  uint32_t components = 4;
};

// IDirect3DDevice9's shader constant registers of one stage: c (float4), i (int4), b (bool).
// Each register remembers when it was last set, so an effect's own commit (which in D3D9
// overwrites the registers) and a later device call are ordered as D3D9 orders them.
struct ShaderConstants {
  static constexpr uint32_t kFloatRegisters = 256, kIntRegisters = 16, kBoolRegisters = 16;
  std::array<std::array<float, 4>, kFloatRegisters> f{};
  std::array<std::array<int32_t, 4>, kIntRegisters> i{};
  std::array<bool, kBoolRegisters> b{};
  std::array<uint64_t, kFloatRegisters> f_stamp{};  // 0: never set
  std::array<uint64_t, kIntRegisters> i_stamp{};
  std::array<uint64_t, kBoolRegisters> b_stamp{};
};

enum ClearFlags : uint32_t {
  kClearTarget = 1,
  kClearZBuffer = 2,
  kClearStencil = 4
};  // D3DCLEAR_*

class Renderer {
 public:
  explicit Renderer(Device& device);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Device& device() { return device_; }
  const Gl& gl() const { return device_.gl(); }

  // SetRenderTarget: index 0..3; setting target 0 resets the viewport to its size (as D3D9).
  std::string set_render_target(uint32_t index, Texture* target);
  Texture* render_target(uint32_t index) const { return targets_.at(index); }
  // A D24S8 depth-stencil buffer of the given size (0x0 removes it).
  std::string set_depth_stencil(uint32_t width, uint32_t height);
  uint32_t depth_stencil_width() const { return depth_w_; }  // 0: none
  uint32_t depth_stencil_height() const { return depth_h_; }
  void set_viewport(const Viewport& v);
  const Viewport& viewport() const { return viewport_; }
  void set_scissor_rect(uint32_t left, uint32_t top, uint32_t right, uint32_t bottom);
  // Clear as IDirect3DDevice9::Clear: colour is a D3DCOLOR; honours the viewport (and scissor).
  void clear(uint32_t flags, uint32_t color, float z, uint32_t stencil);
  void clear_float(uint32_t flags, const std::array<float, 4>& color, float z, uint32_t stencil);

  RenderStates& states() { return states_; }

  // SetTexture(stage, t): what samplers bound by register (sampler s : register(s0)) and
  // without a texture of their own read. Stages 0..15.
  // SetTransform: D3DTS_VIEW (2), D3DTS_PROJECTION (3), D3DTS_TEXTURE0..7 (16..23),
  // D3DTS_WORLD (256), D3DTS_WORLDMATRIX(1..3) (257..259, VertexBlend's); 16 floats as D3DX lays
  // a matrix out (row-major, row vectors). What
  // fixed-function transform passes use where they set no transform state. Identity by default.
  std::string set_transform(uint32_t state, const float matrix[16]);
  const std::array<float, 16>& transform(uint32_t state) const;
  std::string set_texture(uint32_t stage, Texture* texture);
  Texture* texture(uint32_t stage) const { return stage < textures_.size() ? textures_[stage] : nullptr; }
  // Set{Vertex,Pixel}ShaderConstant{F,I,B}: `count` registers from `start` (float4 / int4 /
  // bool each). They reach parameters declared with register(cN) / (iN) / (bN).
  std::string set_shader_constant_f(ShaderStage stage, uint32_t start, const float* data,
                                    uint32_t count);
  std::string set_shader_constant_i(ShaderStage stage, uint32_t start, const int32_t* data,
                                    uint32_t count);
  std::string set_shader_constant_b(ShaderStage stage, uint32_t start, const bool* data,
                                    uint32_t count);
  const ShaderConstants& constants(ShaderStage stage) const {
    return stage == ShaderStage::Vertex ? vs_constants_ : ps_constants_;
  }
  // Increases with every constant set and every effect commit.
  uint64_t next_stamp() { return ++stamp_; }
  // Pushes the render-state block to GL (done by the effect before each draw); skipped when
  // the block is what was last pushed. Code that changes GL state behind the renderer's back
  // calls invalidate_gl_state() afterwards.
  void apply_states();
  void invalidate_gl_state() { applied_valid_ = false; }
  // The window: copies `image` into the default framebuffer (GL's framebuffer 0) with its top-left
  // corner at window pixel (x, y) counted from the top, as D3D9 counts, though GL's default
  // framebuffer counts rows from the bottom; `window_height` is the window's height in pixels.
  // capture_window copies the window's pixels there into `image` the same way (for effects that
  // blend over what the application drew).
  std::string present(const Texture& image, uint32_t x, uint32_t y, uint32_t window_height);
  std::string capture_window(Texture& image, uint32_t x, uint32_t y, uint32_t window_height);
  // In an application's context (Device::owns_context() false): a guard that puts back the GL
  // state a call changes when it goes out of scope; empty for fx9's own contexts.
  std::optional<ScopedGlState> keep_application_state() const;
  // What fx9 draws with, set again after the application had the context: D3D9's clip
  // conventions, fx9's framebuffer, viewport and scissor; the cached render states forgotten.
  void reclaim_gl();
  // Between an effect's Begin and End fx9 holds the context: calls change GL state directly.
  void hold_gl(bool hold) { holding_gl_ += hold ? 1 : -1; }

  // Reads back render target `index` (the whole target).
  Image read_target(uint32_t index = 0);
  // The FBO must be complete; "" if it is, else why not.
  std::string check_framebuffer();

  GLuint quad_vao() const { return vao_; }
  GLuint quad_vbo() const { return vbo_; }

 private:
  void bind_framebuffer();
  // Render target i is bound and has no alpha channel of its own (X8R8G8B8); any of them.
  bool x_alpha_target(uint32_t i) const { return targets_[i] && targets_[i]->format() == Format::X8R8G8B8; }
  bool x_alpha_targets() const { return x_alpha_target(0) || x_alpha_target(1) || x_alpha_target(2) || x_alpha_target(3); }
  std::string blit_window(const Texture& image, uint32_t x, uint32_t y, uint32_t window_height,
                          bool to_window);
  void apply_viewport(const Viewport& v);
  void apply_scissor_rect(uint32_t left, uint32_t top, uint32_t right, uint32_t bottom);
  Device& device_;
  GLuint fbo_ = 0, depth_rb_ = 0, vao_ = 0, vbo_ = 0;
  std::array<Texture*, 4> targets_{};
  uint32_t depth_w_ = 0, depth_h_ = 0;
  Viewport viewport_;
  RenderStates states_;
  std::array<Texture*, 16> textures_{};
  std::map<uint32_t, std::array<float, 16>> transforms_;
  ShaderConstants vs_constants_, ps_constants_;
  uint64_t stamp_ = 0;
  RenderStates applied_;  // what GL holds, when applied_valid_
  bool applied_valid_ = false;
  int holding_gl_ = 0;
  struct {
    uint32_t left = 0, top = 0, right = 0, bottom = 0;
  } scissor_;
};

}  // namespace rt
