#include "hlsl_writer.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <set>

#include "fixed_function.h"

namespace fx {

namespace shader_asm {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string num(int i) {
  return std::to_string(i);
}

class AsmWriter {
 public:
  AsmWriter(const Program& program, const std::string& name, const AsmStageStates* stages,
            SourceLoc block, Diagnostics& diags)
      : ver_(program.version), code_(program.code), name_(name), stages_(stages), block_(block),
        diags_(diags) {}

  std::optional<AsmShader> run() {
    size_t errors = diags_.error_count();
    collect();
    if (!count_limits()) return std::nullopt;
    // Split the program: main until the first label, then the subroutines.
    size_t main_end = code_.size();
    for (size_t i = 0; i < code_.size(); ++i)
      if (code_[i].op == "label") {
        if (main_end == code_.size()) main_end = i;
        const Operand& l = code_[i].ops[0];
        if (l.type != "l") {
          diags_.error(l.loc, "label needs a label register (l0, l1, ...)");
          continue;
        }
        size_t end = i + 1;
        while (end < code_.size() && code_[end].op != "label") ++end;
        labels_[l.index] = {i + 1, end};
      }
    body(0, main_end, 0);
    if (flow_depth_ != 0)
      diags_.error(code_.empty() ? SourceLoc{} : code_.back().loc,
                   "unclosed if/rep/loop at the end of the shader");
    if (diags_.error_count() != errors) return std::nullopt;
    return finish();
  }

 private:
  bool pixel() const { return ver_.stage == Stage::Pixel; }
  bool ps1() const { return pixel() && ver_.v <= 14; }
  bool ps1_3() const { return pixel() && ver_.v <= 13; }

  void collect() {
    for (const Instruction& in : code_) {
      if (in.op == "def") {
        std::string v;
        for (size_t k = 1; k < in.ops.size(); ++k) v += (k > 1 ? ", " : "") + float_literal(in.ops[k].number);
        defs_[in.ops[0].index] = "float4(" + v + ")";
      } else if (in.op == "defi") {
        std::string v;
        for (size_t k = 1; k < in.ops.size(); ++k) v += (k > 1 ? ", " : "") + in.ops[k].number;
        defis_[in.ops[0].index] = "int4(" + v + ")";
      } else if (in.op == "defb") {
        defbs_[in.ops[0].index] = lower(in.ops[1].number) == "true" || in.ops[1].number == "1" ? "true" : "false";
      } else if (in.op == "dcl") {
        const Operand& r = in.ops[0];
        if (r.type == "s") sampler_dims_[r.index] = in.usage == "cube" ? TextureDim::Cube
                                                  : in.usage == "volume" ? TextureDim::Tex3D
                                                  : in.usage == "1d" ? TextureDim::Tex1D
                                                                     : TextureDim::Tex2D;
        else
          dcls_[r.type + num(r.index)] = {in.usage, in.usage_index, in.centroid};
      }
      if (in.info->kind == OpKind::Decl) continue;
      for (const Operand& o : in.ops) {
        if (o.is_number) continue;
        if (o.type == "c") {
          // m4x4 dst, v0, c0 reads c0..c3.
          int rows = matrix_rows(in.op);
          if (!o.relative && defs_.count(o.index) && !rows) continue;
          int top = o.index + std::max(rows, 1);
          if (o.relative) relative_c_ = true;
          max_c_ = std::max(max_c_, top);
        }
        if (o.type == "i") max_i_ = std::max(max_i_, o.index + 1);
        if (o.type == "b") max_b_ = std::max(max_b_, o.index + 1);
      }
    }
  }

  static std::string float_literal(std::string s) {
    while (!s.empty() && (s.back() == 'f' || s.back() == 'F' || s.back() == 'h' || s.back() == 'H')) s.pop_back();
    if (s.find('.') == std::string::npos && s.find('e') == std::string::npos &&
        s.find('E') == std::string::npos && s.find('x') == std::string::npos)
      s += ".0";
    return s;
  }

  // ps_1_1: 8 arithmetic + 4 texture; ps_1_4: 8 + 6 per phase; ps_2_0: 64 + 32; vs_1_1: 128.
  bool count_limits() {
    int arith_limit = 0, tex_limit = 0;
    if (pixel() && ver_.v <= 13) arith_limit = 8, tex_limit = 4;
    else if (pixel() && ver_.v == 14) arith_limit = 8, tex_limit = 6;
    else if (pixel() && ver_.v == 20) arith_limit = 64, tex_limit = 32;
    else if (!pixel() && ver_.v == 11) arith_limit = 128;
    if (!arith_limit) return true;
    int arith = 0, tex = 0;
    for (const Instruction& in : code_) {
      if (in.op == "phase") {
        arith = tex = 0;
        continue;
      }
      if (in.op == "nop") continue;
      bool is_tex = in.info->kind == OpKind::Texture;
      if (in.info->kind != OpKind::Arith && !is_tex) continue;
      int slots = 1;
      if (int rows = matrix_rows(in.op)) slots = rows;
      if (in.coissue) slots = 0;
      if (is_tex && tex_limit) {
        if ((tex += slots) > tex_limit)
          return diags_.error(in.loc, "too many texture instructions for " + ver_.spelling + " (at most " +
                                          num(tex_limit) + (ver_.v == 14 ? " per phase" : "") + ")"),
                 false;
      } else if ((arith += slots) > arith_limit) {
        return diags_.error(in.loc, "too many arithmetic instructions for " + ver_.spelling + " (at most " +
                                        num(arith_limit) + (ver_.v == 14 ? " per phase" : "") + ")"),
               false;
      }
    }
    return true;
  }

  // -- registers --
  std::string cname() const { return name_ + "_c"; }

