#include "runtime/parameters.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "fx/validate.h"
#include "parameter_store.h"

namespace rt {

Parameters::Parameters() : store_(std::make_unique<ParameterStore>()) {}
Parameters::~Parameters() = default;

void Parameters::build_parameters(const fx::Effect& effect) {
  store_->build(effect);
}

ParameterStore& Parameters::store() const {
  store_->pull();
  return *store_;
}

std::string Parameters::join_pool(EffectPool& pool) {
  return store_->join(*pool.impl);
}

EffectPool::EffectPool() : impl(std::make_unique<Impl>()) {}
EffectPool::~EffectPool() = default;
size_t EffectPool::shared_count() const {
  return impl->entries.size();
}

size_t Parameters::parameter_count() const {
  return store().top_level.size();
}

Status Parameters::put(Handle h, const std::vector<double>& v) {
  Status s = check_param(h, true);
  if (!s) return s;
  store().store(h, v);
  store_->push();
  values_changed();
  return s;
}

Status Parameters::check_param(Handle p, bool numeric) const {
  if (p < 0 || size_t(p) >= store().params.size()) return Status::fail("not a parameter handle");
  if (numeric && !store().params[size_t(p)].numeric())
    return Status::fail("parameter '" + store().params[size_t(p)].name + "' is a " +
                        store().params[size_t(p)].type.name + ", not a numeric value");
  return Status::success();
}

Handle Parameters::parameter(Handle parent, uint32_t index) const {
  if (parent == kNoHandle)
    return index < store().top_level.size() ? store().top_level[index] : kNoHandle;
  if (!check_param(parent, false)) return kNoHandle;
  const auto& c = store().params[size_t(parent)].children;
  const auto& par = store().params[size_t(parent)];
  if (par.elements > 0) return kNoHandle;  // members only; elements through parameter_element
  return index < c.size() ? c[index] : kNoHandle;
}

Handle Parameters::parameter_element(Handle p, uint32_t index) const {
  if (!check_param(p, false)) return kNoHandle;
  const ParameterStore::Param& par = store().params[size_t(p)];
  if (par.elements == 0 || index >= par.elements) return kNoHandle;
  return par.children[index];
}

Handle Parameters::parameter_by_name(Handle parent, const std::string& name) const {
  if (parent != kNoHandle && !check_param(parent, false)) return kNoHandle;
  return store().by_name(parent, name);
}

Handle Parameters::parameter_by_semantic(Handle parent, const std::string& semantic) const {
  const std::vector<Handle>* list = &store().top_level;
  if (parent != kNoHandle) {
    if (!check_param(parent, false)) return kNoHandle;
    list = &store().params[size_t(parent)].children;
  }
  for (Handle h : *list)
    if (fx::iequals(store().params[size_t(h)].semantic, semantic)) return h;
  return kNoHandle;
}

Handle Parameters::parameter_by_annotation(const std::string& name,
                                           const std::string& value) const {
  for (Handle h : store().top_level)
    if (auto a = annotation(h, name))
      if (a->string == value) return h;
  return kNoHandle;
}

std::optional<ParameterDesc> Parameters::describe(Handle h) const {
  if (!check_param(h, false)) return std::nullopt;
  const ParameterStore::Param& p = store().params[size_t(h)];
  ParameterDesc d;
  d.name = p.name;
  d.semantic = p.semantic;
  d.type = p.type.name;
  d.rows = p.type.rows;
  d.columns = p.type.cols;
  d.elements = p.elements;
  if (p.type.base == fx::BaseType::Struct) {
    d.cls = ParameterClass::Struct;
    d.members = p.elements ? 0 : uint32_t(p.children.size());
  } else if (!p.type.is_numeric()) {
    d.cls = ParameterClass::Object;
  } else if (p.type.is_matrix) {
    d.cls = p.row_major() ? ParameterClass::MatrixRows : ParameterClass::MatrixColumns;
  } else {
    d.cls = p.type.cols > 1 ? ParameterClass::Vector : ParameterClass::Scalar;
  }
  d.annotations = p.annotations ? uint32_t(p.annotations->size()) : 0;
  d.bytes = p.numeric() ? p.words() * 4 : 0;
  if (p.var && p.var->has_storage("shared")) d.flags |= kParameterShared;
  return d;
}

std::optional<AnnotationValue> Parameters::annotation(Handle object,
                                                      const std::string& name) const {
  if (!check_param(object, false) || !store().params[size_t(object)].annotations)
    return std::nullopt;
  for (const fx::Annotation& a : *store().params[size_t(object)].annotations)
    if (a.name == name) return annotation_value(*store().effect(), a);
  return std::nullopt;
}

// D3DX's conversions, as native d3dx9 answers them (Wine's conformance tests record it):
// SetBool/GetBool, SetInt/GetInt and SetFloat/GetFloat take scalars; SetInt/GetInt on a 3- or
// 4-component float vector and SetVector/GetVector on an int scalar pack a D3DCOLOR
// (0xAARRGGBB in 1/255 steps); SetVector/GetVector take scalars and vectors, not matrices;
// arrays go through the *Array calls, which refuse more values than the parameter holds.
namespace {
constexpr float kColorStep = 255.0f;

uint32_t pack_color(const float* rgba, bool has_alpha) {
  auto q = [](float v) { return uint32_t(std::clamp(v, 0.0f, 1.0f) * kColorStep); };
  return q(rgba[2]) | q(rgba[1]) << 8 | q(rgba[0]) << 16 | (has_alpha ? q(rgba[3]) << 24 : 0u);
}
void unpack_color(uint32_t c, float* rgba, bool has_alpha) {
  rgba[0] = float((c >> 16) & 0xff) / kColorStep;
  rgba[1] = float((c >> 8) & 0xff) / kColorStep;
  rgba[2] = float(c & 0xff) / kColorStep;
  if (has_alpha) rgba[3] = float((c >> 24) & 0xff) / kColorStep;
}

// 0: not numeric or an array; 1: a scalar; 2: a vector; 3: a matrix; 4: a struct.
int shape(const fx::Type& type, uint32_t elements) {
  if (elements) return 0;
  if (type.base == fx::BaseType::Struct) return 4;
  if (!type.is_numeric()) return 0;
  if (type.is_matrix) return 3;
  return type.rows * type.cols == 1 ? 1 : 2;
}
}  // namespace

Status Parameters::scalar_param(Handle h, const char* call, bool or_vector) const {
  Status s = check_param(h, true);
  if (!s) return s;
  const ParameterStore::Param& p = store().params[size_t(h)];
  int k = shape(p.type, p.elements);
  if (k != 1 && !(or_vector && k == 2))
    return Status::fail(std::string(call) + ": '" + p.name + "' is a " + p.type.name +
                        (p.elements ? " array" : "") +
                        (or_vector ? ", not a scalar or vector" : ", not a scalar"));
  return s;
}

bool Parameters::is_color_int(Handle h) const {
  const ParameterStore::Param& p = store().params[size_t(h)];
  return shape(p.type, p.elements) == 1 && p.is_int() && p.type.base != fx::BaseType::Bool;
}

bool Parameters::is_color_vector(Handle h) const {
  const ParameterStore::Param& p = store().params[size_t(h)];
  return shape(p.type, p.elements) == 2 && p.type.base == fx::BaseType::Float &&
         (p.type.cols == 3 || p.type.cols == 4);
}

Status Parameters::set_bool(Handle p, bool v) {
  Status s = scalar_param(p, "SetBool");
  return s ? put(p, {v ? 1.0 : 0.0}) : s;
}
Status Parameters::set_int(Handle p, int v) {
  Status s = check_param(p, true);
  if (s && is_color_vector(p)) {
    const ParameterStore::Param& q = store().params[size_t(p)];
    float rgba[4];
    unpack_color(uint32_t(v), rgba, q.type.cols == 4);
    return put(p, std::vector<double>(rgba, rgba + q.type.cols));
  }
  s = scalar_param(p, "SetInt");
  return s ? put(p, {double(v)}) : s;
}
Status Parameters::set_float(Handle p, float v) {
  Status s = scalar_param(p, "SetFloat");
  return s ? put(p, {double(v)}) : s;
}
Status Parameters::set_vector(Handle h, const std::array<float, 4>& v) {
  Status s = scalar_param(h, "SetVector", true);
  if (!s) return s;
  if (is_color_int(h)) return put(h, {double(int32_t(pack_color(v.data(), true)))});
  uint32_t cols = std::min(4u, store().params[size_t(h)].type.cols);
  return put(h, std::vector<double>(v.begin(), v.begin() + cols));
}

namespace {
// The rows x cols part of a 4x4 D3DXMATRIX, row by row.
std::vector<double> matrix_part(const float* m, uint32_t rows, uint32_t cols, bool transpose) {
  std::vector<double> out;
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < cols; ++c) out.push_back(transpose ? m[c * 4 + r] : m[r * 4 + c]);
  return out;
}
}  // namespace

