#include "d3d10_objects.h"

#include <algorithm>
#include <map>
#include <set>

#include "fx/states.h"
#include "fx/validate.h"

namespace fx {

namespace {

bool is_sampling_method(const std::string& m) {
  return m == "Sample" || m == "SampleLevel" || m == "SampleBias" || m == "SampleGrad" ||
         m == "SampleCmp" || m == "SampleCmpLevelZero";
}

// D3DCMPFUNC of a comparison sampler's ComparisonFunc; D3D10's default is NEVER.
uint32_t comparison_func(const Effect& fx, const std::string& sampler) {
  const Variable* v = fx.find_variable(sampler);
  if (!v || !v->initializer || v->initializer->kind != Expr::Kind::SamplerState) return 1;
  for (const StateAssignment& s : v->initializer->states) {
    const StateInfo* info = find_sampler_state(s.name);
    if (!info || info->d3d_id != kComparisonFuncState || !s.value) continue;
    if (auto value = eval_number(fx, *s.value, info)) return uint32_t(*value);
  }
  return 1;
}

std::unique_ptr<Expr> name_expr(const std::string& name, SourceLoc loc) {
  auto e = std::make_unique<Expr>();
  e->kind = Expr::Kind::Name;
  e->text = name;
  e->loc = loc;
  return e;
}

StateAssignment state(const std::string& name, std::unique_ptr<Expr> value, SourceLoc loc) {
  StateAssignment s;
  s.name = name;
  s.value = std::move(value);
  s.loc = s.value_loc = loc;
  return s;
}

// A D3D10 object parameter (Texture2D t, SamplerState s): D3D9 samplers pass through glslang.
bool is_object_param(const Param& p) {
  if (p.type.base == BaseType::Texture) return true;
  return p.type.base == BaseType::Sampler &&
         (iequals(p.type.name, "SamplerState") || iequals(p.type.name, "SamplerComparisonState"));
}

bool has_object_params(const Function& f) {
  return f.is_definition && std::any_of(f.params.begin(), f.params.end(), is_object_param);
}

// A global texture or sampler object an argument names, or "".
std::string global_object(const Effect& fx, const std::string& name) {
  const Variable* v = fx.find_variable(name);
  if (!v || !v->array_dims.empty()) return "";
  return v->type.base == BaseType::Texture || v->type.base == BaseType::Sampler ? v->name : "";
}

// The tokens of an argument (or parameter) list to drop so that the entries `objects` names go
// and the rest keep one comma between each: the comma after a kept entry stays unless it is the
// last kept one. The parentheses stay.
std::set<uint32_t> dropped_tokens(const std::vector<TokenRange>& entries,
                                  const std::vector<std::string>& objects, uint32_t close) {
  auto dropped = [&](size_t k) { return k < objects.size() && !objects[k].empty(); };
  std::set<uint32_t> out;
  size_t last_kept = entries.size();
  for (size_t k = 0; k < entries.size(); ++k)
    if (!dropped(k)) last_kept = k;
  for (size_t k = 0; k < entries.size(); ++k) {
    if (dropped(k))
      for (uint32_t j = entries[k].begin; j < entries[k].end; ++j) out.insert(j);
    uint32_t comma = entries[k].end;  // the ',' after entry k, or the ')'
    if (comma < close && (dropped(k) || k == last_kept || last_kept == entries.size()))
      out.insert(comma);
  }
  return out;
}

// Functions that take D3D10 objects (`float4 f(Texture2D t, SamplerState s, float2 uv)`, or an
// entry point's `uniform Texture2D t` bound by its compile arguments) are specialised for the
// global objects each call passes: a clone without those parameters, the objects named in its
// body, so the lowering below sees global texture-object calls as everywhere else. Calls inside
// a function that is itself specialised are resolved on the next round.
class ObjectSpecialiser {
 public:
  explicit ObjectSpecialiser(Effect& fx) : fx_(fx) {}

  void run() {
    for (int round = 0; round < 8; ++round) {
      bool changed = false;
      for (size_t g = 0; g < fx_.functions.size(); ++g) changed |= calls_in(g);
      for (Technique& t : fx_.techniques)
        for (Pass& p : t.passes)
          for (StateAssignment& s : p.states)
            if (s.value) changed |= compiles_in(*s.value);
      for (Variable& v : fx_.variables)
        if (v.initializer) changed |= compiles_in(*v.initializer);
      if (!changed) return;
    }
  }

 private:
  // The overload of `name` that a call with `args` arguments reaches and that takes objects.
  const Function* callee(const std::string& name, size_t args, bool uniform_only) {
    for (const Function* f : fx_.find_functions(name)) {
      if (!has_object_params(*f)) continue;
      size_t n = 0;
      for (const Param& p : f->params) n += !uniform_only || p.is_uniform();
      if (n == args) return f;
    }
    return nullptr;
  }