  std::string reg_name(const Operand& o) {
    const std::string& t = o.type;
    if (t == "c") {
      if (o.relative) {
        std::string a = o.rel_type == "aL" ? "aL" : std::string("a0.") + o.rel_comp;
        if (o.rel_type == "aL") uses_aL_ = true;
        else uses_a0_ = true;
        return (defs_.empty() ? cname() : std::string("c")) + "[int(" + a + ")" +
               (o.index ? " + " + num(o.index) : "") + "]";
      }
      if (defs_.count(o.index)) {
        used_defs_.insert(o.index);
        return relative_c_ ? "c[" + num(o.index) + "]" : "c" + num(o.index);
      }
      return relative_c_ && !defs_.empty() ? "c[" + num(o.index) + "]" : cname() + "[" + num(o.index) + "]";
    }
    if (t == "i") {
      if (defis_.count(o.index)) return used_defis_.insert(o.index), "i" + num(o.index);
      return name_ + "_i[" + num(o.index) + "]";
    }
    if (t == "b") {
      if (defbs_.count(o.index)) return used_defbs_.insert(o.index), "b" + num(o.index);
      return name_ + "_b[" + num(o.index) + "]";
    }
    if (t == "r") return temps_.insert(o.index), "r" + num(o.index);
    if (t == "a") return uses_a0_ = true, "a0";
    if (t == "aL") return uses_aL_ = true, "aL";
    if (t == "p") return uses_p0_ = true, "p0";
    if (t == "v") {
      if (o.relative) {
        // ps_3_0 indexes its input registers with the loop counter, vs_3_0 with aL or a0:
        // v[aL + n] reads a local array of the declared inputs (finish()).
        if (ver_.v < 30 || (pixel() && o.rel_type != "aL")) {
          diags_.error(o.loc, pixel() ? "input registers are indexed only in ps_3_0, by aL (v[aL + n])"
                                      : "input registers are indexed only in vs_3_0 (v[aL + n], v[a0.x + n])");
          return "v0";
        }
        relative_v_ = true;
        std::string a = o.rel_type == "aL" ? "aL" : std::string("a0.") + o.rel_comp;
        if (o.rel_type == "aL") uses_aL_ = true;
        else uses_a0_ = true;
        return "fx9_v[int(" + a + ")" + (o.index ? " + " + num(o.index) : "") + "]";
      }
      return input(o.type, o.index);
    }
    if (t == "t") {
      if (ps1_3()) return t_regs_.insert(o.index), "t" + num(o.index);
      return input("t", o.index);
    }
    if (t == "vPos") return input("vPos", 0);
    if (t == "vFace") return input("vFace", 0);
    // Outputs.
    return output(o);
  }

  std::string input(const std::string& type, int index) {
    std::string name = type + num(index);
    if (!inputs_.count(name)) {
      std::string sem;
      bool centroid = false;
      if (auto d = dcls_.find(name); d != dcls_.end() && !d->second.usage.empty()) {
        sem = semantic(d->second.usage, d->second.index);
        centroid = d->second.centroid;
      } else if (auto d2 = dcls_.find(name); d2 != dcls_.end()) {
        centroid = d2->second.centroid;
      }
      if (sem.empty()) {
        if (type == "t") sem = "TEXCOORD" + num(index);
        else if (type == "vPos") sem = "VPOS";
        else if (type == "vFace") sem = "VFACE";
        else if (pixel()) sem = "COLOR" + num(index);
        else {
          // D3D8's fixed vertex-register mapping, for shaders without dcl.
          static const char* kD3D8[] = {"POSITION0", "BLENDWEIGHT0", "BLENDINDICES0", "NORMAL0",
                                        "PSIZE0",    "COLOR0",       "COLOR1",        "TEXCOORD0",
                                        "TEXCOORD1", "TEXCOORD2",    "TEXCOORD3",     "TEXCOORD4",
                                        "TEXCOORD5", "TEXCOORD6",    "TEXCOORD7",     "TANGENT0"};
          sem = index < 16 ? kD3D8[index] : "TEXCOORD" + num(index);
        }
      }
      std::string type_name = type == "vFace" ? "float" : type == "vPos" ? "float2" : "float4";
      inputs_[name] = {std::string(centroid ? "centroid " : "") + "in " + type_name + " " + name +
                       " : " + sem};
    }
    if (type == "vFace") return "float4(" + name + ", " + name + ", " + name + ", " + name + ")";
    if (type == "vPos") return "float4(" + name + ", 0.0, 1.0)";
    return name;
  }

  // A texture coordinate input of ps_1_1..1_3 (t registers are results there).
  std::string texcoord(int index) {
    std::string name = "tc" + num(index);
    inputs_[name] = {"in float4 " + name + " : TEXCOORD" + num(index)};
    return name;
  }

  static std::string semantic(const std::string& usage, int index) {
    std::string u = usage;
    for (char& c : u) c = char(std::toupper(static_cast<unsigned char>(c)));
    if (u == "POSITIONT") u = "POSITION";
    return u + num(index);
  }

  std::string output(const Operand& o) {
    std::string name, sem;
    const std::string& t = o.type;
    if (t == "oPos") name = "oPos", sem = "POSITION";
    else if (t == "oFog") name = "oFog", sem = "FOG";
    else if (t == "oPts") name = "oPts", sem = "PSIZE";
    else if (t == "oD") name = "oD" + num(o.index), sem = "COLOR" + num(o.index);
    else if (t == "oT") name = "oT" + num(o.index), sem = "TEXCOORD" + num(o.index);
    else if (t == "oC") name = "oC" + num(o.index), sem = "COLOR" + num(o.index);
    else if (t == "oDepth") name = "oDepth", sem = "DEPTH";
    else if (t == "o") {
      if (o.relative) {
        diags_.error(o.loc, "relative addressing of output registers is not supported");
        return "o0";
      }
      name = "o" + num(o.index);
      auto d = dcls_.find(name);
      if (d == dcls_.end() || d->second.usage.empty()) {
        diags_.error(o.loc, "output register '" + name + "' is written but not declared (dcl_texcoord0 " + name + ", ...)");
        return name;
      }
      sem = semantic(d->second.usage, d->second.index);
    } else {
      diags_.error(o.loc, "register '" + t + "' cannot be written");
      return "r0";
    }
    outputs_[name] = sem;
    return name;
  }

