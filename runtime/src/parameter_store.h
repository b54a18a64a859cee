// The values behind an effect's or a shader's parameters, as D3DX keeps them: one tree of
// parameters (arrays have their elements as children, structs their members) over a flat array
// of 32-bit words, with the D3DX conversions on the way in and out. Also what turns those
// values into a stage's uniform block (constant packing) and lays the device's constant
// registers (SetShaderConstantF and friends) over the register-bound ones.
// Shared by rt::Effect and rt::Shader.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fx/ast.h"
#include "fx/reflection.h"
#include "runtime/parameters.h"
#include "runtime/renderer.h"

namespace rt {

uint32_t float_bits(float f);
float bits_float(uint32_t u);

// register(c4), register(vs, c4), register(ps_3_0, s1): the register class letter and number,
// or nullopt when the binding names another stage or no register.
std::optional<std::pair<char, uint32_t>> parse_register(const std::string& binding,
                                                        ShaderStage stage);

// Byte offset, from the start of matrix field `f` (one element), of HLSL element (row r,
// column c): the block stores an HLSL column_major matrix (GL row_major) a column per vector.
inline uint32_t matrix_element_offset(const fx::UniformField& f, uint32_t r, uint32_t c) {
  return f.row_major ? c * f.matrix_stride + r * 4 : r * f.matrix_stride + c * 4;
}

// Numbers of an initializer ({1, 2}, float4(1, 2, 3, 4), nested lists), flattened.
void flatten_initializer(const fx::Effect& fx, const fx::Expr& e, std::vector<double>& out);

// An annotation's type, string and numbers.
AnnotationValue annotation_value(const fx::Effect& fx, const fx::Annotation& a);

// What an EffectPool holds per shared parameter: its type and the current value.
struct PoolEntry {
  std::string signature;  // type, array sizes and size in words, for the match check
  std::vector<uint32_t> words;
  Texture* texture = nullptr;
  std::string string_value;
};

class ParameterStore;

}  // namespace rt

struct rt::EffectPool::Impl {
  std::map<std::string, rt::PoolEntry> entries;
  uint64_t version = 0;  // bumped by every write of a shared parameter
};

namespace rt {

class ParameterStore {
 public:
  struct Param {
    std::string name, semantic;
    const fx::Variable* var = nullptr;  // the declaration (top level) or null
    const std::vector<fx::Annotation>* annotations = nullptr;
    fx::Type type;
    uint32_t elements = 0;         // array length, 0 when not an array
    uint32_t elem_size = 0;        // 32-bit words per element
    uint32_t offset = 0;           // first word in `values`
    std::vector<Handle> children;  // elements, or struct members
    Handle parent = kNoHandle;
    Texture* texture = nullptr;
    std::string string_value;
    bool is_int() const {
      return type.base == fx::BaseType::Int || type.base == fx::BaseType::Uint ||
             type.base == fx::BaseType::Bool;
    }
    uint32_t words() const { return elem_size * std::max(1u, elements); }
    bool numeric() const { return type.is_numeric() || type.base == fx::BaseType::Struct; }
    // Declared row_major: a matrix a row per register (column_major, the default: a column).
    bool row_major() const {
      return var && std::find(var->modifiers.begin(), var->modifiers.end(), "row_major") !=
                        var->modifiers.end();
    }
  };

  // Every non-static global of `fx`, with the defaults its initializers give.
  void build(const fx::Effect& fx);

  const fx::Effect* effect() const { return fx_; }
  std::vector<Param> params;
  std::vector<uint32_t> values;
  std::vector<Handle> top_level;

  bool valid(Handle h) const { return h >= 0 && size_t(h) < params.size(); }
  const Param& at(Handle h) const { return params[size_t(h)]; }
  Param& at(Handle h) { return params[size_t(h)]; }
  Handle find_top(const std::string& name) const;
  Handle by_name(Handle parent, const std::string& name) const;  // "s.arr[1].x"

  // Writes values with D3DX's conversions (to int by truncation, to bool by non-zero); fewer
  // values than the parameter holds leave the rest alone.
  void store(Handle h, const std::vector<double>& v);
  std::vector<double> load(Handle h) const;
  // A numeric top-level parameter's first value (state expressions, shader-array indices).
  std::optional<double> current_value(const std::string& name) const;

  // The stage's uniform block (std140, as the reflection lays it out) from the values.
  void fill_block(const fx::StageReflection& r, std::vector<uint8_t>& block) const;
  // Device registers set after `since` (a renderer stamp) written over the parameters declared
  // with register(cN), (iN) or (bN).
  void overlay_device_constants(const fx::StageReflection& r, std::vector<uint8_t>& block,
                                const ShaderConstants& dc, ShaderStage stage, uint64_t since) const;

  // Effect pools: join links the shared parameters to the pool's entries (the pool's value
  // wins when it has one); push after a write, pull before a read.
  std::string join(EffectPool::Impl& pool);
  void push();
  void pull();

 private:
  Handle add(const std::string& name, const fx::Type& type, const std::vector<uint32_t>& dims,
             Handle parent, uint32_t offset);
  const fx::Effect* fx_ = nullptr;
  EffectPool::Impl* pool_ = nullptr;
  uint64_t pulled_ = 0;
  std::vector<Handle> shared_;
};

}  // namespace rt
