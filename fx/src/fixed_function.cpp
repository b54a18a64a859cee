#include "fixed_function.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "fx/states.h"

namespace fx {

namespace {

// D3DTOP_*, D3DTA_*, D3DTSS_TCI_*, D3DTTFF_*, D3DLIGHT_*, D3DFOG_*, D3DMCS_*.
enum : uint32_t {
  kOpDisable = 1,
  kOpSelectArg1,
  kOpSelectArg2,
  kOpModulate,
  kOpModulate2x,
  kOpModulate4x,
  kOpAdd,
  kOpAddSigned,
  kOpAddSigned2x,
  kOpSubtract,
  kOpAddSmooth,
  kOpBlendDiffuseAlpha,
  kOpBlendTextureAlpha,
  kOpBlendFactorAlpha,
  kOpBlendTextureAlphaPm,
  kOpBlendCurrentAlpha,
  kOpPremodulate,
  kOpModulateAlphaAddColor,
  kOpModulateColorAddAlpha,
  kOpModulateInvAlphaAddColor,
  kOpModulateInvColorAddAlpha,
  kOpBumpEnvMap,
  kOpBumpEnvMapLuminance,
  kOpDotProduct3,
  kOpMultiplyAdd,
  kOpLerp,
};
enum : uint32_t { kArgDiffuse = 0, kArgCurrent, kArgTexture, kArgTFactor, kArgSpecular, kArgTemp, kArgConstant };
constexpr uint32_t kArgComplement = 0x10, kArgAlphaReplicate = 0x20;
constexpr uint32_t kTciCameraNormal = 0x10000, kTciCameraPosition = 0x20000,
                   kTciCameraReflection = 0x30000, kTciSphereMap = 0x40000;
constexpr uint32_t kTtffProjected = 256;
enum : uint32_t { kLightPoint = 1, kLightSpot, kLightDirectional };
enum : uint32_t { kFogNone = 0, kFogExp, kFogExp2, kFogLinear };
enum : uint32_t { kMcsMaterial = 0, kMcsColor1, kMcsColor2 };

std::string flt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  std::string s = b;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

// A pass's states, as values (what selects code) and as HLSL expressions (what stays a uniform).
class PassStates {
 public:
  PassStates(const Effect& fx, const Pass& pass, const ValueLookup* values)
      : fx_(fx), pass_(pass), values_(values) {}

  // The last assignment of `name` (at `index`; -1: an unindexed state, or index 0).
  const StateAssignment* find(const char* name, int index = -1) const {
    const StateAssignment* hit = nullptr;
    for (const StateAssignment& s : pass_.states) {
      if (!iequals(s.name, name)) continue;
      int i = 0;
      if (s.index) {
        auto v = eval_number(fx_, *s.index, nullptr, values_);
        if (!v) continue;
        i = int(*v);
      }
      if (i == std::max(index, 0)) hit = &s;
    }
    return hit;
  }
  bool has(const char* name, int index = -1) const { return find(name, index) != nullptr; }

  uint32_t get(const char* name, int index, uint32_t fallback) const {
    const StateAssignment* s = find(name, index);
    if (!s) return fallback;
    auto v = eval_number(fx_, *s->value, find_pass_state(name), values_);
    return v ? uint32_t(int64_t(*v)) : fallback;
  }
  // An HLSL expression of n floats for a vector, colour or scalar state; `fallback` when unset.
  std::string vec(const char* name, int index, uint32_t n, const std::string& fallback) const {
    const StateAssignment* s = find(name, index);
    if (!s) return fallback;
    const StateInfo* info = find_pass_state(name);
    return value(*s->value, n, info && info->kind == ValueKind::Color);
  }
  // A float4x4 expression, or "" when unset.
  std::string matrix(const char* name, int index) const {
    const StateAssignment* s = find(name, index);
    if (!s) return "";
    const Expr* e = strip(*s->value);
    if (e->kind == Expr::Kind::InitList && e->children.size() == 16) {
      std::string t = "float4x4(";
      for (size_t k = 0; k < 16; ++k) t += (k ? ", " : "") + expr_to_hlsl(*e->children[k]);
      return t + ")";
    }
    return "(" + expr_to_hlsl(*e) + ")";
  }

  const Effect& effect() const { return fx_; }

 private:
  static const Expr* strip(const Expr& e) {
    const Expr* p = &e;
    while (p->kind == Expr::Kind::TextureRef && !p->children.empty()) p = p->children[0].get();
    return p;
  }

  std::string value(const Expr& e0, uint32_t n, bool color) const {
    const Expr* e = strip(e0);
    std::string type = n == 1 ? "float" : "float" + std::to_string(n);
    auto pad = [&](std::vector<std::string> parts) {
      parts.resize(n, parts.empty() ? "0.0" : (color && parts.size() == 3 ? "1.0" : "0.0"));
      if (n == 1) return "(" + parts[0] + ")";
      std::string t = type + "(";
      for (size_t k = 0; k < parts.size(); ++k) t += (k ? ", " : "") + parts[k];
      return t + ")";
    };
    if (e->kind == Expr::Kind::InitList ||
        (e->kind == Expr::Kind::Call && builtin_type(e->text) && e->name != "cast")) {
      std::vector<std::string> parts;
      for (const auto& c : e->children) parts.push_back("float(" + expr_to_hlsl(*c) + ")");
      if (parts.size() > n) parts.resize(n);
      return pad(parts);
    }
    const Variable* named = e->kind == Expr::Kind::Name ? fx_.find_variable(e->text) : nullptr;
    std::optional<double> constant;
    if (color && !(named && named->type.base != BaseType::Int && named->type.base != BaseType::Uint))
      constant = eval_number(fx_, *e, nullptr, values_);
    if (constant) {
      // D3DCOLOR 0xAARRGGBB (TextureFactor = -1 is opaque white).
      uint32_t v = uint32_t(int64_t(*constant));
      std::vector<std::string> c = {flt(((v >> 16) & 255) / 255.0), flt(((v >> 8) & 255) / 255.0),
                                    flt((v & 255) / 255.0), flt(((v >> 24) & 255) / 255.0)};
      c.resize(n);
      return pad(c);
    }
    if (e->kind == Expr::Kind::Int || e->kind == Expr::Kind::Float) {
      auto v = eval_number(fx_, *e, nullptr, values_);
      return pad({flt(v.value_or(0))});
    }
    std::string text = "(" + expr_to_hlsl(*e) + ")";
    // The expression's own vector size (g_vLightPos[0] is a float3, v1 * v2 a float4).
    uint32_t cols = vector_components(fx_, *e).value_or(n);
    if (cols == n) return n == 1 ? "float" + text : type + text;
    if (cols > n) return "(" + text + ")." + std::string("xyzw").substr(0, n);
    std::string t = type + "(" + text;
    for (uint32_t k = cols; k < n; ++k) t += color && k == 3 ? ", 1.0" : ", 0.0";
    return t + ")";
  }