  // A source operand as a float4 expression: register, relative index, swizzle, modifiers.
  std::string src(const Operand& o) {
    if (o.type == "s" || o.type == "l") return "";
    if (o.type == "i") return "float4(" + reg_name(o) + ")";
    if (o.type == "b") {
      std::string b = reg_name(o);
      return "float4(" + b + ", " + b + ", " + b + ", " + b + ")";
    }
    if (o.type == "p") {
      reg_name(o);
      return "float4(p0" + full_swizzle(o.swizzle) + ")";
    }
    std::string base = reg_name(o);
    if (o.type == "aL") base = "float4(aL, aL, aL, aL)";
    std::string s = base + (o.swizzle.empty() ? "" : full_swizzle(o.swizzle));
    // ps_1_x reads constants clamped to the register range.
    if (ps1() && o.type == "c") s = "clamp(" + s + ", -1.0, 1.0)";
    std::string mod = o.mod;
    bool abs = false;
    if (size_t plus = mod.find('+'); plus != std::string::npos) {
      abs = true;
      mod = mod.substr(0, plus) == "abs" ? mod.substr(plus + 1) : mod.substr(0, plus);
    }
    if (mod == "abs") abs = true, mod.clear();
    if (mod == "bias") s = "(" + s + " - 0.5)";
    else if (mod == "bx2") s = "(2.0 * (" + s + " - 0.5))";
    else if (mod == "x2") s = "(2.0 * " + s + ")";
    else if (mod == "comp") s = "(1.0 - " + s + ")";
    else if (mod == "dz" || mod == "db") s = "fx9asm_project(" + s + ", " + s + ".z)";
    else if (mod == "dw" || mod == "da") s = "fx9asm_project(" + s + ", " + s + ".w)";
    if (abs) s = "abs(" + s + ")";
    if (o.negate) s = "-" + s;
    return s;
  }

  static std::string full_swizzle(const std::string& sw) {
    std::string s = sw;
    while (s.size() < 4) s += s.back();
    return "." + s;
  }

  // -- statements --
  void line(const std::string& text, SourceLoc at) {
    body_.push_back({std::string(size_t(2 + 2 * flow_depth_), ' ') + text, at});
  }

  std::string dst_mask(const Operand& d) const {
    return d.swizzle.empty() ? "xyzw" : d.swizzle;
  }

  // dst = value (a float4 expression), with the write mask, _sat, the ps_1_x shift and range,
  // and predication.
  std::string write(const Instruction& in, const Operand& d, const std::string& value) {
    std::string v = value;
    if (in.shift > 0) v = "(" + v + ") * " + num(1 << in.shift) + ".0";
    if (in.shift < 0) v = "(" + v + ") * " + std::string(in.shift == -1 ? "0.5" : in.shift == -2 ? "0.25" : "0.125");
    if (in.sat) v = "saturate(" + v + ")";
    // No clamp of ps_1_x results: fx9 reports PixelShader1xMaxValue = FLT_MAX, as current
    // drivers (and wined3d) do; only constants read clamped to [-1, 1] (see src()).
    std::string name = reg_name(d);
    std::string mask = dst_mask(d);
    if (d.type == "oDepth" || d.type == "oFog" || d.type == "oPts") mask = "x";
    // Instructions that write fewer components than four leave the rest alone.
    if (d.swizzle.empty()) {
      if (in.op == "m3x3" || in.op == "m4x3" || in.op == "crs") mask = "xyz";
      if (in.op == "m3x2" || in.op == "sincos") mask = "xy";
    }
    if (d.type == "a" && !pixel()) {
      // vs_1_1 mov to a0 rounds down; mova rounds to the nearest integer.
      v = in.op == "mova" ? "floor(" + v + " + 0.5)" : "floor(" + v + ")";
    }
    if (in.predicated) {
      std::string p = "p0" + (in.pred_swizzle.empty() ? "" : full_swizzle(in.pred_swizzle));
      if (in.pred_not) p = "!" + p;
      v = "fx9asm_select(" + p + ", " + v + ", " + name + ")";
      uses_p0_ = true;
    }
    if (mask == "xyzw") return name + " = " + v + ";";
    return name + "." + mask + " = (" + v + ")." + mask + ";";
  }

  std::string sampler(int stage, TextureDim dim_hint = TextureDim::None) {
    TextureDim dim = dim_hint;
    if (auto s = sampler_dims_.find(stage); s != sampler_dims_.end()) dim = s->second;
    if (dim == TextureDim::None && stages_ && stage < 16) dim = stages_->texture_dim[stage];
    if (dim == TextureDim::None || dim == TextureDim::Any) dim = TextureDim::Tex2D;
    std::string name = stage_sampler_name(uint32_t(stage), dim);
    samplers_[name] = {name, dim, uint32_t(stage)};
    return name;
  }