Status Parameters::set_matrix(Handle h, const float* m) {
  return put_matrix(h, m, false, "SetMatrix");
}

Status Parameters::set_matrix_transpose(Handle h, const float* m) {
  return put_matrix(h, m, true, "SetMatrixTranspose");
}

Status Parameters::put_matrix(Handle h, const float* m, bool transpose, const char* call) {
  Status s = check_param(h, true);
  if (!s) return s;
  const ParameterStore::Param& p = store().params[size_t(h)];
  if (!p.type.is_matrix || p.elements)
    return Status::fail(std::string(call) + ": '" + p.name + "' is not a matrix");
  return put(h, matrix_part(m, p.type.rows, p.type.cols, transpose));
}

Status Parameters::array_param(Handle h, size_t count, const char* call) const {
  Status s = check_param(h, true);
  if (!s) return s;
  const ParameterStore::Param& p = store().params[size_t(h)];
  if (p.type.base == fx::BaseType::Struct)
    return Status::fail(std::string(call) + ": '" + p.name + "' is a struct; set its members");
  if (count > p.words())
    return Status::fail(std::string(call) + ": '" + p.name + "' holds " +
                        std::to_string(p.words()) + " values, " + std::to_string(count) + " given");
  return s;
}
Status Parameters::set_float_array(Handle p, const float* v, size_t count) {
  Status s = array_param(p, count, "SetFloatArray");
  return s ? put(p, std::vector<double>(v, v + count)) : s;
}
Status Parameters::set_int_array(Handle p, const int* v, size_t count) {
  Status s = array_param(p, count, "SetIntArray");
  return s ? put(p, std::vector<double>(v, v + count)) : s;
}
Status Parameters::set_bool_array(Handle p, const bool* v, size_t count) {
  Status s = array_param(p, count, "SetBoolArray");
  if (!s) return s;
  std::vector<double> d;
  for (size_t i = 0; i < count; ++i) d.push_back(v[i] ? 1.0 : 0.0);
  return put(p, d);
}

