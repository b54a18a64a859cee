#include "parameter_store.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <functional>

#include "fx/validate.h"

namespace rt {

uint32_t float_bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
float bits_float(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// register(c4), register(vs, c4), register(ps_3_0, s1): the register class letter and number,
// or nullopt when the binding names another stage or no register.
std::optional<std::pair<char, uint32_t>> parse_register(const std::string& binding,
                                                        ShaderStage stage) {
  size_t comma = binding.rfind(',');
  std::string reg = comma == std::string::npos ? binding : binding.substr(comma + 1);
  if (comma != std::string::npos) {
    char profile = binding[0];
    if ((profile == 'v') != (stage == ShaderStage::Vertex)) return std::nullopt;
  }
  if (reg.size() < 2 || !std::isdigit(static_cast<unsigned char>(reg[1]))) return std::nullopt;
  return std::make_pair(char(std::tolower(static_cast<unsigned char>(reg[0]))),
                        uint32_t(std::strtoul(reg.c_str() + 1, nullptr, 10)));
}

void flatten_initializer(const fx::Effect& fx, const fx::Expr& e, std::vector<double>& out) {
  if (e.kind == fx::Expr::Kind::InitList ||
      (e.kind == fx::Expr::Kind::Call && e.name != "cast" && fx::builtin_type(e.text))) {
    for (const auto& c : e.children) flatten_initializer(fx, *c, out);
    return;
  }
  if (auto v = fx::eval_number(fx, e, nullptr)) out.push_back(*v);
}

AnnotationValue annotation_value(const fx::Effect& fx, const fx::Annotation& a) {
  AnnotationValue v;
  v.type = a.type.name;
  if (a.value->kind == fx::Expr::Kind::String) v.string = a.value->text;
  std::vector<double> nums;
  flatten_initializer(fx, *a.value, nums);
  for (double d : nums) v.numbers.push_back(float(d));
  return v;
}

Handle ParameterStore::add(const std::string& name, const fx::Type& type,
                           const std::vector<uint32_t>& dims, Handle parent, uint32_t offset) {
  Handle h = Handle(params.size());
  params.emplace_back();
  {
    Param& p = params.back();
    p.name = name;
    p.type = type;
    p.parent = parent;
    p.offset = offset;
    p.elements = 1;
    for (uint32_t d : dims) p.elements *= std::max(1u, d);
    if (dims.empty()) p.elements = 0;
  }
  uint32_t elem_size = 0;
  const fx::Struct* st = type.base == fx::BaseType::Struct ? fx_->find_struct(type.name) : nullptr;
  if (type.is_numeric()) elem_size = type.rows * type.cols;
  uint32_t elements = params[size_t(h)].elements;
  std::vector<Handle> children;
  if (elements > 0) {
    // Elements first so their handles are children of the array; struct elements get members.
    uint32_t one = 0;
    if (st)
      for (const fx::StructMember& m : st->members) {
        uint32_t n = 1;
        for (uint32_t d : m.array_dims) n *= std::max(1u, d);
        one += m.type.rows * m.type.cols * n;
      }
    else
      one = elem_size;
    elem_size = one;
    for (uint32_t i = 0; i < elements; ++i)
      children.push_back(add(name + "[" + std::to_string(i) + "]", type, {}, h, offset + i * one));
  } else if (st) {
    uint32_t at = offset;
    for (const fx::StructMember& m : st->members) {
      Handle c = add(m.name, m.type, m.array_dims, h, at);
      params[size_t(c)].semantic = m.semantic;
      at += params[size_t(c)].words();
      children.push_back(c);
    }
    elem_size = at - offset;
  }
  Param& p = params[size_t(h)];
  p.elem_size = elem_size;
  p.children = std::move(children);
  return h;
}

void ParameterStore::build(const fx::Effect& fx) {
  fx_ = &fx;
  uint32_t words = 0;
  for (const fx::Variable& v : fx.variables) {
    if (v.is_static()) continue;
    Handle h = add(v.name, v.type, v.array_dims, kNoHandle, words);
    Param& p = params[size_t(h)];
    p.var = &v;
    p.semantic = v.semantic;
    p.annotations = &v.annotations;
    words += p.words();
    top_level.push_back(h);
  }
  values.assign(words, 0);
  // Defaults from initializers (glslang drops them; D3DX uploads them).
  for (Handle h : top_level) {
    Param& p = params[size_t(h)];
    if (!p.var->initializer) continue;
    if (p.type.base == fx::BaseType::String && p.var->initializer->kind == fx::Expr::Kind::String) {
      p.string_value = p.var->initializer->text;
      continue;
    }
    if (!p.numeric()) continue;
    std::vector<double> init;
    flatten_initializer(fx, *p.var->initializer, init);
    // A scalar initializer of a vector or matrix fills every component (float4 c = 0.5;).
    if (init.size() == 1 && p.words() > 1 && p.var->initializer->kind != fx::Expr::Kind::InitList)
      init.assign(p.words(), init[0]);
    store(h, init);
  }
}

Handle ParameterStore::find_top(const std::string& name) const {
  for (Handle h : top_level)
    if (params[size_t(h)].name == name) return h;
  return kNoHandle;
}

Handle ParameterStore::by_name(Handle parent, const std::string& name) const {
  Handle cur = parent;
  size_t i = 0;
  while (i < name.size()) {
    size_t j = i;
    while (j < name.size() && name[j] != '.' && name[j] != '[') ++j;
    std::string part = name.substr(i, j - i);
    Handle next = kNoHandle;
    if (cur == kNoHandle) {
      next = find_top(part);
    } else {
      const Param& p = params[size_t(cur)];
      if (p.elements == 0)
        for (Handle c : p.children)
          if (params[size_t(c)].name == part) next = c;
    }
    if (next == kNoHandle) return kNoHandle;
    cur = next;
    i = j;
    while (i < name.size() && name[i] == '[') {
      size_t close = name.find(']', i);
      if (close == std::string::npos) return kNoHandle;
      char* end = nullptr;
      long idx = std::strtol(name.c_str() + i + 1, &end, 10);
      if (end != name.c_str() + close || idx < 0) return kNoHandle;
      const Param& arr = params[size_t(cur)];
      if (arr.elements == 0 || uint32_t(idx) >= arr.elements) return kNoHandle;
      cur = arr.children[size_t(idx)];
      i = close + 1;
    }
    if (i < name.size() && name[i] == '.') ++i;
  }
  return cur;
}

// Writes values into a parameter with D3DX's conversions (to int by truncation, to bool by
// non-zero); fewer values than the parameter holds leave the rest alone.
void ParameterStore::store(Handle h, const std::vector<double>& v) {
  const Param& p = params[size_t(h)];
  size_t n = std::min<size_t>(v.size(), p.words());
  std::function<void(const Param&, size_t&)> write = [&](const Param& q, size_t& k) {
    if (q.type.base == fx::BaseType::Struct || q.elements > 0) {
      for (Handle c : q.children) write(params[size_t(c)], k);
      return;
    }
    for (uint32_t i = 0; i < q.words() && k < n; ++i, ++k) {
      double x = v[k];
      uint32_t& dst = values[q.offset + i];
      if (q.type.base == fx::BaseType::Bool)
        dst = x != 0 ? 1u : 0u;
      else if (q.is_int())
        dst = uint32_t(int32_t(x));
      else
        dst = float_bits(float(x));
    }
  };
  size_t k = 0;
  write(p, k);
}

std::vector<double> ParameterStore::load(Handle h) const {
  std::vector<double> out;
  const Param& p = params[size_t(h)];
  std::function<void(const Param&)> read = [&](const Param& q) {
    if (q.type.base == fx::BaseType::Struct || q.elements > 0) {
      for (Handle c : q.children) read(params[size_t(c)]);
      return;
    }
    for (uint32_t i = 0; i < q.words(); ++i) {
      uint32_t w = values[q.offset + i];
      if (q.type.base == fx::BaseType::Bool)
        out.push_back(w ? 1.0 : 0.0);
      else if (q.is_int())
        out.push_back(double(int32_t(w)));
      else
        out.push_back(double(bits_float(w)));
    }
  };
  read(p);
  return out;
}

std::optional<double> ParameterStore::current_value(const std::string& name) const {
  Handle h = find_top(name);
  if (h != kNoHandle && params[size_t(h)].numeric() &&
      params[size_t(h)].type.base != fx::BaseType::Struct)
    return load(h).at(0);
  return std::nullopt;
}

void ParameterStore::fill_block(const fx::StageReflection& r, std::vector<uint8_t>& block) const {
  block.assign(r.has_globals ? r.globals.size : 0, 0);
  if (!r.has_globals) return;
  std::function<void(const fx::UniformField&, Handle, uint32_t)> write =
      [&](const fx::UniformField& f, Handle h, uint32_t base) {
        const Param& p = params[size_t(h)];
        uint32_t count = f.array_size ? f.array_size : 1;
        for (uint32_t e = 0; e < count; ++e) {
          Handle eh = p.elements ? (e < p.children.size() ? p.children[e] : kNoHandle) : h;
          if (eh == kNoHandle) break;
          const Param& q = params[size_t(eh)];
          uint32_t at = base + f.offset + e * f.array_stride;
          if (f.scalar == fx::ScalarKind::Struct) {
            for (const fx::UniformField& m : f.members)
              for (Handle c : q.children)
                if (params[size_t(c)].name == m.name) write(m, c, at);
            continue;
          }
          auto word = [&](uint32_t i) { return values[q.offset + i]; };
          auto put = [&](uint32_t byte, uint32_t w) {
            if (byte + 4 <= block.size()) std::memcpy(&block[byte], &w, 4);
          };
          if (f.is_matrix) {
            uint32_t R = q.type.rows, C = q.type.cols;
            // HLSL column_major (GL row_major in the block): register j holds column j.
            for (uint32_t r2 = 0; r2 < R; ++r2)
              for (uint32_t c = 0; c < C; ++c) {
                uint32_t w = word(r2 * C + c);
                put(at + matrix_element_offset(f, r2, c), w);
              }
          } else {
            for (uint32_t c = 0; c < q.elem_size && c < 4; ++c) put(at + c * 4, word(c));
          }
        }
      };
  for (const fx::UniformField& f : r.globals.fields) {
    if (f.internal) continue;
    if (Handle h = find_top(f.name); h != kNoHandle) write(f, h, 0);
  }
}

void ParameterStore::overlay_device_constants(const fx::StageReflection& r,
                                              std::vector<uint8_t>& block,
                                              const ShaderConstants& dc, ShaderStage stage,
                                              uint64_t since) const {
  auto put = [&](uint32_t byte, uint32_t w) {
    if (byte + 4 <= block.size()) std::memcpy(&block[byte], &w, 4);
  };
  for (const fx::UniformField& f : r.globals.fields) {
    if (f.internal || f.scalar == fx::ScalarKind::Struct) continue;
    Handle h = find_top(f.name);
    if (h == kNoHandle || !params[size_t(h)].var) continue;
    const Param& p = params[size_t(h)];
    auto reg = parse_register(p.var->register_binding, stage);
    if (!reg || reg->first == 's' || reg->first == 't') continue;
    bool is_int = f.scalar != fx::ScalarKind::Float;
    // The register arrays of asm shaders (fx9asmN_c/_i/_b) hold no values of the effect's own:
    // an asm shader has no constant table, so D3DX's BeginPass sets none of its registers and
    // device constants set before it stay (Wine's cnd_test sets c1, c2 before drawing).
    uint64_t after = p.var->name.rfind("fx9asm", 0) == 0 ? 0 : since;
    // A register's value as the field's scalar type.
    auto word = [&](uint32_t index, uint32_t component) -> std::optional<uint32_t> {
      if (reg->first == 'c') {
        if (index >= dc.f.size() || dc.f_stamp[index] <= after) return std::nullopt;
        float v = dc.f[index][component];
        return is_int ? uint32_t(int32_t(v)) : float_bits(v);
      }
      if (reg->first == 'i') {
        if (index >= dc.i.size() || dc.i_stamp[index] <= after) return std::nullopt;
        int32_t v = dc.i[index][component];
        return is_int ? uint32_t(v) : float_bits(float(v));
      }
      if (reg->first == 'b') {
        if (index >= dc.b.size() || dc.b_stamp[index] <= after) return std::nullopt;
        return is_int ? uint32_t(dc.b[index]) : float_bits(dc.b[index] ? 1.0f : 0.0f);
      }
      return std::nullopt;
    };
    uint32_t R = p.type.rows, C = p.type.cols;
    // D3D9 registers: HLSL column_major (the default) holds column j in register j, row_major
    // row j. The block's f.row_major is GL's flag, the opposite of HLSL's.
    bool hlsl_row_major = !f.row_major;
    uint32_t per_element = !f.is_matrix ? 1 : hlsl_row_major ? R : C;
    uint32_t count = f.array_size ? f.array_size : 1;
    for (uint32_t e = 0; e < count; ++e) {
      uint32_t base = reg->second + e * per_element, at = f.offset + e * f.array_stride;
      if (!f.is_matrix) {
        for (uint32_t c = 0; c < R * C && c < 4; ++c)
          if (auto w = word(base, c)) put(at + c * 4, *w);
        continue;
      }
      for (uint32_t r2 = 0; r2 < R; ++r2)
        for (uint32_t c = 0; c < C; ++c) {
          auto w = hlsl_row_major ? word(base + r2, c) : word(base + c, r2);
          if (!w) continue;
          put(at + matrix_element_offset(f, r2, c), *w);
        }
    }
  }
}

std::string ParameterStore::join(EffectPool::Impl& pool) {
  pool_ = &pool;
  for (Handle h : top_level) {
    const Param& p = params[size_t(h)];
    if (!p.var || !p.var->has_storage("shared")) continue;
    std::string signature = p.type.name;
    for (uint32_t d : p.var->array_dims) signature += "[" + std::to_string(d) + "]";
    signature += "/" + std::to_string(p.words());
    auto [it, created] = pool.entries.try_emplace(p.name);
    if (created) {
      it->second.signature = signature;
      it->second.words.assign(values.begin() + p.offset, values.begin() + p.offset + p.words());
      it->second.string_value = p.string_value;
    } else if (it->second.signature != signature) {
      return "shared parameter '" + p.name + "' is " + signature + " here but " +
             it->second.signature + " in the effect pool";
    }
    shared_.push_back(h);
  }
  pulled_ = ~uint64_t(0);  // take the pool's values
  pull();
  return "";
}

void ParameterStore::push() {
  if (!pool_ || shared_.empty()) return;
  for (Handle h : shared_) {
    const Param& p = params[size_t(h)];
    PoolEntry& e = pool_->entries[p.name];
    std::copy(values.begin() + p.offset, values.begin() + p.offset + p.words(), e.words.begin());
    e.texture = p.texture;
    e.string_value = p.string_value;
  }
  pulled_ = ++pool_->version;
}

void ParameterStore::pull() {
  if (!pool_ || pulled_ == pool_->version) return;
  for (Handle h : shared_) {
    Param& p = params[size_t(h)];
    const PoolEntry& e = pool_->entries.at(p.name);
    std::copy(e.words.begin(), e.words.end(), values.begin() + p.offset);
    p.texture = e.texture;
    p.string_value = e.string_value;
  }
  pulled_ = pool_->version;
}

}  // namespace rt