  std::string sample(int stage, const std::string& coord, TextureDim hint = TextureDim::None,
                     const std::string& how = "") {
    std::string s = sampler(stage, hint);
    TextureDim dim = samplers_[s].dim;
    const char* fn = dim == TextureDim::Cube ? "texCUBE" : dim == TextureDim::Tex3D ? "tex3D"
                     : dim == TextureDim::Tex1D ? "tex1D" : "tex2D";
    std::string c = "(" + coord + ")";
    if (how == "proj") return std::string(fn) + "proj(" + s + ", " + c + ")";
    if (how == "bias") return std::string(fn) + "bias(" + s + ", " + c + ")";
    if (how == "lod") return std::string(fn) + "lod(" + s + ", " + c + ")";
    std::string swz = dim == TextureDim::Tex1D ? ".x" : dim == TextureDim::Tex2D ? ".xy" : ".xyz";
    return std::string(fn) + "(" + s + ", " + c + swz + ")";
  }

  // Texture coordinates of stage m after TextureTransformFlags[m]'s PROJECTED: divided by
  // component COUNTn (y, z, or w for COUNT4 and unset), as the drivers divide.
  std::string projected(int m, const std::string& coord) const {
    if (!stages_ || m >= 8 || !stages_->projected[m]) return coord;
    uint32_t n = stages_->count[m];
    char q = n == 2 ? 'y' : n == 3 ? 'z' : 'w';
    return "fx9asm_project(" + coord + ", (" + coord + ")." + q + ")";
  }

  std::string bump(int stage, int k) const {
    if (stages_ && stage < 8 && !stages_->bump_env_mat[stage][k].empty())
      return "(" + stages_->bump_env_mat[stage][k] + ")";
    return "0.0";
  }

  static std::string comparison(const std::string& c) {
    return c == "gt" ? ">" : c == "lt" ? "<" : c == "ge" ? ">=" : c == "le" ? "<=" : c == "eq" ? "==" : "!=";
  }

  void body(size_t begin, size_t end, int call_depth) {
    for (size_t i = begin; i < end; ++i) {
      const Instruction& in = code_[i];
      // Co-issued pairs read their sources before either writes.
      if (i + 1 < end && code_[i + 1].coissue && in.info->kind == OpKind::Arith &&
          code_[i + 1].info->kind == OpKind::Arith) {
        std::string a = value(in), b = value(code_[i + 1]);
        if (!a.empty() && !b.empty()) {
          line("{ float4 fx9_first = " + a + "; float4 fx9_second = " + b + ";", in.loc);
          line("  " + write(in, in.ops[0], "fx9_first") + " " +
                   write(code_[i + 1], code_[i + 1].ops[0], "fx9_second") + " }",
               code_[i + 1].loc);
          ++i;
          continue;
        }
      }
      statement(in, call_depth);
    }
  }

  // The value an arithmetic instruction computes, as a float4 expression ("" when it is not a
  // plain arithmetic instruction).
  std::string value(const Instruction& in) {
    const std::string& op = in.op;
    auto s = [&](size_t k) { return src(in.ops[k]); };
    auto scalar = [&](size_t k) { return "(" + s(k) + ").x"; };
    auto rep = [](const std::string& x) { return "fx9asm_rep(" + x + ")"; };
    if (op == "mov" || op == "mova") return s(1);
    if (op == "add") return s(1) + " + " + s(2);
    if (op == "sub") return s(1) + " - " + s(2);
    if (op == "mul") return s(1) + " * " + s(2);
    if (op == "mad") return s(1) + " * " + s(2) + " + " + s(3);
    if (op == "dp3") return rep("dot((" + s(1) + ").xyz, (" + s(2) + ").xyz)");
    if (op == "dp4") return rep("dot(" + s(1) + ", " + s(2) + ")");
    if (op == "rcp") return rep("1.0 / " + scalar(1));
    if (op == "rsq") return rep("rsqrt(abs(" + scalar(1) + "))");
    if (op == "min") return "min(" + s(1) + ", " + s(2) + ")";
    if (op == "max") return "max(" + s(1) + ", " + s(2) + ")";
    // Comparisons go through per-component helpers: glslang folds a vector relational operator
    // on constants GLSL's way (one bool), not HLSL's (a bool per component).
    if (op == "slt") return "fx9asm_select(fx9asm_lt(" + s(1) + ", " + s(2) + "), fx9asm_rep(1.0), fx9asm_rep(0.0))";
    if (op == "sge") return "fx9asm_select(fx9asm_ge(" + s(1) + ", " + s(2) + "), fx9asm_rep(1.0), fx9asm_rep(0.0))";
    if (op == "exp") return rep("exp2(" + scalar(1) + ")");
    if (op == "log") return rep("fx9asm_log2(" + scalar(1) + ")");
    if (op == "expp") return ver_.v < 20 ? "fx9asm_expp(" + scalar(1) + ")" : rep("exp2(" + scalar(1) + ")");
    if (op == "logp") return ver_.v < 20 ? "fx9asm_logp(" + scalar(1) + ")" : rep("fx9asm_log2(" + scalar(1) + ")");
    if (op == "lit") return "fx9asm_lit(" + s(1) + ")";
    if (op == "dst") return "float4(1.0, (" + s(1) + ").y * (" + s(2) + ").y, (" + s(1) + ").z, (" + s(2) + ").w)";
    if (op == "frc") return "frac(" + s(1) + ")";
    if (op == "abs") return "abs(" + s(1) + ")";
    if (op == "crs") return "float4(cross((" + s(1) + ").xyz, (" + s(2) + ").xyz), 0.0)";
    if (op == "lrp") return s(1) + " * (" + s(2) + " - " + s(3) + ") + " + s(3);
    if (op == "nrm") return "fx9asm_nrm(" + s(1) + ")";
    if (op == "pow") return rep("pow(abs(" + scalar(1) + "), " + scalar(2) + ")");
    if (op == "sgn") return "sign(" + s(1) + ")";
    if (op == "sincos") return "float4(cos(" + scalar(1) + "), sin(" + scalar(1) + "), 0.0, 0.0)";
    if (op == "cmp") return "fx9asm_select(fx9asm_ge(" + s(1) + ", fx9asm_rep(0.0)), " + s(2) + ", " + s(3) + ")";
    if (op == "cnd") {
      // ps_1_1..1_3 compare r0.a (replicated); ps_1_4 compares per component.
      return "fx9asm_select(fx9asm_gt(" + s(1) + ", fx9asm_rep(0.5)), " + s(2) + ", " + s(3) + ")";
    }
    if (op == "dp2add") return rep("dot((" + s(1) + ").xy, (" + s(2) + ").xy) + " + scalar(3));
    if (op == "dsx") return "ddx(" + s(1) + ")";
    if (op == "dsy") return "ddy(" + s(1) + ")";
    if (op == "bem") {
      int st = in.ops[0].index;
      std::string a = s(1), b = s(2);
      return "float4((" + a + ").x + " + bump(st, 0) + " * (" + b + ").x + " + bump(st, 2) + " * (" + b +
             ").y, (" + a + ").y + " + bump(st, 1) + " * (" + b + ").x + " + bump(st, 3) + " * (" + b +
             ").y, 0.0, 0.0)";
    }
    if (int rows = matrix_rows(op)) {
      int cols = op[1] - '0';
      std::string v = s(1), parts;
      for (int k = 0; k < 4; ++k) {
        if (k >= rows) {
          parts += ", 0.0";
          continue;
        }
        Operand row = in.ops[2];
        row.index += k;
        std::string r = src(row);
        parts += std::string(k ? ", " : "") + (cols == 4 ? "dot(" + v + ", " + r + ")"
                                                         : "dot((" + v + ").xyz, (" + r + ").xyz)");
      }
      return "float4(" + parts + ")";
    }
    return "";
  }