  bool calls_in(size_t g) {
    if (!fx_.functions[g].is_definition) return false;
    bool changed = false;
    auto& t = fx_.tokens;
    const TokenRange range = fx_.functions[g].tokens;  // clones go after it, not into it
    const uint32_t own_name = name_token(fx_.functions[g]);
    for (uint32_t i = range.begin; i + 1 < range.end; ++i) {
      if (i == own_name || !t[i].is_ident() || !t[i + 1].is("(") || (i > 0 && t[i - 1].is(".")))
        continue;
      uint32_t close = 0;
      std::vector<TokenRange> args = call_arguments(t, i + 1, uint32_t(t.size()), close);
      const Function* f = callee(t[i].text, args.size(), false);
      if (!f) continue;
      std::vector<std::string> objects(f->params.size());
      bool all_global = true;
      for (size_t k = 0; k < f->params.size(); ++k) {
        if (!is_object_param(f->params[k])) continue;
        objects[k] =
            args[k].end == args[k].begin + 1 ? global_object(fx_, t[args[k].begin].text) : "";
        all_global = all_global && !objects[k].empty();
      }
      if (!all_global) continue;
      t[i].text = clone_for(*f, objects);
      // Drop the object arguments: blank tokens spell as nothing.
      for (uint32_t j : dropped_tokens(args, objects, close)) blank(t[j]);
      changed = true;
    }
    // What the body reaches now: the clones, no longer the functions they replace.
    if (changed) fx_.functions[g].referenced = identifiers_in(t, range);
    return changed;
  }

  bool compiles_in(Expr& e) {
    bool changed = false;
    if (e.kind == Expr::Kind::Compile) {
      if (const Function* f = callee(e.name, e.children.size(), true)) {
        std::vector<std::string> objects(f->params.size());
        std::vector<size_t> drop;
        bool all_global = true;
        size_t u = 0;
        for (size_t k = 0; k < f->params.size(); ++k) {
          if (!f->params[k].is_uniform()) continue;
          if (is_object_param(f->params[k])) {
            const Expr& a = *e.children[u];
            objects[k] = a.kind == Expr::Kind::Name ? global_object(fx_, a.text) : "";
            all_global = all_global && !objects[k].empty();
            drop.push_back(u);
          }
          ++u;
        }
        if (all_global) {
          e.name = clone_for(*f, objects);
          for (auto it = drop.rbegin(); it != drop.rend(); ++it)
            e.children.erase(e.children.begin() + long(*it));
          changed = true;
        }
      }
    }
    for (auto& c : e.children)
      if (c) changed |= compiles_in(*c);
    return changed;
  }

  // The token naming the function in its definition.
  uint32_t name_token(const Function& f) const {
    for (uint32_t i = f.tokens.begin; i + 1 < f.tokens.end; ++i)
      if (fx_.tokens[i].is_ident() && fx_.tokens[i].text == f.name && fx_.tokens[i + 1].is("("))
        return i;
    return f.tokens.begin;
  }

  static void blank(Token& t) {
    t.kind = TokenKind::Punct;
    t.text.clear();
  }

  std::string clone_for(const Function& f, const std::vector<std::string>& objects) {
    std::string name = f.name + "_fx9";
    for (const std::string& o : objects)
      if (!o.empty()) name += "_" + o;
    for (const Function& existing : fx_.functions)
      if (existing.name == name) return name;
    // Copy what is needed before fx_.functions grows.
    Function c;
    c.name = name;
    c.return_type = f.return_type;
    c.return_type_tokens = f.return_type_tokens;
    c.return_semantic = f.return_semantic;
    c.loc = f.loc;
    std::map<std::string, std::string> rename;
    for (size_t k = 0; k < f.params.size(); ++k) {
      if (objects[k].empty())
        c.params.push_back(f.params[k]);
      else
        rename[f.params[k].name] = objects[k];
    }
    uint32_t at_name = name_token(f);
    uint32_t close = 0;
    std::vector<TokenRange> params = call_arguments(fx_.tokens, at_name + 1, f.tokens.end, close);
    std::set<uint32_t> drop = dropped_tokens(params, objects, close);
    std::vector<Token> body;
    for (uint32_t i = f.tokens.begin; i < f.tokens.end; ++i) {
      if (drop.count(i)) continue;
      Token tok = fx_.tokens[i];
      if (i == at_name) tok.text = name;
      if (i > close && tok.is_ident() && rename.count(tok.text) && !fx_.tokens[i - 1].is("."))
        tok.text = rename[tok.text];
      body.push_back(std::move(tok));
    }
    uint32_t begin = uint32_t(fx_.tokens.size() - 1);  // before the End token
    fx_.tokens.insert(fx_.tokens.end() - 1, body.begin(), body.end());
    c.tokens = {begin, begin + uint32_t(body.size())};
    c.referenced = identifiers_in(fx_.tokens, c.tokens);
    size_t original = size_t(&f - fx_.functions.data());
    fx_.functions.push_back(std::move(c));
    uint32_t index = uint32_t(fx_.functions.size() - 1);
    auto it = std::find_if(fx_.items.begin(), fx_.items.end(), [&](const Item& item) {
      return item.kind == Item::Kind::Function && item.index == original;
    });
    fx_.items.insert(it == fx_.items.end() ? it : it + 1, {Item::Kind::Function, index});
    return name;
  }

