// An effect object modelled on ID3DXEffect: create from a file or memory, pick a technique,
// set parameters, Begin / BeginPass / CommitChanges / EndPass / End, draw. Method names follow
// D3DX's (GetParameterByName -> parameter_by_name, SetMatrixTranspose -> set_matrix_transpose).
//
//   auto fx = rt::Effect::create_from_file(renderer, "blur.fx", {}, errors);
//   fx->set_technique(fx->technique_by_name("Blur"));
//   fx->set_float(fx->parameter_by_name(rt::kNoHandle, "radius"), 2.0f);
//   uint32_t passes; fx->begin(&passes);
//   for (uint32_t p = 0; p < passes; ++p) { fx->begin_pass(p); fx->draw_quad(); fx->end_pass(); }
//   fx->end();
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fx/effect_compiler.h"
#include "runtime/renderer.h"
#include "runtime/texture.h"

namespace fx {
struct StateInfo;
}

namespace rt {

using Handle = int32_t;  // D3DXHANDLE: parameters, techniques and passes
constexpr Handle kNoHandle = -1;

// D3DXFX_* flags of Begin.
enum : uint32_t { kDoNotSaveState = 1, kDoNotSaveShaderState = 2, kDoNotSaveSamplerState = 4 };

// Every call returns a Status; `message` says what went wrong in the caller's terms
// (D3DX's D3DERR_INVALIDCALL and friends, with the reason).
struct [[nodiscard]] Status {
  bool ok = true;
  std::string message;
  static Status success() { return {}; }
  static Status fail(std::string m) { return {false, std::move(m)}; }
  explicit operator bool() const { return ok; }
};

enum class ParameterClass { Scalar, Vector, MatrixRows, MatrixColumns, Object, Struct };

struct ParameterDesc {               // D3DXPARAMETER_DESC
  std::string name, semantic, type;  // type as written: float4x4, texture2D, MyStruct
  ParameterClass cls = ParameterClass::Scalar;
  uint32_t rows = 1, columns = 1, elements = 0, members = 0, annotations = 0;
};

struct AnnotationValue {
  std::string type;  // string, float, float3, int, bool, ...
  std::string string;
  std::vector<float> numbers;
};

struct PassTiming {
  std::string technique, pass;
  double milliseconds = 0;  // GPU time between BeginPass and EndPass (GL_TIME_ELAPSED)
};

class Effect {
 public:
  static std::unique_ptr<Effect> create_from_file(Renderer& renderer, const std::string& path,
                                                  const fx::CompileOptions& options,
                                                  std::string& errors);
  static std::unique_ptr<Effect> create_from_memory(Renderer& renderer, const std::string& name,
                                                    const std::string& text,
                                                    const fx::CompileOptions& options,
                                                    std::string& errors);
  ~Effect();
  Effect(const Effect&) = delete;
  Effect& operator=(const Effect&) = delete;

  // ---- techniques ----
  size_t technique_count() const;
  Handle technique(uint32_t index) const;
  Handle technique_by_name(const std::string& name) const;
  std::string technique_name(Handle technique) const;
  Status set_technique(Handle technique);
  Handle current_technique() const { return current_technique_; }
  // A technique is valid when every pass translates, compiles and links, and all its states map.
  Status validate_technique(Handle technique);
  // The first valid technique after `after` (kNoHandle: from the start); kNoHandle when none.
  Handle find_next_valid_technique(Handle after = kNoHandle);
  Handle pass(Handle technique, uint32_t index) const;
  Handle pass_by_name(Handle technique, const std::string& name) const;

  // ---- passes ----
  Status begin(uint32_t* passes, uint32_t flags = 0);
  Status begin_pass(uint32_t pass);
  Status commit_changes();
  Status end_pass();
  Status end();
  // Draws a quad over the viewport with D3D9's texel mapping: pixel i samples u = (i + 0.5) / W.
  // Shader vertex stages get clip-space corners moved by half a pixel, passes without a vertex
  // shader get pre-transformed vertices (-0.5, -0.5)..(W - 0.5, H - 0.5), as D3D9 apps send.
  Status draw_quad();
  // A clip-space quad (-1..1, uv 0..1) exactly as a D3D9 app sending those vertices gets it,
  // half-texel shift included.
  Status draw_clip_quad();
  // DrawPrimitiveUP: user vertices with a position (clip space for shader vertex stages,
  // XYZRHW screen pixels for passes without one) and a TEXCOORD0; a list or strip of triangles.
  struct Vertex {
    float x, y, z, w, u, v;
  };
  Status draw_vertices(const Vertex* vertices, size_t count, bool strip);