  void statement(const Instruction& in, int call_depth) {
    const std::string& op = in.op;
    SourceLoc at = in.loc;
    if (op == "nop" || op == "dcl" || op == "def" || op == "defi" || op == "defb" || op == "phase")
      return;
    if (op == "setp") {
      std::string cmp = "fx9asm_" + in.comp + "(" + src(in.ops[1]) + ", " + src(in.ops[2]) + ")";
      std::string mask = dst_mask(in.ops[0]);
      uses_p0_ = true;
      line("p0." + mask + " = " + cmp + "." + mask + ";", at);
      return;
    }
    if (std::string v = value(in); !v.empty()) {
      if (op == "sincos") {
        std::string m = dst_mask(in.ops[0]);
        if (m.find_first_of("zw") != std::string::npos)
          diags_.error(in.ops[0].loc, "sincos writes only .x (cosine) and .y (sine)");
      }
      line(write(in, in.ops[0], v), at);
      return;
    }
    if (in.info->kind == OpKind::Texture) return texture(in);
    // Flow control.
    auto cond_bool = [&](const Operand& o) {
      if (o.type == "p") {
        uses_p0_ = true;
        return std::string("p0") + (o.swizzle.empty() ? ".x" : "." + o.swizzle.substr(0, 1));
      }
      return reg_name(o);
    };
    auto loop_count = [&](const Operand& o) { return "int4(" + reg_name(o) + ")"; };
    if (op == "if") {
      const Operand& c = in.ops[0];
      line("if (" + std::string(c.negate ? "!" : "") + cond_bool(c) + ") {", at);
      ++flow_depth_;
    } else if (op == "ifc") {
      line("if ((" + src(in.ops[0]) + ").x " + comparison(in.comp) + " (" + src(in.ops[1]) + ").x) {", at);
      ++flow_depth_;
    } else if (op == "else") {
      if (flow_depth_ == 0) {
        diags_.error(at, "'else' without a matching 'if'");
        return;
      }
      --flow_depth_;
      line("} else {", at);
      ++flow_depth_;
    } else if (op == "endif" || op == "endrep" || op == "endloop") {
      if (flow_depth_ == 0) {
        diags_.error(at, "'" + op + "' without a matching block");
        return;
      }
      --flow_depth_;
      line("}", at);
    } else if (op == "rep") {
      std::string n = "fx9_rep" + num(loop_id_++);
      line("for (int " + n + " = 0; " + n + " < " + loop_count(in.ops[0]) + ".x; ++" + n + ") {", at);
      ++flow_depth_;
    } else if (op == "loop") {
      std::string n = "fx9_loop" + num(loop_id_++), c = loop_count(in.ops[1]);
      uses_aL_ = true;
      line("aL = float(" + c + ".y);", at);
      line("for (int " + n + " = 0; " + n + " < " + c + ".x; ++" + n + ", aL += float(" + c + ".z)) {", at);
      ++flow_depth_;
    } else if (op == "break") {
      line("break;", at);
    } else if (op == "breakc") {
      line("if ((" + src(in.ops[0]) + ").x " + comparison(in.comp) + " (" + src(in.ops[1]) + ").x) break;", at);
    } else if (op == "breakp") {
      const Operand& c = in.ops[0];
      line("if (" + std::string(c.negate ? "!" : "") + cond_bool(c) + ") break;", at);
    } else if (op == "call" || op == "callnz") {
      const Operand& l = in.ops[0];
      auto it = labels_.find(l.index);
      if (l.type != "l" || it == labels_.end()) {
        diags_.error(l.loc, "call to an undefined label");
        return;
      }
      if (call_depth >= 4) {
        diags_.error(at, "calls nest deeper than D3D9 allows (4)");
        return;
      }
      // Subroutines are expanded in place: registers are shared, and D3D9 forbids recursion.
      if (op == "callnz") {
        const Operand& c = in.ops[1];
        line("if (" + std::string(c.negate ? "!" : "") + cond_bool(c) + ") {", at);
      } else {
        line("{", at);
      }
      ++flow_depth_;
      size_t end = it->second.second;
      if (end > it->second.first && code_[end - 1].op == "ret") --end;
      for (size_t k = it->second.first; k < end; ++k)
        if (code_[k].op == "ret") {
          diags_.error(code_[k].loc, "'ret' inside a subroutine's body is not supported; end the subroutine with it");
          return;
        }
      body(it->second.first, end, call_depth + 1);
      --flow_depth_;
      line("}", at);
    } else if (op == "ret") {
      if (flow_depth_ > 0) diags_.error(at, "'ret' inside a block is not supported");
      // End of main: nothing follows in the main body.
    } else if (op == "label") {
      // Only reached for a label inside main's range, which run() excludes.
    }
  }