Status Parameters::set_value(Handle h, const void* data, size_t bytes) {
  Status s = check_param(h, true);
  if (!s) return s;
  const ParameterStore::Param& p = store().params[size_t(h)];
  // Native takes a buffer at least the parameter's size and copies the parameter's bytes.
  if (bytes < p.words() * 4)
    return Status::fail("SetValue: '" + p.name + "' holds " + std::to_string(p.words() * 4) +
                        " bytes, " + std::to_string(bytes) + " given");
  // Struct members are contiguous in `values`, so the raw layout is the parameter's.
  std::memcpy(&store().values[p.offset], data, p.words() * 4);
  store_->push();
  values_changed();
  return Status::success();
}

Status Parameters::set_string(Handle h, const std::string& str) {
  Status s = check_param(h, false);
  if (!s) return s;
  ParameterStore::Param& p = store().params[size_t(h)];
  if (p.type.base != fx::BaseType::String)
    return Status::fail("SetString: '" + p.name + "' is not a string");
  p.string_value = str;
  store_->push();
  return Status::success();
}

Status Parameters::set_texture(Handle h, Texture* texture) {
  Status s = check_param(h, false);
  if (!s) return s;
  ParameterStore::Param& p = store().params[size_t(h)];
  if (p.type.base != fx::BaseType::Texture)
    return Status::fail("SetTexture: '" + p.name + "' is not a texture");
  if (texture) {
    fx::TextureDim want = p.type.dim;
    bool ok = want == fx::TextureDim::Any ||
              (want == fx::TextureDim::Tex2D && texture->type() == TextureType::Tex2D) ||
              (want == fx::TextureDim::Cube && texture->type() == TextureType::Cube) ||
              (want == fx::TextureDim::Tex3D && texture->type() == TextureType::Tex3D) ||
              (want == fx::TextureDim::Tex1D && texture->type() == TextureType::Tex2D);
    if (!ok)
      return Status::fail("SetTexture: '" + p.name + "' is a " + p.type.name +
                          "; the texture has another dimension");
  }
  p.texture = texture;
  store_->push();
  return Status::success();
}