  Effect& fx_;
};

}  // namespace

std::string combined_sampler_name(const std::string& texture, const std::string& sampler) {
  return "fx9_" + texture + "_" + (sampler.empty() ? std::string("load") : sampler);
}

std::string texture_size_uniform(const std::string& texture) {
  return kTextureSizePrefix + texture;
}

std::optional<ObjectCall> match_object_call(const Effect& fx, uint32_t i, uint32_t end) {
  const auto& t = fx.tokens;
  if (i + 3 >= end || !t[i].is_ident() || !t[i + 1].is(".") || !t[i + 2].is_ident() ||
      !t[i + 3].is("("))
    return std::nullopt;
  if (i > 0 && t[i - 1].is(".")) return std::nullopt;
  const Variable* tex = fx.find_variable(t[i].text);
  if (!tex || tex->type.base != BaseType::Texture || !tex->array_dims.empty()) return std::nullopt;
  ObjectCall call;
  call.texture = tex->name;
  call.method = t[i + 2].text;
  call.dim = tex->type.dim == TextureDim::Any ? TextureDim::Tex2D : tex->type.dim;
  uint32_t args = i + 4;
  if (is_sampling_method(call.method)) {
    const Variable* s = args < end ? fx.find_variable(t[args].text) : nullptr;
    if (!s || s->type.base != BaseType::Sampler || !s->array_dims.empty() || args + 1 >= end ||
        !t[args + 1].is(","))
      return std::nullopt;
    call.sampler = s->name;
    call.first_kept = args + 2;
  } else if (call.method == "Load" || call.method == "GetDimensions") {
    call.first_kept = args;
  } else {
    return std::nullopt;
  }
  int depth = 0;
  for (uint32_t j = i + 3; j < end; ++j) {
    if (t[j].is("(")) ++depth;
    if (t[j].is(")") && --depth == 0) {
      call.close = j;
      return call;
    }
  }
  return std::nullopt;
}

ObjectCallRewrite rewrite_object_call(const Effect& fx, const ObjectCall& c) {
  std::string tex = std::string("tex") + texture_dim_suffix(c.dim);
  std::string combined = combined_sampler_name(c.texture, c.sampler);
  const std::string& m = c.method;
  if (m == "Sample") return {tex + "(" + combined + ",", ")"};
  if (m == "SampleLevel") return {tex + "lod(" + combined + ", fx9_lod(", "))"};
  if (m == "SampleBias") return {tex + "bias(" + combined + ", fx9_lod(", "))"};
  if (m == "SampleGrad") return {tex + "grad(" + combined + ",", ")"};
  if (m == "SampleCmp" || m == "SampleCmpLevelZero") {
    std::string func = std::to_string(comparison_func(fx, c.sampler));
    return {std::string(m == "SampleCmp" ? "fx9_sample_cmp(" : "fx9_sample_cmp0(") + combined + ",",
            ", " + func + ")"};
  }
  if (m == "Load")
    return {"fx9_load(" + combined + ",", ", " + texture_size_uniform(c.texture) + ")"};
  return {"fx9_dims(" + texture_size_uniform(c.texture) + ",", ")"};  // GetDimensions
}

void lower_d3d10_objects(Effect& fx) {
  ObjectSpecialiser(fx).run();
  std::set<std::string> added;
  std::vector<Variable> samplers;
  for (const Function& f : fx.functions) {
    if (!f.is_definition) continue;
    for (uint32_t i = f.tokens.begin; i < f.tokens.end; ++i) {
      auto call = match_object_call(fx, i, f.tokens.end);
      if (!call || call->method == "GetDimensions") continue;
      std::string name = combined_sampler_name(call->texture, call->sampler);
      if (fx.find_variable(name) || !added.insert(name).second) continue;
      const Variable* tex = fx.find_variable(call->texture);
      Variable v;
      v.name = name;
      v.type.base = BaseType::Sampler;
      v.type.dim = tex->type.dim;
      v.type.name = "sampler";
      v.loc = tex->loc;
      auto block = std::make_unique<Expr>();
      block->kind = Expr::Kind::SamplerState;
      block->loc = tex->loc;
      if (!call->sampler.empty()) {
        const Variable* s = fx.find_variable(call->sampler);
        v.loc = s->loc;
        if (s->initializer && s->initializer->kind == Expr::Kind::SamplerState)
          for (const StateAssignment& st : s->initializer->states)
            if (!iequals(st.name, "Texture"))
              block->states.push_back(state(st.name, st.value->clone(), st.loc));
      } else {
        // Load reads exact texels of a level and zero outside the texture.
        block->states.push_back(state("MipFilter", name_expr("POINT", tex->loc), tex->loc));
        block->states.push_back(state("AddressU", name_expr("BORDER", tex->loc), tex->loc));
        block->states.push_back(state("AddressV", name_expr("BORDER", tex->loc), tex->loc));
        block->states.push_back(state("AddressW", name_expr("BORDER", tex->loc), tex->loc));
      }
      auto ref = std::make_unique<Expr>();
      ref->kind = Expr::Kind::TextureRef;
      ref->loc = tex->loc;
      ref->children.push_back(name_expr(tex->name, tex->loc));
      block->states.push_back(state("Texture", std::move(ref), tex->loc));
      v.initializer = std::move(block);
      samplers.push_back(std::move(v));
    }
  }
  if (samplers.empty()) return;
  // Declared before the first function, so every use sees them.
  auto first_function = std::find_if(fx.items.begin(), fx.items.end(), [](const Item& it) {
    return it.kind == Item::Kind::Function;
  });
  std::vector<Item> items;
  for (Variable& v : samplers) {
    fx.variables.push_back(std::move(v));
    items.push_back({Item::Kind::Variable, uint32_t(fx.variables.size() - 1)});
  }
  fx.items.insert(first_function, items.begin(), items.end());
}

const char* object_call_helpers() {
  return R"(float4 fx9_lod(float u, float l) { return float4(u, 0, 0, l); }
float4 fx9_lod(float2 uv, float l) { return float4(uv, 0, l); }
float4 fx9_lod(float3 uvw, float l) { return float4(uvw, l); }
float fx9_compare(float ref, float texel, int func) {
  int outcome = ref < texel ? 1 : (ref == texel ? 2 : 4);
  return ((func - 1) & outcome) != 0 ? 1.0 : 0.0;
}
float fx9_sample_cmp(sampler2D s, float2 uv, float ref, int func) { return fx9_compare(ref, tex2D(s, uv).r, func); }
float fx9_sample_cmp(samplerCUBE s, float3 uv, float ref, int func) { return fx9_compare(ref, texCUBE(s, uv).r, func); }
float fx9_sample_cmp0(sampler2D s, float2 uv, float ref, int func) { return fx9_compare(ref, tex2Dlod(s, float4(uv, 0, 0)).r, func); }
float fx9_sample_cmp0(samplerCUBE s, float3 uv, float ref, int func) { return fx9_compare(ref, texCUBElod(s, float4(uv, 0)).r, func); }
float4 fx9_load(sampler1D s, int2 p, float4 size) { return tex1Dlod(s, float4((p.x + 0.5) / max(floor(size.x / exp2(p.y)), 1.0), 0, 0, p.y)); }
float4 fx9_load(sampler2D s, int3 p, float4 size) { return tex2Dlod(s, float4((float2(p.xy) + 0.5) / max(floor(size.xy / exp2(p.z)), 1.0), 0, p.z)); }
float4 fx9_load(sampler3D s, int4 p, float4 size) { return tex3Dlod(s, float4((float3(p.xyz) + 0.5) / max(floor(size.xyz / exp2(p.w)), 1.0), p.w)); }
void fx9_dims(float4 size, out float w) { w = size.x; }
void fx9_dims(float4 size, out uint w) { w = uint(size.x); }
void fx9_dims(float4 size, out int w) { w = int(size.x); }
void fx9_dims(float4 size, out float w, out float h) { w = size.x; h = size.y; }
void fx9_dims(float4 size, out uint w, out uint h) { w = uint(size.x); h = uint(size.y); }
void fx9_dims(float4 size, out int w, out int h) { w = int(size.x); h = int(size.y); }
void fx9_dims(float4 size, out float w, out float h, out float d) { w = size.x; h = size.y; d = size.z; }
void fx9_dims(float4 size, out uint w, out uint h, out uint d) { w = uint(size.x); h = uint(size.y); d = uint(size.z); }
void fx9_dims(float4 size, uint mip, out float w, out float h, out float levels) { w = max(floor(size.x / exp2(mip)), 1.0); h = max(floor(size.y / exp2(mip)), 1.0); levels = size.w; }
void fx9_dims(float4 size, uint mip, out uint w, out uint h, out uint levels) { w = uint(max(floor(size.x / exp2(mip)), 1.0)); h = uint(max(floor(size.y / exp2(mip)), 1.0)); levels = uint(size.w); }
)";
}

}  // namespace fx