  void texture(const Instruction& in) {
    const std::string& op = in.op;
    SourceLoc at = in.loc;
    const Operand& d = in.ops[0];
    if (op == "texkill") {
      // ps_1_1..1_3 kill on any negative component of the coordinates, w included (as the
      // drivers do: Wine's texkill_test); ps_1_4 looks at xyz only.
      std::string v = ps1_3() ? texcoord(d.index) : src(d);
      line(std::string("clip(") + "(" + v + ")" + (ver_.v == 14 ? ".xyz" : "") + " < 0.0 ? -1.0 : 1.0);", at);
      return;
    }
    if (op == "texld" || op == "texldp" || op == "texldb" || op == "texldl" || op == "texldd") {
      if (ver_.v == 14) {
        // ps_1_4: texld r(n), t(m) or r(m): stage n, the source's xyz (with _dz/_dw).
        line(write(in, d, sample(d.index, src(in.ops[1]))), at);
        return;
      }
      const Operand& s = in.ops[2];
      if (s.type != "s") {
        diags_.error(s.loc, "the sampler operand of '" + op + "' must be a sampler register (s0..s15)");
        return;
      }
      std::string c = src(in.ops[1]);
      std::string v;
      if (op == "texld") v = sample(s.index, c);
      else if (op == "texldp") v = sample(s.index, c, TextureDim::None, "proj");
      else if (op == "texldb") v = sample(s.index, c, TextureDim::None, "bias");
      else if (op == "texldl") v = sample(s.index, c, TextureDim::None, "lod");
      else {
        std::string name = sampler(s.index);
        TextureDim dim = samplers_[name].dim;
        std::string swz = dim == TextureDim::Tex2D ? ".xy" : ".xyz";
        const char* fn = dim == TextureDim::Cube ? "texCUBEgrad" : dim == TextureDim::Tex3D ? "tex3Dgrad" : "tex2Dgrad";
        v = std::string(fn) + "(" + name + ", (" + c + ")" + swz + ", (" + src(in.ops[3]) + ")" + swz + ", (" +
            src(in.ops[4]) + ")" + swz + ")";
      }
      line(write(in, d, v), at);
      return;
    }
    if (op == "texcrd") {
      line(write(in, d, "float4((" + src(in.ops[1]) + ").xyz, 1.0)"), at);
      return;
    }
    if (op == "texdepth") {
      std::string r = reg_name(d);
      outputs_["oDepth"] = "DEPTH";
      line("oDepth.x = " + r + ".y == 0.0 ? 1.0 : saturate(" + r + ".x / " + r + ".y);", at);
      return;
    }
    // ps_1_1..1_3 texture-address instructions: t(m) from stage m and texcoord m.
    int m = d.index;
    if ((op.rfind("texm3x3", 0) == 0 && op != "texm3x3pad" && m < 2) ||
        ((op == "texm3x2tex" || op == "texm3x2depth") && m < 1)) {
      diags_.error(d.loc, "'" + op + "' writes the last register of its matrix rows: t" + num(m) + " has no rows before it");
      return;
    }
    std::string tm = reg_name(d);
    auto tn = [&]() { return src(in.ops[1]); };
    auto dot3 = [&](int stage) { return "dot(" + texcoord(stage) + ".xyz, (" + tn() + ").xyz)"; };
    if (op == "tex") {
      // TextureTransformFlags[m] = PROJECTED: the coordinates divide by their last component.
      line(tm + " = " + sample(m, projected(m, texcoord(m))) + ";", at);
    } else if (op == "texcoord") {
      line(tm + " = saturate(float4(" + texcoord(m) + ".xyz, 1.0));", at);
    } else if (op == "texbem" || op == "texbeml") {
      // COUNTn | PROJECTED: the coordinates divide by the projection component before the offset
      // is added (Wine's texbem_test: projected rows draw what the unprojected ones draw).
      std::string n = tn(), tc = texcoord(m), base = "(" + projected(m, tc) + ")";
      std::string uv = "float2(" + base + ".x + " + bump(m, 0) + " * (" + n + ").x + " + bump(m, 2) + " * (" + n +
                       ").y, " + base + ".y + " + bump(m, 1) + " * (" + n + ").x + " + bump(m, 3) + " * (" + n + ").y)";
      std::string v = sample(m, "float4(" + uv + ", " + tc + ".zw)");
      if (op == "texbeml") {
        std::string ls = stages_ && m < 8 && !stages_->bump_env_lscale[m].empty() ? "(" + stages_->bump_env_lscale[m] + ")" : "0.0";
        std::string lo = stages_ && m < 8 && !stages_->bump_env_loffset[m].empty() ? "(" + stages_->bump_env_loffset[m] + ")" : "0.0";
        v = v + " * ((" + n + ").z * " + ls + " + " + lo + ")";
      }
      line(tm + " = " + v + ";", at);
    } else if (op == "texreg2ar") {
      line(tm + " = " + sample(m, "float4((" + tn() + ").wx, 0.0, 1.0)") + ";", at);
    } else if (op == "texreg2gb") {
      line(tm + " = " + sample(m, "float4((" + tn() + ").yz, 0.0, 1.0)") + ";", at);
    } else if (op == "texreg2rgb") {
      line(tm + " = " + sample(m, "float4((" + tn() + ").xyz, 1.0)", TextureDim::Tex3D) + ";", at);
    } else if (op == "texdp3") {
      line(tm + " = fx9asm_rep(" + dot3(m) + ");", at);
    } else if (op == "texdp3tex") {
      line(tm + " = " + sample(m, "float4(" + dot3(m) + ", 0.0, 0.0, 1.0)") + ";", at);
    } else if (op == "texm3x2pad" || op == "texm3x3pad") {
      line("fx9_m" + num(pad_count_++) + " = " + dot3(m) + ";", at);
      pads_used_ = std::max(pads_used_, pad_count_);
    } else if (op == "texm3x2tex" || op == "texm3x2depth") {
      std::string v = dot3(m);
      if (pad_count_ < 1) return void(diags_.error(at, "'" + op + "' needs a texm3x2pad before it"));
      if (op == "texm3x2tex") {
        line(tm + " = " + sample(m, "float4(fx9_m0, " + v + ", 0.0, 1.0)") + ";", at);
      } else {
        outputs_["oDepth"] = "DEPTH";
        line("oDepth.x = " + v + " == 0.0 ? 1.0 : fx9_m0 / " + v + ";", at);
      }
      pad_count_ = 0;
    } else if (op == "texm3x3tex" || op == "texm3x3" || op == "texm3x3spec" || op == "texm3x3vspec") {
      if (pad_count_ < 2) return void(diags_.error(at, "'" + op + "' needs two texm3x3pad before it"));
      std::string nrm = "float3(fx9_m0, fx9_m1, " + dot3(m) + ")";
      if (op == "texm3x3") {
        line(tm + " = float4(" + nrm + ", 1.0);", at);
      } else if (op == "texm3x3tex") {
        line(tm + " = " + sample(m, "float4(" + nrm + ", 1.0)", TextureDim::Cube) + ";", at);
      } else {
        std::string eye = op == "texm3x3spec"
                              ? "(" + src(in.ops[2]) + ").xyz"
                              : "float3(" + texcoord(m - 2) + ".w, " + texcoord(m - 1) + ".w, " + texcoord(m) + ".w)";
        line("{ float3 fx9_n = " + nrm + "; float3 fx9_e = " + eye + ";", at);
        line("  " + tm + " = " + sample(m, "float4(2.0 * fx9_n * dot(fx9_n, fx9_e) / dot(fx9_n, fx9_n) - fx9_e, 1.0)", TextureDim::Cube) + "; }", at);
      }
      pad_count_ = 0;
    }
  }