Status Parameters::get_bool(Handle p, bool& v) const {
  Status s = scalar_param(p, "GetBool");
  // Non-zero bits are true: -0.0f too, as native reads the DWORD.
  if (s) v = store().values[store().params[size_t(p)].offset] != 0;
  return s;
}
Status Parameters::get_int(Handle p, int& v) const {
  Status s = check_param(p, true);
  if (s && is_color_vector(p)) {
    const ParameterStore::Param& q = store().params[size_t(p)];
    auto d = store().load(p);
    float rgba[4] = {float(d[0]), float(d[1]), float(d[2]), q.type.cols == 4 ? float(d[3]) : 0.0f};
    v = int32_t(pack_color(rgba, q.type.cols == 4));
    return s;
  }
  s = scalar_param(p, "GetInt");
  if (s) v = int(store().load(p).at(0));  // a float truncates
  return s;
}
Status Parameters::get_float(Handle p, float& v) const {
  Status s = scalar_param(p, "GetFloat");
  if (s) v = float(store().load(p).at(0));
  return s;
}
Status Parameters::get_vector(Handle h, std::array<float, 4>& v) const {
  Status s = scalar_param(h, "GetVector", true);
  if (!s) return s;
  if (is_color_int(h)) {
    unpack_color(store().values[store().params[size_t(h)].offset], v.data(), true);
    return s;
  }
  // Components past the parameter's are left as the caller had them.
  auto d = store().load(h);
  for (size_t i = 0; i < 4 && i < d.size(); ++i) v[i] = float(d[i]);
  return s;
}
Status Parameters::get_matrix(Handle h, float* m) const {
  Status s = check_param(h, true);
  if (!s) return s;
  const ParameterStore::Param& p = store().params[size_t(h)];
  if (!p.type.is_matrix) return Status::fail("GetMatrix: '" + p.name + "' is not a matrix");
  auto d = store().load(h);
  for (int i = 0; i < 16; ++i) m[i] = (i % 5 == 0) ? 1.0f : 0.0f;
  for (uint32_t r = 0; r < p.type.rows; ++r)
    for (uint32_t c = 0; c < p.type.cols; ++c) m[r * 4 + c] = float(d[r * p.type.cols + c]);
  return s;
}
Status Parameters::get_matrix_transpose(Handle h, float* m) const {
  float t[16];
  Status s = get_matrix(h, t);
  if (s)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[r * 4 + c] = t[c * 4 + r];
  return s;
}
Status Parameters::get_float_array(Handle p, float* v, size_t count) const {
  Status s = array_param(p, count, "GetFloatArray");
  if (!s) return s;
  auto d = store().load(p);
  for (size_t i = 0; i < count && i < d.size(); ++i) v[i] = float(d[i]);
  return s;
}
Status Parameters::get_value(Handle h, void* data, size_t bytes) const {
  Status s = check_param(h, true);
  if (!s) return s;
  const ParameterStore::Param& p = store().params[size_t(h)];
  if (bytes < p.words() * 4)
    return Status::fail("GetValue: '" + p.name + "' holds " + std::to_string(p.words() * 4) +
                        " bytes, the buffer " + std::to_string(bytes));
  std::memcpy(data, &store().values[p.offset], p.words() * 4);
  return s;
}
Status Parameters::get_string(Handle h, std::string& str) const {
  Status s = check_param(h, false);
  if (!s) return s;
  const ParameterStore::Param& p = store().params[size_t(h)];
  if (p.type.base != fx::BaseType::String)
    return Status::fail("GetString: '" + p.name + "' is not a string");
  str = p.string_value;
  return s;
}
Texture* Parameters::get_texture(Handle h) const {
  if (!check_param(h, false)) return nullptr;
  return store().params[size_t(h)].texture;
}

}  // namespace rt
