// The parameter half of ID3DXBaseEffect (and of ID3DXConstantTable): handles to parameters,
// their elements and members, lookups by name, semantic and annotation, descriptions, and the
// typed Get/Set calls with native d3dx9's conversions. rt::Effect is a Parameters; rt::Shader
// has one per stage.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fx {
struct Effect;
}

namespace rt {

class Texture;
class ParameterStore;

using Handle = int32_t;  // D3DXHANDLE: parameters, techniques and passes
constexpr Handle kNoHandle = -1;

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

// D3DX_PARAMETER_* flags of ParameterDesc::flags.
enum : uint32_t { kParameterShared = 1 };

struct ParameterDesc {               // D3DXPARAMETER_DESC
  std::string name, semantic, type;  // type as written: float4x4, texture2D, MyStruct
  ParameterClass cls = ParameterClass::Scalar;
  uint32_t rows = 1, columns = 1, elements = 0, members = 0, annotations = 0;
  uint32_t bytes = 0;  // the value's size: 4 per component, elements and members included
  uint32_t flags = 0;  // kParameterShared for `shared` parameters
};

struct AnnotationValue {
  std::string type;  // string, float, float3, int, bool, ...
  std::string string;
  std::vector<float> numbers;
};

// ID3DXEffectPool: effects created with the same pool share their `shared` parameters (by
// name; the types must agree). A value set through one effect is what the others read and
// draw with. The pool must outlive its effects.
class EffectPool {
 public:
  EffectPool();
  ~EffectPool();
  EffectPool(const EffectPool&) = delete;
  EffectPool& operator=(const EffectPool&) = delete;
  size_t shared_count() const;  // distinct shared parameters joined so far

  struct Impl;
  std::unique_ptr<Impl> impl;
};

class Parameters {
 public:
  Parameters();
  virtual ~Parameters();
  Parameters(const Parameters&) = delete;
  Parameters& operator=(const Parameters&) = delete;

  size_t parameter_count() const;
  Handle parameter(Handle parent, uint32_t index) const;
  // "name", "s.member", "a[3]", "s.arr[1].x"
  Handle parameter_by_name(Handle parent, const std::string& name) const;
  Handle parameter_by_semantic(Handle parent,
                               const std::string& semantic) const;  // case-insensitive
  Handle parameter_element(Handle parameter, uint32_t index) const;
  // The first parameter carrying annotation `name` whose string value is `value`.
  Handle parameter_by_annotation(const std::string& name, const std::string& value) const;
  std::optional<ParameterDesc> describe(Handle parameter) const;
  std::optional<AnnotationValue> annotation(Handle parameter, const std::string& name) const;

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

 protected:
  // Builds the parameters of `effect`'s non-static globals (it must outlive this object).
  void build_parameters(const fx::Effect& effect);
  // The values, brought up to date with the effect pool's shared parameters first.
  ParameterStore& store() const;
  // Joins `pool`: "" or why a shared parameter does not match the pool's.
  std::string join_pool(EffectPool& pool);
  Status check_param(Handle p, bool numeric) const;
  // Called after every change of a numeric value (rt::Shader orders its constant-table writes
  // against the device's register calls with it).
  virtual void values_changed() {}

 private:
  Status put(Handle p, const std::vector<double>& v);  // checks p, then stores
  // SetMatrix / SetMatrixTranspose: the rows x cols part of a D3DXMATRIX.
  Status put_matrix(Handle p, const float* m16, bool transpose, const char* call);
  // `p` is a scalar (or, with or_vector, a vector) and not an array; else why not.
  Status scalar_param(Handle p, const char* call, bool or_vector = false) const;
  bool is_color_int(Handle p) const;  // an int scalar: Set/GetVector pack a D3DCOLOR
  Status array_param(Handle p, size_t count, const char* call) const;
  bool is_color_vector(Handle p) const;
  std::unique_ptr<ParameterStore> store_;
};

}  // namespace rt