  AsmShader finish() {
    AsmShader out;
    out.profile = ver_.profile;
    out.function = name_;
    // The signature and declarations point at the block, indented like its instructions.
    SourceLoc at = block_;
    if (!code_.empty() && code_.front().loc.file == at.file && code_.front().loc.line != at.line)
      at.col = code_.front().loc.col;
    // An indexed input may be any declared one: each is an input of the function.
    if (relative_v_)
      for (const auto& [name, d] : dcls_)
        if (name.size() > 1 && name[0] == 'v' && std::isdigit(static_cast<unsigned char>(name[1])))
          input("v", std::atoi(name.c_str() + 1));
    std::vector<std::string> params;
    for (const auto& [name, decl] : inputs_) params.push_back(decl);
    bool color_result = ps1() && !outputs_.count("oC0");
    for (const auto& [name, sem] : outputs_) params.push_back("out float4 " + name + " : " + sem);
    if (color_result) params.push_back("out float4 fx9_result : COLOR0");
    auto& L = out.lines;
    L.push_back({"void " + name_ + "(", at});
    for (size_t k = 0; k < params.size(); ++k)
      L.push_back({"    " + params[k] + (k + 1 < params.size() ? "," : "") , at});
    L.push_back({") {", at});
    for (const auto& [name, sem] : outputs_) L.push_back({"  " + name + " = float4(0.0, 0.0, 0.0, 0.0);", at});
    for (int r : temps_) L.push_back({"  float4 r" + num(r) + " = float4(0.0, 0.0, 0.0, 0.0);", at});
    for (int t : t_regs_) L.push_back({"  float4 t" + num(t) + " = float4(0.0, 0.0, 0.0, 0.0);", at});
    for (int k = 0; k < pads_used_; ++k) L.push_back({"  float fx9_m" + num(k) + " = 0.0;", at});
    if (uses_a0_) L.push_back({"  float4 a0 = float4(0.0, 0.0, 0.0, 0.0);", at});
    if (uses_aL_) L.push_back({"  float aL = 0.0;", at});
    if (uses_p0_) L.push_back({"  bool4 p0 = bool4(false, false, false, false);", at});
    if (relative_v_) {
      // The input registers as an array for v[aL + n]; registers the shader does not declare
      // read zero. Assigned one by one (glslang mishandles some initializer lists of vectors).
      int n = register_count(ver_, "v");
      L.push_back({"  float4 fx9_v[" + num(n) + "];", at});
      for (int k = 0; k < n; ++k) {
        std::string v = "v" + num(k);
        L.push_back({"  fx9_v[" + num(k) + "] = " + (inputs_.count(v) ? v : "float4(0.0, 0.0, 0.0, 0.0)") + ";", at});
      }
    }
    if (relative_c_ && !defs_.empty()) {
      // Relative reads must see the def values too: a local copy of the constant registers.
      L.push_back({"  float4 c[" + num(c_count()) + "] = " + cname() + ";", at});
      for (const auto& [i, v] : defs_) L.push_back({"  c[" + num(i) + "] = " + v + ";", at});
    } else {
      for (int i : used_defs_) L.push_back({"  const float4 c" + num(i) + " = " + defs_.at(i) + ";", at});
    }
    for (int i : used_defis_) L.push_back({"  const int4 i" + num(i) + " = " + defis_.at(i) + ";", at});
    for (int i : used_defbs_) L.push_back({"  const bool b" + num(i) + " = " + defbs_.at(i) + ";", at});
    for (auto& l : body_) L.push_back(l);
    if (color_result) L.push_back({"  fx9_result = r0;", at});
    L.push_back({"}", at});
    bool need_c = relative_c_ || max_c_ > 0;
    std::string stage = pixel() ? "ps," : "vs,";
    if (need_c)
      out.uniforms.push_back({"float4", cname(), stage + "c0", uint32_t(c_count())});
    if (max_i_ > int(used_defis_.size())) out.uniforms.push_back({"int4", name_ + "_i", stage + "i0", 16});
    if (max_b_ > int(used_defbs_.size())) out.uniforms.push_back({"bool", name_ + "_b", stage + "b0", 16});
    for (const auto& [name, s] : samplers_) out.samplers.push_back(s);
    return out;
  }