  const Effect& fx_;
  const Pass& pass_;
  const ValueLookup* values_;
};

// Whether stage n has a texture: the pass binds one with Texture[n] or Sampler[n].
const Expr* stage_texture(const PassStates& st, int n, TextureDim& dim) {
  dim = TextureDim::Tex2D;
  for (const char* state : {"Texture", "Sampler"}) {
    const StateAssignment* s = st.find(state, n);
    if (!s) continue;
    const Expr* e = s->value.get();
    while (e->kind == Expr::Kind::TextureRef) e = e->children[0].get();
    if (e->kind == Expr::Kind::Null || (e->kind == Expr::Kind::Int && e->text == "0")) return nullptr;
    if (e->kind == Expr::Kind::Name)
      if (const Variable* v = st.effect().find_variable(e->text))
        if (v->type.dim == TextureDim::Cube || v->type.dim == TextureDim::Tex3D) dim = v->type.dim;
    return e;
  }
  return nullptr;
}

}  // namespace

std::string stage_sampler_name(uint32_t stage, TextureDim dim) {
  std::string name = "fx9stage" + std::to_string(stage);
  if (dim == TextureDim::Cube) name += "_cube";
  if (dim == TextureDim::Tex3D) name += "_3d";
  if (dim == TextureDim::Tex1D) name += "_1d";
  return name;
}

bool uses_fixed_function_transform(const Effect& fx, const Pass& pass, const ValueLookup* values) {
  PassStates st(fx, pass, values);
  if (st.has("FVF")) return (st.get("FVF", -1, 0x4) & 0x400e) != 0x4;  // the position bits
  // States that only mean something to transformed vertices. Switches set to their "off"
  // value (Lighting = FALSE, as post-processing passes write defensively) do not count.
  static const char* kAlways[] = {"WorldTransform",  "ViewTransform",    "ProjectionTransform",
                                  "LightType",       "MaterialDiffuse",  "MaterialAmbient",
                                  "MaterialEmissive", "MaterialSpecular", "TextureTransform"};
  for (const StateAssignment& s : pass.states)
    for (const char* name : kAlways)
      if (iequals(s.name, name)) return true;
  if (st.get("Lighting", -1, 0) || st.get("NormalizeNormals", -1, 0) || st.get("FogVertexMode", -1, 0))
    return true;
  for (int i = 0; i < 8; ++i)
    if (st.get("LightEnable", i, 0) || (st.get("TexCoordIndex", i, 0) & 0xffff0000u)) return true;
  return false;
}

bool uses_table_fog(const Effect& fx, const Pass& pass, const ValueLookup* values) {
  PassStates st(fx, pass, values);
  return st.get("FogEnable", -1, 0) != 0 && st.get("FogTableMode", -1, kFogNone) != kFogNone;
}

namespace {

struct TextureStage {
  uint32_t color_op, alpha_op, carg[3], aarg[3], result;
  uint32_t tci, ttff;
  bool has_texture;
  TextureDim dim;
};

std::vector<TextureStage> active_stages(const PassStates& st) {
  std::vector<TextureStage> out;
  for (int i = 0; i < 8; ++i) {
    TextureStage s{};
    s.color_op = st.get("ColorOp", i, i == 0 ? kOpModulate : kOpDisable);
    if (s.color_op == kOpDisable || s.color_op == 0) break;
    s.alpha_op = st.get("AlphaOp", i, i == 0 ? kOpSelectArg1 : kOpDisable);
    s.carg[0] = st.get("ColorArg0", i, kArgCurrent);
    s.carg[1] = st.get("ColorArg1", i, kArgTexture);
    s.carg[2] = st.get("ColorArg2", i, kArgCurrent);
    s.aarg[0] = st.get("AlphaArg0", i, kArgCurrent);
    s.aarg[1] = st.get("AlphaArg1", i, kArgTexture);
    s.aarg[2] = st.get("AlphaArg2", i, kArgCurrent);
    s.result = st.get("ResultArg", i, kArgCurrent);
    s.tci = st.get("TexCoordIndex", i, uint32_t(i));
    s.ttff = st.get("TextureTransformFlags", i, 0);
    s.has_texture = stage_texture(st, i, s.dim) != nullptr;
    out.push_back(s);
  }
  return out;
}

bool fog_on(const PassStates& st) {
  return st.get("FogEnable", -1, 0) != 0;
}

// D3D9's fog factor of distance `d` ("Fog Formulas"): LINEAR, EXP or EXP2; "" for another mode.
std::string fog_factor(const PassStates& st, uint32_t mode, const std::string& d) {
  std::string dens = st.vec("FogDensity", -1, 1, "1.0"), end = st.vec("FogEnd", -1, 1, "1.0");
  // FogStart == FogEnd fogs everything, as the drivers do (Wine's fog_test, start = end = 512).
  std::string start = st.vec("FogStart", -1, 1, "0.0");
  if (mode == kFogLinear)
    return "(" + end + " == " + start + " ? 0.0 : (" + end + " - " + d + ") / (" + end + " - " + start + "))";
  if (mode == kFogExp) return "exp(-" + d + " * " + dens + ")";
  if (mode == kFogExp2) return "exp(-(" + d + " * " + dens + ") * (" + d + " * " + dens + "))";
  return "";
}

}  // namespace

bool flat_shading(const Effect& fx, const Pass& pass, const ValueLookup* values) {
  return PassStates(fx, pass, values).get("ShadeMode", -1, 2) == 1;
}

bool fog_enabled(const Effect& fx, const Pass& pass, const ValueLookup* values) {
  return fog_on(PassStates(fx, pass, values));
}

bool fogs_by_pixel_depth(const Effect& fx, const Pass& pass, const ValueLookup* values, const FogInput& in) {
  return uses_table_fog(fx, pass, values) && !(in.from_generated_vertex_stage && !in.varying.empty());
}

std::string fog_blend(const Effect& fx, const Pass& pass, const ValueLookup* values, const FogInput& in,
                      const std::string& color) {
  PassStates st(fx, pass, values);
  uint32_t table = st.get("FogTableMode", -1, kFogNone);
  std::string f;
  if (table != kFogNone) {
    // Table fog: the formula of the depth (EXP2 for modes beyond it, as D3D9 clamps them).
    std::string depth = fogs_by_pixel_depth(fx, pass, values, in) ? in.pixel_depth : in.varying + ".x";
    f = fog_factor(st, table == kFogLinear || table == kFogExp ? table : kFogExp2, depth);
  } else {
    f = in.varying.empty() ? "0.0" : in.varying + ".x";
  }
  return color + ".rgb = lerp(" + st.vec("FogColor", -1, 4, "float4(0.0, 0.0, 0.0, 0.0)") + ".rgb, " + color +
         ".rgb, saturate(" + f + "));";
}

std::vector<std::string> fixed_function_pixel_inputs(const Effect& fx, const Pass& pass,
                                                     const ValueLookup* values, bool after_ff_vertex) {
  PassStates st(fx, pass, values);
  std::vector<std::string> in = {"COLOR0"};
  std::vector<TextureStage> stages = active_stages(st);
  bool spec = st.get("SpecularEnable", -1, 0) != 0;
  for (size_t i = 0; i < stages.size(); ++i) {
    for (uint32_t a : {stages[i].carg[0], stages[i].carg[1], stages[i].carg[2], stages[i].aarg[0],
                       stages[i].aarg[1], stages[i].aarg[2]})
      if ((a & 7) == kArgSpecular) spec = true;
    if (!stages[i].has_texture) continue;
    uint32_t set = after_ff_vertex ? uint32_t(i) : (stages[i].tci & 0xffff);
    std::string sem = "TEXCOORD" + std::to_string(set);
    if (std::find(in.begin(), in.end(), sem) == in.end()) in.push_back(sem);
  }
  if (spec) in.push_back("COLOR1");
  if (fog_on(st)) in.push_back("FOG0");
  return in;
}

std::vector<std::string> fixed_function_pixel_stage(const FixedFunctionRequest& rq, Diagnostics&) {
  PassStates st(*rq.effect, *rq.pass, rq.values);
  std::vector<TextureStage> stages = active_stages(st);
  std::vector<std::string> params, body;
  // Inputs, corrected to D3D9's pixel centre as the wrapper corrects compiled pixel shaders.
  // ShadeMode = FLAT: the colours are the first vertex's (flat varyings, GL's first-vertex
  // convention set by the runtime).
  bool flat = st.get("ShadeMode", -1, 2) == 1;
  auto input = [&](const std::string& sem, const std::string& name, const std::string& fallback) {
    if (!rq.varyings.count(sem)) {
      body.push_back("float4 " + name + " = " + fallback + ";");
      return;
    }
    bool color = sem.rfind("COLOR", 0) == 0, constant = color && flat;
    std::string interp = constant ? "nointerpolation " : color ? "centroid " : "";
    params.push_back(interp + "in float4 " + name + "_in : " + sem);
    body.push_back("float4 " + name + " = " + (rq.pixel_offset && !constant ? name + "_in - ddy(" + name + "_in) * (1.0 / 128.0)" : name + "_in") + ";");
  };
  input("COLOR0", "fx9_diffuse", "float4(1.0, 1.0, 1.0, 1.0)");
  input("COLOR1", "fx9_specular", "float4(0.0, 0.0, 0.0, 0.0)");
  body.push_back("float4 fx9_current = fx9_diffuse;");
  body.push_back("float4 fx9_temp = float4(0.0, 0.0, 0.0, 0.0);");
  body.push_back("float4 fx9_tfactor = " + st.vec("TextureFactor", -1, 4, "float4(1.0, 1.0, 1.0, 1.0)") + ";");
  std::string bump, luminance;  // the previous stage's BUMPENVMAP offset and luminance
  std::set<uint32_t> declared_sets;  // texture-coordinate inputs already declared
  for (size_t i = 0; i < stages.size(); ++i) {
    const TextureStage& s = stages[i];
    std::string n = std::to_string(i);
    std::string tex = "fx9_tex" + n;
    if (s.has_texture) {
      uint32_t set = rq.transformed_by_fixed_function ? uint32_t(i) : (s.tci & 0xffff);
      std::string tc = "fx9_tc" + std::to_string(set);
      if (declared_sets.insert(set).second) input("TEXCOORD" + std::to_string(set), tc, "float4(0.0, 0.0, 0.0, 1.0)");
      std::string coord = tc;
      std::string sampler = stage_sampler_name(uint32_t(i), s.dim);
      uint32_t count = s.ttff & 0xff;
      std::string fetch;
      if ((s.ttff & kTtffProjected) && count >= 2) {
        std::string w = tc + "." + "xyzw"[count - 1];
        coord = "float4(" + tc + ".xyz / " + w + ", 1.0)";
      }
      // The previous stage's bump offset moves the projected coordinates, undivided: what the
      // drivers do for ps_1_x texbem (Wine's texbem_test, projected rows), which these stages
      // run as.
      if (!bump.empty()) coord = "float4((" + coord + ").xy + " + bump + ", (" + coord + ").zw)";
      if (s.dim == TextureDim::Cube) fetch = "texCUBE(" + sampler + ", (" + coord + ").xyz)";
      else if (s.dim == TextureDim::Tex3D) fetch = "tex3D(" + sampler + ", (" + coord + ").xyz)";
      else fetch = "tex2D(" + sampler + ", (" + coord + ").xy)";
      body.push_back("float4 " + tex + " = " + fetch + ";");
      if (!luminance.empty()) body.push_back(tex + ".rgb *= " + luminance + ";");
    } else {
      // A stage without a texture: an operation reading D3DTA_TEXTURE passes the current
      // colour through (below), as the drivers do, rather than reading opaque white.
      body.push_back("float4 " + tex + " = float4(1.0, 1.0, 1.0, 1.0);");
    }
    bump.clear();
    luminance.clear();
    if (s.color_op == kOpBumpEnvMap || s.color_op == kOpBumpEnvMapLuminance) {
      // The next stage's coordinates move by this stage's own BumpEnvMat times its (du, dv),
      // as the drivers read it (Wine's fixed_function_bumpmap_test sets stage 0's).
      int b = int(i);
      std::string m00 = st.vec("BumpEnvMat00", b, 1, "0.0"), m01 = st.vec("BumpEnvMat01", b, 1, "0.0");
      std::string m10 = st.vec("BumpEnvMat10", b, 1, "0.0"), m11 = st.vec("BumpEnvMat11", b, 1, "0.0");
      body.push_back("float2 fx9_bump" + n + " = float2(" + m00 + " * " + tex + ".r + " + m10 + " * " + tex + ".g, " +
                     m01 + " * " + tex + ".r + " + m11 + " * " + tex + ".g);");
      bump = "fx9_bump" + n;
      if (s.color_op == kOpBumpEnvMapLuminance) {
        body.push_back("float fx9_lum" + n + " = saturate(" + tex + ".b * " + st.vec("BumpEnvLScale", b, 1, "0.0") +
                       " + " + st.vec("BumpEnvLOffset", b, 1, "0.0") + ");");
        luminance = "fx9_lum" + n;
      }
      continue;
    }
    auto arg = [&](uint32_t a) {
      std::string v;
      switch (a & 7) {
        case kArgDiffuse: v = "fx9_diffuse"; break;
        case kArgCurrent: v = i == 0 ? "fx9_diffuse" : "fx9_current"; break;
        case kArgTexture: v = tex; break;
        case kArgTFactor: v = "fx9_tfactor"; break;
        case kArgSpecular: v = "fx9_specular"; break;
        case kArgTemp: v = "fx9_temp"; break;
        default: v = st.vec("Constant", int(i), 4, "float4(0.0, 0.0, 0.0, 0.0)"); break;
      }
      if (a & kArgAlphaReplicate) v = v + ".aaaa";
      if (a & kArgComplement) v = "(1.0 - " + v + ")";
      return v;
    };
    auto op = [&](uint32_t o, const uint32_t args[3]) -> std::string {
      std::string a1 = arg(args[1]), a2 = arg(args[2]), a0 = arg(args[0]);
      switch (o) {
        case kOpSelectArg1: return a1;
        case kOpSelectArg2: return a2;
        case kOpModulate: return a1 + " * " + a2;
        case kOpModulate2x: return "2.0 * " + a1 + " * " + a2;
        case kOpModulate4x: return "4.0 * " + a1 + " * " + a2;
        case kOpAdd: return a1 + " + " + a2;
        case kOpAddSigned: return a1 + " + " + a2 + " - 0.5";
        case kOpAddSigned2x: return "2.0 * (" + a1 + " + " + a2 + " - 0.5)";
        case kOpSubtract: return a1 + " - " + a2;
        case kOpAddSmooth: return a1 + " + " + a2 + " - " + a1 + " * " + a2;
        case kOpBlendDiffuseAlpha: return "lerp(" + a2 + ", " + a1 + ", fx9_diffuse.a)";
        case kOpBlendTextureAlpha: return "lerp(" + a2 + ", " + a1 + ", " + tex + ".a)";
        case kOpBlendFactorAlpha: return "lerp(" + a2 + ", " + a1 + ", fx9_tfactor.a)";
        case kOpBlendTextureAlphaPm: return a1 + " + " + a2 + " * (1.0 - " + tex + ".a)";
        case kOpBlendCurrentAlpha: return "lerp(" + a2 + ", " + a1 + ", " + (i == 0 ? "fx9_diffuse" : "fx9_current") + ".a)";
        case kOpModulateAlphaAddColor: return "float4(" + a1 + ".rgb + " + a1 + ".a * " + a2 + ".rgb, " + a1 + ".a)";
        case kOpModulateColorAddAlpha: return "float4(" + a1 + ".rgb * " + a2 + ".rgb + " + a1 + ".a, " + a1 + ".a)";
        case kOpModulateInvAlphaAddColor: return "float4((1.0 - " + a1 + ".a) * " + a2 + ".rgb + " + a1 + ".rgb, " + a1 + ".a)";
        case kOpModulateInvColorAddAlpha: return "float4((1.0 - " + a1 + ".rgb) * " + a2 + ".rgb + " + a1 + ".a, " + a1 + ".a)";
        case kOpDotProduct3: return "(4.0 * dot(" + a1 + ".rgb - 0.5, " + a2 + ".rgb - 0.5)).xxxx";
        case kOpMultiplyAdd: return a0 + " + " + a1 + " * " + a2;
        case kOpLerp: return "lerp(" + a2 + ", " + a1 + ", " + a0 + ")";
        default: return a1;  // PREMODULATE and the rest: the first argument
      }
    };
    // Whether operation o reads the stage's texture (through the arguments it uses).
    auto reads_texture = [&](uint32_t o, const uint32_t args[3]) {
      if (o == kOpBlendTextureAlpha || o == kOpBlendTextureAlphaPm) return true;
      bool a0 = o == kOpMultiplyAdd || o == kOpLerp, a1 = o != kOpSelectArg2, a2 = o != kOpSelectArg1;
      return (a0 && (args[0] & 7) == kArgTexture) || (a1 && (args[1] & 7) == kArgTexture) ||
             (a2 && (args[2] & 7) == kArgTexture);
    };
    std::string current = i == 0 ? "fx9_diffuse" : "fx9_current";
    bool pass_color = !s.has_texture && reads_texture(s.color_op, s.carg);
    std::string color = pass_color ? current + ".rgb" : "saturate(" + op(s.color_op, s.carg) + ").rgb";
    std::string alpha = s.color_op == kOpDotProduct3 && !pass_color ? "saturate(" + op(s.color_op, s.carg) + ").a"
                        : s.alpha_op == kOpDisable || s.alpha_op == 0 || (!s.has_texture && reads_texture(s.alpha_op, s.aarg))
                            ? current + ".a"
                            : "saturate(" + op(s.alpha_op, s.aarg) + ").a";
    std::string dest = (s.result & 7) == kArgTemp ? "fx9_temp" : "fx9_current";
    body.push_back(dest + " = float4(" + color + ", " + alpha + ");");
  }
  body.push_back("float4 fx9_result = fx9_current;");
  if (st.get("SpecularEnable", -1, 0)) body.push_back("fx9_result.rgb = saturate(fx9_result.rgb + fx9_specular.rgb);");
  if (fog_on(st)) {
    FogInput fog;
    fog.from_generated_vertex_stage = !rq.after_vertex_shader;
    fog.pixel_depth = "fx9_fragcoord.z";
    if (rq.varyings.count("FOG0")) {
      input("FOG0", "fx9_fog", "");
      fog.varying = "fx9_fog";
    }
    if (fogs_by_pixel_depth(*rq.effect, *rq.pass, rq.values, fog))
      params.push_back("in float4 fx9_fragcoord : SV_Position");
    body.push_back(fog_blend(*rq.effect, *rq.pass, rq.values, fog, "fx9_result"));
  }
  body.push_back("fx9_color0 = fx9_result;");
  if (rq.alpha_test) body.push_back("if (!fx9_alpha_pass(fx9_color0.a)) discard;");
  params.push_back("out float4 fx9_color0 : SV_Target0");
  std::vector<std::string> out = {"void fx9_entry("};
  for (size_t k = 0; k < params.size(); ++k) out.push_back("    " + params[k] + (k + 1 < params.size() ? "," : ""));
  out.push_back(") {");
  for (const std::string& l : body) out.push_back("  " + l);
  out.push_back("}");
  return out;
}

std::vector<std::string> fixed_function_vertex_stage(const FixedFunctionRequest& rq, Diagnostics&) {
  PassStates st(*rq.effect, *rq.pass, rq.values);
  std::vector<std::string> params = {"in float4 fx9_pos : POSITION0", "in float4 fx9_normal_in : NORMAL0",
                                     "in float4 fx9_vdiffuse : COLOR0", "in float4 fx9_vspecular : COLOR1"};
  std::vector<std::string> body;
  auto m = [&](const char* name, int index, const char* device = nullptr) {
    std::string e = st.matrix(name, index);
    if (!e.empty()) return e;
    // Not set by the pass: the device's SetTransform (identity unless the host sets one).
    return device ? std::string(device) : std::string("float4x4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1)");
  };
  body.push_back("float4x4 fx9_world = " + m("WorldTransform", 0, "fx9_DeviceWorld") + ";");
  body.push_back("float4x4 fx9_view = " + m("ViewTransform", -1, "fx9_DeviceView") + ";");
  body.push_back("float4x4 fx9_proj = " + m("ProjectionTransform", -1, "fx9_DeviceProjection") + ";");
  // Normals go through the inverse transpose of world * view, the whole 4x4 (a non-affine
  // world matrix turns them as the drivers do: Wine's lighting_test).
  // VertexBlend = 1..3WEIGHTS: position and normal blend over world matrices 0..n with the
  // vertex's n BLENDWEIGHTs, the last matrix taking 1 - their sum (Wine's test_vertex_blending).
  uint32_t blend = st.get("VertexBlend", -1, 0);
  if (blend >= 1 && blend <= 3) {
    params.push_back("in float4 fx9_blendweight : BLENDWEIGHT0");
    body.push_back("float4 fx9_wp = float4(0.0, 0.0, 0.0, 0.0);");
    body.push_back("float3 fx9_n = float3(0.0, 0.0, 0.0);");
    body.push_back("float fx9_wlast = 1.0;");
    for (uint32_t k = 0; k <= blend; ++k) {
      std::string dev = k ? "fx9_DeviceWorld" + std::to_string(k) : std::string("fx9_DeviceWorld");
      std::string w = k < blend ? "fx9_blendweight." + std::string(1, "xyz"[k]) : "fx9_wlast";
      body.push_back("{ float4x4 fx9_wk = " + m("WorldTransform", int(k), dev.c_str()) + ";");
      if (k < blend) body.push_back("  fx9_wlast -= " + w + ";");
      body.push_back("  fx9_wp += " + w + " * mul(fx9_pos, fx9_wk);");
      body.push_back("  fx9_n += " + w + " * mul(fx9_normal_matrix(mul(fx9_wk, fx9_view)), " +
                     "float4(fx9_normal_in.xyz, 0.0)).xyz; }");
    }
    body.push_back("float4 fx9_cp = mul(fx9_wp, fx9_view);");
  } else {
    body.push_back("float4 fx9_cp = mul(mul(fx9_pos, fx9_world), fx9_view);");
    body.push_back("float3 fx9_n = mul(fx9_normal_matrix(mul(fx9_world, fx9_view)), float4(fx9_normal_in.xyz, 0.0)).xyz;");
  }
  body.push_back("fx9_position = mul(fx9_cp, fx9_proj);");
  if (st.get("NormalizeNormals", -1, 0))
    body.push_back("fx9_n = dot(fx9_n, fx9_n) > 0.0 ? normalize(fx9_n) : fx9_n;");
  // Material colours: the vertex's when ColorVertex and the source say so and the vertex has
  // that colour (fx9_VertexColors, set per draw), else the material's.
  bool color_vertex = st.get("ColorVertex", -1, 1) != 0;
  auto material = [&](const char* state, const char* source, uint32_t default_source, const std::string& fallback) {
    std::string mat = st.vec(state, -1, 4, fallback);
    uint32_t src = color_vertex ? st.get(source, -1, default_source) : kMcsMaterial;
    if (src == kMcsColor1) return "(fx9_VertexColors.x > 0.0 ? fx9_vdiffuse : " + mat + ")";
    if (src == kMcsColor2) return "(fx9_VertexColors.y > 0.0 ? fx9_vspecular : " + mat + ")";
    return mat;
  };
  const std::string zero = "float4(0.0, 0.0, 0.0, 0.0)";
  body.push_back("float4 fx9_md = " + material("MaterialDiffuse", "DiffuseMaterialSource", kMcsColor1, zero) + ";");
  bool lighting = st.get("Lighting", -1, 1) != 0;
  bool specular = st.get("SpecularEnable", -1, 0) != 0;
  if (lighting) {
    body.push_back("float4 fx9_ma = " + material("MaterialAmbient", "AmbientMaterialSource", kMcsMaterial, zero) + ";");
    body.push_back("float4 fx9_me = " + material("MaterialEmissive", "EmissiveMaterialSource", kMcsMaterial, zero) + ";");
    body.push_back("float4 fx9_ms = " + material("MaterialSpecular", "SpecularMaterialSource", kMcsColor2, zero) + ";");
    body.push_back("float3 fx9_amb = float3(0.0, 0.0, 0.0), fx9_dif = float3(0.0, 0.0, 0.0), fx9_spe = float3(0.0, 0.0, 0.0);");
    bool local_viewer = st.get("LocalViewer", -1, 1) != 0;
    std::string power = st.vec("MaterialPower", -1, 1, "0.0");
    for (int l = 0; l < 8; ++l) {
      if (!st.get("LightEnable", l, 0)) continue;
      uint32_t type = st.get("LightType", l, kLightDirectional);
      std::string dir = st.vec("LightDirection", l, 3, "float3(0.0, 0.0, 1.0)");
      body.push_back("{  // light " + std::to_string(l));
      body.push_back("  float3 fx9_l; float fx9_att = 1.0; float fx9_spot = 1.0;");
      body.push_back("  float3 fx9_ld = mul(float4(" + dir + ", 0.0), fx9_view).xyz;");
      if (type == kLightDirectional) {
        body.push_back("  fx9_l = -normalize(fx9_ld);");
      } else {
        std::string pos = st.vec("LightPosition", l, 3, "float3(0.0, 0.0, 0.0)");
        body.push_back("  float3 fx9_to = mul(float4(" + pos + ", 1.0), fx9_view).xyz - fx9_cp.xyz;");
        body.push_back("  float fx9_dist = length(fx9_to);");
        body.push_back("  fx9_l = fx9_to / max(fx9_dist, 1e-20);");
        std::string a0 = st.vec("LightAttenuation0", l, 1, "0.0"), a1 = st.vec("LightAttenuation1", l, 1, "0.0"),
                    a2 = st.vec("LightAttenuation2", l, 1, "0.0");
        body.push_back("  float fx9_den = " + a0 + " + " + a1 + " * fx9_dist + " + a2 + " * fx9_dist * fx9_dist;");
        body.push_back("  fx9_att = fx9_dist > " + st.vec("LightRange", l, 1, "3.402823466e38") +
                       " ? 0.0 : (fx9_den > 0.0 ? 1.0 / fx9_den : 1.0);");
        if (type == kLightSpot) {
          body.push_back("  float fx9_rho = dot(normalize(-fx9_ld), fx9_l);");
          body.push_back("  float fx9_ct = cos(" + st.vec("LightTheta", l, 1, "0.0") + " * 0.5), fx9_cph = cos(" +
                         st.vec("LightPhi", l, 1, "0.0") + " * 0.5);");
          body.push_back("  fx9_spot = fx9_rho > fx9_ct ? 1.0 : (fx9_rho <= fx9_cph ? 0.0 : pow(saturate((fx9_rho - fx9_cph) / (fx9_ct - fx9_cph)), " +
                         st.vec("LightFalloff", l, 1, "0.0") + "));");
        }
      }
      body.push_back("  float fx9_k = fx9_att * fx9_spot;");
      body.push_back("  fx9_amb += fx9_k * " + st.vec("LightAmbient", l, 4, zero) + ".rgb;");
      body.push_back("  float fx9_ndl = max(dot(fx9_n, fx9_l), 0.0);");
      body.push_back("  fx9_dif += fx9_k * fx9_ndl * " + st.vec("LightDiffuse", l, 4, "float4(1.0, 1.0, 1.0, 0.0)") + ".rgb;");
      if (specular) {
        // The non-local viewer looks along +z: the direction to it is (0, 0, -1), as the drivers
        // use it (Wine's test_specular_lighting).
        std::string eye = local_viewer ? "normalize(-fx9_cp.xyz)" : "float3(0.0, 0.0, -1.0)";
        body.push_back("  float3 fx9_h = normalize(" + eye + " + fx9_l);");
        body.push_back("  if (fx9_ndl > 0.0) fx9_spe += fx9_k * pow(max(dot(fx9_n, fx9_h), 0.0), " + power + ") * " +
                       st.vec("LightSpecular", l, 4, zero) + ".rgb;");
      }
      body.push_back("}");
    }
    body.push_back("float4 fx9_d = float4(saturate(fx9_me.rgb + fx9_ma.rgb * (" + st.vec("Ambient", -1, 4, zero) +
                   ".rgb + fx9_amb) + fx9_md.rgb * fx9_dif), fx9_md.a);");
    body.push_back("float4 fx9_s = float4(saturate(fx9_ms.rgb * fx9_spe), 0.0);");
  } else {
    body.push_back("float4 fx9_d = fx9_VertexColors.x > 0.0 ? fx9_vdiffuse : float4(1.0, 1.0, 1.0, 1.0);");
    body.push_back("float4 fx9_s = fx9_VertexColors.y > 0.0 ? fx9_vspecular : float4(0.0, 0.0, 0.0, 0.0);");
  }
  std::set<uint32_t> sets, device_textures;  // device_textures: fx9_DeviceTextureN read
  std::set<uint32_t> sized_sets;              // coordinate sets extended by their vertex size
  size_t k = 0;
  for (const std::string& sem : rq.outputs) {
    std::string out = "fx9_out" + std::to_string(k++);
    std::string flat = st.get("ShadeMode", -1, 2) == 1 ? "nointerpolation " : "";  // ShadeMode = FLAT
    if (sem == "COLOR0") {
      params.push_back(flat + "out float4 " + out + " : COLOR0");
      body.push_back(out + " = fx9_d;");
    } else if (sem == "COLOR1") {
      params.push_back(flat + "out float4 " + out + " : COLOR1");
      body.push_back(out + " = fx9_s;");
    } else if (sem == "FOG0") {
      params.push_back("out float4 " + out + " : FOG0");
      uint32_t table = st.get("FogTableMode", -1, kFogNone);
      uint32_t vmode = st.get("FogVertexMode", -1, kFogNone);
      std::string d = st.get("RangeFogEnable", -1, 0) ? "length(fx9_cp.xyz)" : "abs(fx9_cp.z)";
      // With table fog the pixel stage applies the formula to the depth sent here: z after the
      // projection for an orthogonal projection, the eye distance (w fog) for a perspective one
      // (Wine's fog_test: an orthogonal projection moving z by -1 fogs z = 0.1 by 0.1).
      std::string f = table != kFogNone ? "(fx9_proj._14 == 0.0 && fx9_proj._24 == 0.0 && fx9_proj._34 == 0.0 && "
                                          "fx9_proj._44 == 1.0 ? fx9_position.z / fx9_position.w : abs(fx9_cp.z))"
                                        : fog_factor(st, vmode, d);
      // No fog mode: the fog factor is the specular colour's alpha (Wine's fog_test).
      if (f.empty()) f = "(fx9_VertexColors.y > 0.0 ? fx9_vspecular.a : 1.0)";
      body.push_back(out + " = float4(" + f + ", 0.0, 0.0, 0.0);");
    } else if (sem.rfind("TEXCOORD", 0) == 0) {
      uint32_t stage = uint32_t(std::atoi(sem.c_str() + 8));
      params.push_back("out float4 " + out + " : " + sem);
      uint32_t tci = st.get("TexCoordIndex", int(stage), stage), set = tci & 0xffff, gen = tci & 0xffff0000u;
      std::string in = "fx9_vtc" + std::to_string(set);
      if (!sets.count(set)) {
        sets.insert(set);
        params.insert(params.begin() + 4, "in float4 " + in + " : TEXCOORD" + std::to_string(set));
      }
      std::string v;
      bool generated = true;
      if (gen == kTciCameraNormal) v = "float4(fx9_n, 1.0)";
      else if (gen == kTciCameraPosition) v = "float4(fx9_cp.xyz, 1.0)";
      else if (gen == kTciCameraReflection || gen == kTciSphereMap) {
        v = "float4(reflect(normalize(fx9_cp.xyz), fx9_n), 1.0)";
        if (gen == kTciSphereMap)
          v = "fx9_spheremap(reflect(normalize(fx9_cp.xyz), fx9_n))";
      } else {
        v = in;
        generated = false;
      }
      uint32_t ttff = st.get("TextureTransformFlags", int(stage), 0), count = ttff & 0xff;
      bool projected = (ttff & kTtffProjected) != 0;
      // COUNT1 without PROJECTED leaves the coordinates as the vertex gave them, as the drivers
      // do (Wine's texture_transform_flags_test: a zero matrix with COUNT1 still samples (u, v)).
      if (count != 0 && (count != 1 || projected)) {
        // The vertex's coordinates extended with 1 after its last component, then zeros, so
        // the matrix row after them translates: (u, 1, 0, 0), (u, v, 1, 0), (u, v, w, 1). The
        // component count is the vertex layout's, known per draw (fx9_TexCoordSizes).
        std::string base = v;
        if (!generated && set < 8) {
          sized_sets.insert(set);
          base = "fx9_extend_texcoord(" + in + ", fx9_TexCoordSizes" + std::to_string(set / 4) + "." +
                 "xyzw"[set % 4] + ")";
        }
        // Without a TextureTransform[n] state: the device's SetTransform(D3DTS_TEXTUREn).
        std::string device = "fx9_DeviceTexture" + std::to_string(stage);
        std::string matrix = st.matrix("TextureTransform", int(stage));
        if (matrix.empty() && stage < 8) device_textures.insert(stage), matrix = device;
        v = "mul(" + base + ", " + (matrix.empty() ? m("TextureTransform", int(stage)) : matrix) + ")";
        // COUNTn keeps n results; the rest read 0 (a volume texture under COUNT2 samples w = 0).
        // COUNT1 never gets here unprojected.
        if (!projected && count == 2) v = "float4((" + v + ").xy, 0.0, 0.0)";
        if (!projected && count == 3) v = "float4((" + v + ").xyz, 0.0)";
      }
      body.push_back(out + " = " + v + ";");
    }
  }
  if (rq.pixel_offset)
    body.push_back("fx9_position.xy += float2(fx9_RenderTargetSize.z, -fx9_RenderTargetSize.w * (63.0 / 64.0)) * fx9_position.w;");
  params.push_back("out float4 fx9_position : SV_Position");
  std::vector<std::string> out = {
      "float4 fx9_VertexColors;  // (vertex has COLOR0, has COLOR1, 0, 0), set per draw",
      "float4x4 fx9_DeviceWorld;  // the device's SetTransform matrices (1..3: VertexBlend's)",
      "float4x4 fx9_DeviceWorld1;",
      "float4x4 fx9_DeviceWorld2;",
      "float4x4 fx9_DeviceWorld3;",
      "float4x4 fx9_DeviceView;",
      "float4x4 fx9_DeviceProjection;",
      "float4x4 fx9_normal_matrix(float4x4 m) {  // inverse(m), or its adjugate when m is singular",
      "  float s0 = m[0][0] * m[1][1] - m[1][0] * m[0][1], s1 = m[0][0] * m[1][2] - m[1][0] * m[0][2];",
      "  float s2 = m[0][0] * m[1][3] - m[1][0] * m[0][3], s3 = m[0][1] * m[1][2] - m[1][1] * m[0][2];",
      "  float s4 = m[0][1] * m[1][3] - m[1][1] * m[0][3], s5 = m[0][2] * m[1][3] - m[1][2] * m[0][3];",
      "  float c5 = m[2][2] * m[3][3] - m[3][2] * m[2][3], c4 = m[2][1] * m[3][3] - m[3][1] * m[2][3];",
      "  float c3 = m[2][1] * m[3][2] - m[3][1] * m[2][2], c2 = m[2][0] * m[3][3] - m[3][0] * m[2][3];",
      "  float c1 = m[2][0] * m[3][2] - m[3][0] * m[2][2], c0 = m[2][0] * m[3][1] - m[3][0] * m[2][1];",
      "  float4x4 a = float4x4(",
      "      m[1][1] * c5 - m[1][2] * c4 + m[1][3] * c3, -m[0][1] * c5 + m[0][2] * c4 - m[0][3] * c3,",
      "      m[3][1] * s5 - m[3][2] * s4 + m[3][3] * s3, -m[2][1] * s5 + m[2][2] * s4 - m[2][3] * s3,",
      "      -m[1][0] * c5 + m[1][2] * c2 - m[1][3] * c1, m[0][0] * c5 - m[0][2] * c2 + m[0][3] * c1,",
      "      -m[3][0] * s5 + m[3][2] * s2 - m[3][3] * s1, m[2][0] * s5 - m[2][2] * s2 + m[2][3] * s1,",
      "      m[1][0] * c4 - m[1][1] * c2 + m[1][3] * c0, -m[0][0] * c4 + m[0][1] * c2 - m[0][3] * c0,",
      "      m[3][0] * s4 - m[3][1] * s2 + m[3][3] * s0, -m[2][0] * s4 + m[2][1] * s2 - m[2][3] * s0,",
      "      -m[1][0] * c3 + m[1][1] * c1 - m[1][2] * c0, m[0][0] * c3 - m[0][1] * c1 + m[0][2] * c0,",
      "      -m[3][0] * s3 + m[3][1] * s1 - m[3][2] * s0, m[2][0] * s3 - m[2][1] * s1 + m[2][2] * s0);",
      "  float det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;",
      "  return det != 0.0 ? a * (1.0 / det) : a;",
      "}",
      "float4 fx9_spheremap(float3 r) {",
      "  float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));",
      "  return float4(r.x / m + 0.5, r.y / m + 0.5, 0.0, 1.0);",
      "}",
      "void fx9_entry("};
  for (uint32_t t : device_textures)
    out.insert(out.begin() + 4, "float4x4 fx9_DeviceTexture" + std::to_string(t) + ";  // SetTransform(D3DTS_TEXTURE" +
                                    std::to_string(t) + ")");
  if (!sized_sets.empty()) {
    std::vector<std::string> extend = {
        "float4 fx9_TexCoordSizes0;  // components TEXCOORD0..3 of the vertex have, set per draw",
        "float4 fx9_TexCoordSizes1;  // TEXCOORD4..7",
        "float4 fx9_extend_texcoord(float4 t, float n) {",
        "  if (n == 1.0) return float4(t.x, 1.0, 0.0, 0.0);",
        "  if (n == 2.0) return float4(t.xy, 1.0, 0.0);",
        "  if (n == 3.0) return float4(t.xyz, 1.0);",
        "  return t;",
        "}"};
    out.insert(out.begin() + 4, extend.begin(), extend.end());
  }
  for (size_t j = 0; j < params.size(); ++j) out.push_back("    " + params[j] + (j + 1 < params.size() ? "," : ""));
  out.push_back(") {");
  for (const std::string& l : body) out.push_back("  " + l);
  out.push_back("}");
  return out;
}

}  // namespace fx