  // ---- parameters ----
  size_t parameter_count() const { return top_level_.size(); }
  Handle parameter(Handle parent, uint32_t index) const;
  // "name", "s.member", "a[3]", "s.arr[1].x"
  Handle parameter_by_name(Handle parent, const std::string& name) const;
  Handle parameter_by_semantic(Handle parent,
                               const std::string& semantic) const;  // case-insensitive
  Handle parameter_element(Handle parameter, uint32_t index) const;
  // The first parameter carrying annotation `name` whose string value is `value`.
  Handle parameter_by_annotation(const std::string& name, const std::string& value) const;
  std::optional<ParameterDesc> describe(Handle parameter) const;
  std::optional<AnnotationValue> annotation(Handle object, const std::string& name) const;

  // Conversions as native d3dx9 does them: Set/GetBool, Int and Float take scalars (an int
  // truncates a float, non-zero bits are true); Set/GetInt on a float3/float4 and
  // Set/GetVector on an int scalar pack a D3DCOLOR (0xAARRGGBB, 1/255 steps); Set/GetVector
  // take scalars and vectors; the *Array calls refuse more values than the parameter holds;
  // Set/GetValue take a buffer at least the parameter's size.
  Status set_bool(Handle p, bool v);
  Status set_int(Handle p, int v);
  Status set_float(Handle p, float v);
  Status set_vector(Handle p, const std::array<float, 4>& v);
  // A D3DXMATRIX: 16 floats row by row, row vectors (translation in the fourth row).
  Status set_matrix(Handle p, const float* m16);
  Status set_matrix_transpose(Handle p, const float* m16);
  Status set_float_array(Handle p, const float* v, size_t count);
  Status set_int_array(Handle p, const int* v, size_t count);
  Status set_bool_array(Handle p, const bool* v, size_t count);
  Status set_value(Handle p, const void* data, size_t bytes);  // raw, as get_value returns it
  Status set_string(Handle p, const std::string& s);
  Status set_texture(Handle p, Texture* texture);

  Status get_bool(Handle p, bool& v) const;
  Status get_int(Handle p, int& v) const;
  Status get_float(Handle p, float& v) const;
  Status get_vector(Handle p, std::array<float, 4>& v) const;
  Status get_matrix(Handle p, float* m16) const;
  Status get_matrix_transpose(Handle p, float* m16) const;
  Status get_float_array(Handle p, float* v, size_t count) const;
  Status get_value(Handle p, void* data, size_t bytes) const;
  Status get_string(Handle p, std::string& s) const;
  Texture* get_texture(Handle p) const;

  // ---- timing ----
  void set_timing(bool on) { timing_ = on; }
  // Timings of the passes since the last call (waits for the GPU).
  std::vector<PassTiming> take_timings();

  const fx::CompiledEffect& compiled() const { return *compiled_; }

  struct Impl;

 private:
  explicit Effect(Renderer& renderer);
  bool adopt(std::unique_ptr<fx::CompiledEffect> compiled, std::string& errors);
  std::string init_impl();
  Handle add_param(const std::string& name, const fx::Type& type, const std::vector<uint32_t>& dims,
                   Handle parent, uint32_t offset);
  Status check_param(Handle p, bool numeric) const;
  Status scalar_param(Handle p, const char* call) const;
  Status array_param(Handle p, size_t count, const char* call) const;
  bool is_color_vector(Handle p) const;
  Status store(Handle p, const std::vector<double>& v);
  std::vector<double> load(Handle p) const;
  std::optional<double> current_value(const std::string& name) const;
  Status link_pass(size_t index);
  Status apply_pass_states();
  Status apply_shader_constant(const fx::StateInfo& info, const fx::StateAssignment& s);
  void fill_block(const fx::StageReflection& r, std::vector<uint8_t>& block) const;
  void bind_samplers();
  // Device constants (Renderer::set_shader_constant_*) set after the last commit, written over
  // the parameters declared with register(cN), (iN) or (bN).
  void overlay_device_constants(const fx::StageReflection& r, std::vector<uint8_t>& block,
                                ShaderStage stage) const;
  Status draw(bool clip_space);
  bool pass_has_generated_vertex_stage() const;
  Renderer& renderer_;
  std::unique_ptr<fx::CompiledEffect> compiled_;
  std::unique_ptr<Impl> impl_;
  std::vector<Handle> top_level_;
  Handle current_technique_ = kNoHandle;
  bool begun_ = false, in_pass_ = false, timing_ = false;
  uint32_t begin_flags_ = 0;
  int32_t current_pass_ = -1;
};

}  // namespace rt