  int c_count() const {
    // Relative addressing may reach any register; a software profile's 8192 would not fit a GL
    // uniform block (64 KiB), so it gets the hardware's 256 or as many as it names.
    if (relative_c_) return ver_.software ? std::max(256, max_c_) : register_count(ver_, "c");
    return std::max(1, max_c_);
  }

  struct Decl {
    std::string usage;
    int index = 0;
    bool centroid = false;
  };

  const Version& ver_;
  const std::vector<Instruction>& code_;
  std::string name_;
  const AsmStageStates* stages_;
  SourceLoc block_;
  Diagnostics& diags_;
  std::map<int, std::pair<size_t, size_t>> labels_;
  std::map<int, std::string> defs_, defis_, defbs_;
  std::set<int> used_defs_, used_defis_, used_defbs_;
  std::map<int, TextureDim> sampler_dims_;
  std::map<std::string, Decl> dcls_;
  std::map<std::string, std::string> inputs_;   // name -> parameter declaration
  std::map<std::string, std::string> outputs_;  // name -> semantic
  std::map<std::string, AsmShader::Sampler> samplers_;
  std::set<int> temps_, t_regs_;
  std::vector<std::pair<std::string, SourceLoc>> body_;
  int max_c_ = 0, max_i_ = 0, max_b_ = 0;
  bool relative_c_ = false, relative_v_ = false, uses_a0_ = false, uses_aL_ = false, uses_p0_ = false;
  int flow_depth_ = 0, loop_id_ = 0, pad_count_ = 0, pads_used_ = 0;
};

}  // namespace

std::optional<AsmShader> write_hlsl(const Program& program, const std::string& name,
                                    const AsmStageStates* stages, SourceLoc block_loc,
                                    Diagnostics& diags) {
  return AsmWriter(program, name, stages, block_loc, diags).run();
}

}  // namespace shader_asm

const std::string& asm_helper_source() {
  static const std::string kHelpers =
      "float4 fx9asm_rep(float x) { return float4(x, x, x, x); }\n"
      "float4 fx9asm_select(bool4 c, float4 a, float4 b) {\n"
      "  return float4(c.x ? a.x : b.x, c.y ? a.y : b.y, c.z ? a.z : b.z, c.w ? a.w : b.w);\n"
      "}\n"
      "bool4 fx9asm_gt(float4 a, float4 b) { return bool4(a.x > b.x, a.y > b.y, a.z > b.z, a.w > b.w); }\n"
      "bool4 fx9asm_lt(float4 a, float4 b) { return bool4(a.x < b.x, a.y < b.y, a.z < b.z, a.w < b.w); }\n"
      "bool4 fx9asm_ge(float4 a, float4 b) { return bool4(a.x >= b.x, a.y >= b.y, a.z >= b.z, a.w >= b.w); }\n"
      "bool4 fx9asm_le(float4 a, float4 b) { return bool4(a.x <= b.x, a.y <= b.y, a.z <= b.z, a.w <= b.w); }\n"
      "bool4 fx9asm_eq(float4 a, float4 b) { return bool4(a.x == b.x, a.y == b.y, a.z == b.z, a.w == b.w); }\n"
      "bool4 fx9asm_ne(float4 a, float4 b) { return bool4(a.x != b.x, a.y != b.y, a.z != b.z, a.w != b.w); }\n"
      "float4 fx9asm_project(float4 v, float d) { return float4(v.xy / d, v.z, v.w); }\n"
      "float fx9asm_log2(float x) { return x == 0.0 ? -3.402823466e38 : log2(abs(x)); }\n"
      "float4 fx9asm_lit(float4 s) {\n"
      "  float4 d = float4(1.0, 0.0, 0.0, 1.0);\n"
      "  float power = clamp(s.w, -127.9961, 127.9961);\n"
      "  if (s.x > 0.0) {\n"
      "    d.y = s.x;\n"
      "    if (s.y > 0.0) d.z = pow(s.y, power);\n"
      "  }\n"
      "  return d;\n"
      "}\n"
      "float4 fx9asm_nrm(float4 s) {\n"
      "  float f = dot(s.xyz, s.xyz);\n"
      "  return f == 0.0 ? s : s * rsqrt(f);\n"
      "}\n"
      "float4 fx9asm_expp(float x) {\n"
      "  float f = floor(x);\n"
      "  return float4(exp2(f), x - f, exp2(x), 1.0);\n"
      "}\n"
      "float4 fx9asm_logp(float x) {\n"
      "  float a = abs(x);\n"
      "  if (a == 0.0) return float4(-3.402823466e38, 1.0, -3.402823466e38, 1.0);\n"
      "  float e = floor(log2(a));\n"
      "  return float4(e, a / exp2(e), log2(a), 1.0);\n"
      "}\n";
  return kHelpers;
}

}  // namespace fx
