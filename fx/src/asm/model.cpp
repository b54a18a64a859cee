#include "model.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

namespace fx::shader_asm {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// clang-format off
constexpr OpInfo kOps[] = {
    {"nop", false, 0, 0, 11, 30, 11, 30, OpKind::Arith},
    {"mov", true, 1, 1, 11, 30, 11, 30, OpKind::Arith},
    {"mova", true, 1, 1, 20, 30, kNo, 0, OpKind::Arith},
    {"add", true, 2, 2, 11, 30, 11, 30, OpKind::Arith},
    {"sub", true, 2, 2, 11, 30, 11, 30, OpKind::Arith},
    {"mul", true, 2, 2, 11, 30, 11, 30, OpKind::Arith},
    {"mad", true, 3, 3, 11, 30, 11, 30, OpKind::Arith},
    {"dp3", true, 2, 2, 11, 30, 11, 30, OpKind::Arith},
    {"dp4", true, 2, 2, 11, 30, 12, 30, OpKind::Arith},
    {"rcp", true, 1, 1, 11, 30, 20, 30, OpKind::Arith},
    {"rsq", true, 1, 1, 11, 30, 20, 30, OpKind::Arith},
    {"min", true, 2, 2, 11, 30, 20, 30, OpKind::Arith},
    {"max", true, 2, 2, 11, 30, 20, 30, OpKind::Arith},
    {"slt", true, 2, 2, 11, 30, kNo, 0, OpKind::Arith},
    {"sge", true, 2, 2, 11, 30, kNo, 0, OpKind::Arith},
    {"exp", true, 1, 1, 11, 30, 20, 30, OpKind::Arith},
    {"expp", true, 1, 1, 11, 30, kNo, 0, OpKind::Arith},
    {"log", true, 1, 1, 11, 30, 20, 30, OpKind::Arith},
    {"logp", true, 1, 1, 11, 30, kNo, 0, OpKind::Arith},
    {"lit", true, 1, 1, 11, 30, kNo, 0, OpKind::Arith},
    {"dst", true, 2, 2, 11, 30, kNo, 0, OpKind::Arith},
    {"frc", true, 1, 1, 11, 30, 20, 30, OpKind::Arith},
    {"m4x4", true, 2, 2, 11, 30, 20, 30, OpKind::Arith},
    {"m4x3", true, 2, 2, 11, 30, 20, 30, OpKind::Arith},
    {"m3x4", true, 2, 2, 11, 30, 20, 30, OpKind::Arith},
    {"m3x3", true, 2, 2, 11, 30, 20, 30, OpKind::Arith},
    {"m3x2", true, 2, 2, 11, 30, 20, 30, OpKind::Arith},
    {"abs", true, 1, 1, 20, 30, 20, 30, OpKind::Arith},
    {"crs", true, 2, 2, 20, 30, 20, 30, OpKind::Arith},
    {"lrp", true, 3, 3, 20, 30, 11, 30, OpKind::Arith},
    {"nrm", true, 1, 1, 20, 30, 20, 30, OpKind::Arith},
    {"pow", true, 2, 2, 20, 30, 20, 30, OpKind::Arith},
    {"sgn", true, 1, 3, 20, 30, kNo, 0, OpKind::Arith},
    {"sincos", true, 1, 3, 20, 30, 20, 30, OpKind::Arith},
    {"cmp", true, 3, 3, kNo, 0, 12, 30, OpKind::Arith},
    {"cnd", true, 3, 3, kNo, 0, 11, 14, OpKind::Arith},
    {"dp2add", true, 3, 3, kNo, 0, 20, 30, OpKind::Arith},
    {"dsx", true, 1, 1, kNo, 0, 21, 30, OpKind::Arith},
    {"dsy", true, 1, 1, kNo, 0, 21, 30, OpKind::Arith},
    {"bem", true, 2, 2, kNo, 0, 14, 14, OpKind::Arith},
    {"setp", true, 2, 2, 21, 30, 21, 30, OpKind::Arith},
    {"texld", true, 1, 2, kNo, 0, 14, 30, OpKind::Texture},
    {"texldp", true, 2, 2, kNo, 0, 20, 30, OpKind::Texture},
    {"texldb", true, 2, 2, kNo, 0, 20, 30, OpKind::Texture},
    {"texldl", true, 2, 2, 30, 30, 30, 30, OpKind::Texture},
    {"texldd", true, 4, 4, kNo, 0, 21, 30, OpKind::Texture},
    {"texkill", false, 1, 1, kNo, 0, 11, 30, OpKind::Texture},
    {"tex", true, 0, 0, kNo, 0, 11, 13, OpKind::Texture},
    {"texcoord", true, 0, 0, kNo, 0, 11, 13, OpKind::Texture},
    {"texcrd", true, 1, 1, kNo, 0, 14, 14, OpKind::Texture},
    {"texdepth", true, 0, 0, kNo, 0, 14, 14, OpKind::Texture},
    {"texbem", true, 1, 1, kNo, 0, 11, 13, OpKind::Texture},
    {"texbeml", true, 1, 1, kNo, 0, 11, 13, OpKind::Texture},
    {"texreg2ar", true, 1, 1, kNo, 0, 11, 13, OpKind::Texture},
    {"texreg2gb", true, 1, 1, kNo, 0, 11, 13, OpKind::Texture},
    {"texreg2rgb", true, 1, 1, kNo, 0, 12, 13, OpKind::Texture},
    {"texdp3", true, 1, 1, kNo, 0, 12, 13, OpKind::Texture},
    {"texdp3tex", true, 1, 1, kNo, 0, 12, 13, OpKind::Texture},
    {"texm3x2pad", true, 1, 1, kNo, 0, 11, 13, OpKind::Texture},
    {"texm3x2tex", true, 1, 1, kNo, 0, 11, 13, OpKind::Texture},
    {"texm3x2depth", true, 1, 1, kNo, 0, 13, 13, OpKind::Texture},
    {"texm3x3pad", true, 1, 1, kNo, 0, 11, 13, OpKind::Texture},
    {"texm3x3tex", true, 1, 1, kNo, 0, 11, 13, OpKind::Texture},
    {"texm3x3", true, 1, 1, kNo, 0, 12, 13, OpKind::Texture},
    {"texm3x3spec", true, 2, 2, kNo, 0, 11, 13, OpKind::Texture},
    {"texm3x3vspec", true, 1, 1, kNo, 0, 11, 13, OpKind::Texture},
    {"if", false, 1, 1, 20, 30, 21, 30, OpKind::Flow},
    {"ifc", false, 2, 2, 21, 30, 21, 30, OpKind::Flow},
    {"else", false, 0, 0, 20, 30, 21, 30, OpKind::Flow},
    {"endif", false, 0, 0, 20, 30, 21, 30, OpKind::Flow},
    {"rep", false, 1, 1, 20, 30, 21, 30, OpKind::Flow},
    {"endrep", false, 0, 0, 20, 30, 21, 30, OpKind::Flow},
    {"loop", false, 2, 2, 20, 30, 30, 30, OpKind::Flow},
    {"endloop", false, 0, 0, 20, 30, 30, 30, OpKind::Flow},
    {"break", false, 0, 0, 21, 30, 21, 30, OpKind::Flow},
    {"breakc", false, 2, 2, 21, 30, 21, 30, OpKind::Flow},
    {"breakp", false, 1, 1, 21, 30, 21, 30, OpKind::Flow},
    {"call", false, 1, 1, 20, 30, 21, 30, OpKind::Flow},
    {"callnz", false, 2, 2, 20, 30, 21, 30, OpKind::Flow},
    {"label", false, 1, 1, 20, 30, 21, 30, OpKind::Flow},
    {"ret", false, 0, 0, 20, 30, 21, 30, OpKind::Flow},
    {"dcl", false, 1, 1, 11, 30, 20, 30, OpKind::Decl},
    {"def", false, 5, 5, 11, 30, 11, 30, OpKind::Decl},
    {"defi", false, 5, 5, 20, 30, 21, 30, OpKind::Decl},
    {"defb", false, 2, 2, 20, 30, 21, 30, OpKind::Decl},
    {"phase", false, 0, 0, kNo, 0, 14, 14, OpKind::Phase},
};
// clang-format on

}  // namespace

const OpInfo* find_op(const std::string& name) {
  for (const OpInfo& op : kOps)
    if (name == op.name) return &op;
  return nullptr;
}

int matrix_rows(const std::string& op) {
  return op.size() == 4 && op[0] == 'm' && op[2] == 'x' ? op[3] - '0' : 0;
}

std::optional<Version> parse_version(std::string text) {
  text = lower(text);
  for (char& c : text)
    if (c == '.') c = '_';
  Version ver;
  if (text.size() < 6 || (text[0] != 'v' && text[0] != 'p') || text[1] != 's' || text[2] != '_' ||
      text[4] != '_')
    return std::nullopt;
  ver.stage = text[0] == 'v' ? Stage::Vertex : Stage::Pixel;
  std::string rest = text.substr(3);
  // vs_1_0 (vs.1.0) is D3D8's first version; D3DX assembles it as vs_1_1.
  static const std::map<std::string, int> kVs = {
      {"1_0", 11}, {"1_1", 11}, {"2_0", 20}, {"2_x", 21}, {"2_a", 21}, {"2_sw", 21}, {"3_0", 30}, {"3_sw", 30}};
  static const std::map<std::string, int> kPs = {
      {"1_1", 11}, {"1_2", 12}, {"1_3", 13}, {"1_4", 14}, {"2_0", 20}, {"2_x", 21},
      {"2_a", 21}, {"2_b", 21}, {"2_sw", 21}, {"3_0", 30}, {"3_sw", 30}};
  const auto& table = ver.stage == Stage::Vertex ? kVs : kPs;
  auto it = table.find(rest);
  if (it == table.end()) return std::nullopt;
  ver.v = it->second;
  ver.software = rest.size() > 2 && rest.substr(rest.size() - 2) == "sw";
  std::string prefix = ver.stage == Stage::Vertex ? "vs_" : "ps_";
  ver.profile = prefix + (rest == "2_x" || rest == "2_sw" ? "2_a"
                          : rest == "3_sw"                 ? "3_0"
                          : rest == "1_0"                  ? "1_1"
                                                           : rest);
  return ver;
}

// Register limits per profile: how many of each, 0 = not available.
int register_count(const Version& ver, const std::string& type) {
  int v = ver.v;
  if (!is_pixel(ver)) {
    if (type == "r") return v >= 21 ? 32 : 12;
    if (type == "v") return 16;
    if (type == "c") return ver.software ? 8192 : 256;  // the software vertex processor's
    if (type == "a") return 1;
    if (type == "b" || type == "i") return v >= 20 ? 16 : 0;
    if (type == "aL") return v >= 20 ? 1 : 0;
    if (type == "p") return v >= 21 ? 1 : 0;
    if (type == "s") return v >= 30 ? 4 : 0;
    if (type == "o") return v >= 30 ? 12 : 0;
    if (type == "oPos" || type == "oFog" || type == "oPts") return v < 30 ? 1 : 0;
    if (type == "oD") return v < 30 ? 2 : 0;
    if (type == "oT") return v < 30 ? 8 : 0;
    if (type == "l") return v >= 20 ? 2048 : 0;
    return 0;
  }
  if (type == "r") return v <= 13 ? 2 : v == 14 ? 6 : v == 20 ? 12 : 32;
  if (type == "c") return v <= 14 ? 8 : v < 30 ? 32 : 224;
  if (type == "t") return v <= 13 ? 4 : v == 14 ? 6 : v < 30 ? 8 : 0;
  if (type == "v") return v < 30 ? 2 : 10;
  if (type == "s") return v >= 20 ? 16 : 0;
  if (type == "oC") return v >= 20 ? 4 : 0;
  if (type == "oDepth") return v >= 20 ? 1 : 0;
  if (type == "b" || type == "i") return v >= 21 ? 16 : 0;
  if (type == "p") return v >= 21 ? 1 : 0;
  if (type == "aL" || type == "vPos" || type == "vFace") return v >= 30 ? 1 : 0;
  if (type == "l") return v >= 21 ? 2048 : 0;
  return 0;
}

// Source modifiers per profile: vertex shaders and ps_2_0 negate only, *_3_0 add _abs,
// ps_1_x have _bias _bx2 and 1-x (ps_1_4 also _x2 and the _dz/_dw projections).
bool modifier_allowed(const Version& ver, const std::string& mod) {
  if (mod == "abs") return ver.v >= 30;
  if (!is_pixel(ver) || ver.v > 14) return false;
  if (mod == "bias" || mod == "bx2" || mod == "comp") return true;
  return ver.v == 14 && (mod == "x2" || mod == "dz" || mod == "db" || mod == "dw" || mod == "da");
}

bool check_opcode(const Version& ver, const Instruction& in, const std::string& spelled,
                  SourceLoc at, Diagnostics& diags) {
  auto error = [&](const std::string& msg) {
    diags.error(at, msg);
    return false;
  };
  static const std::set<std::string> kComps = {"gt", "lt", "ge", "le", "eq", "ne"};
  if ((in.op == "setp" || in.op == "ifc" || in.op == "breakc") && !kComps.count(in.comp))
    return error("unknown comparison '_" + in.comp + "' (expected _gt, _lt, _ge, _le, _eq or _ne)");
  const OpInfo* info = in.info ? in.info : find_op(in.op);
  if (!info) return error("unknown instruction '" + spelled + "'");
  int lo = is_pixel(ver) ? info->ps_min : info->vs_min;
  int hi = is_pixel(ver) ? info->ps_max : info->vs_max;
  if (ver.v < lo || ver.v > hi)
    return error("instruction '" + spelled + "' is not available in " + ver.spelling);
  if (in.sat && info->kind == OpKind::Flow) return error("'_sat' on a flow-control instruction");
  if (in.shift && !(is_pixel(ver) && ver.v <= 14))
    return error("result shifts (_x2, _d2, ...) exist only in ps_1_x");
  return true;
}

bool check_operands(const Version& ver, const Instruction& in, Diagnostics& diags) {
  auto error = [&](SourceLoc at, const std::string& msg) {
    diags.error(at, msg);
    return false;
  };
  const OpInfo& op = *in.info;
  if (in.predicated && in.predicate.type != "p")
    return error(in.predicate.loc, "expected the predicate register p0");
  int srcs = int(in.ops.size()) - (op.dst ? 1 : 0);
  if (op.dst && in.ops.empty())
    return error(in.loc, "'" + in.op + "' needs a destination register");
  int lo = op.min_srcs, hi = op.max_srcs;
  if (in.op == "texld") lo = hi = ver.v == 14 ? 1 : 2;
  if ((in.op == "sincos" || in.op == "sgn") && in.ops.size() > 1)
    lo = hi = ver.v >= 30 && in.op == "sincos" ? 1 : in.op == "sgn" ? (ver.v >= 30 ? 1 : 3) : 3;
  if (srcs < lo || srcs > hi)
    return error(in.loc, "'" + in.op + "' takes " + std::to_string(lo) +
                             (hi != lo ? " to " + std::to_string(hi) : "") + " source operand" +
                             (hi == 1 ? "" : "s") + ", found " + std::to_string(srcs));
  for (size_t k = 0; k < in.ops.size(); ++k) {
    const Operand& o = in.ops[k];
    if (o.is_number) continue;
    if (!o.mod.empty() && !modifier_allowed(ver, o.mod))
      return error(o.loc, "source modifier '_" + o.mod + "' is not available in " + ver.spelling);
    int n = register_count(ver, o.type);
    if (!n)
      return error(o.loc, "register '" + o.type + (o.type.size() == 1 ? std::to_string(o.index) : "") +
                              "' is not available in " + ver.spelling);
    if (!o.relative && o.index >= n)
      return error(o.loc, "register '" + o.type + std::to_string(o.index) + "' is outside " +
                              ver.spelling + "'s " + o.type + "0.." + o.type + std::to_string(n - 1));
  }
  return true;
}

bool check_program(const Program& p, Diagnostics& diags) {
  size_t errors = diags.error_count();
  for (const Instruction& in : p.code)
    if (check_opcode(p.version, in, mnemonic(in), in.loc, diags)) check_operands(p.version, in, diags);
  return diags.error_count() == errors;
}

// ---- printing ----

std::string mnemonic(const Instruction& in) {
  std::string n = in.op;
  if (in.op == "ifc") n = "if_" + in.comp;
  if (in.op == "breakc") n = "break_" + in.comp;
  if (in.op == "setp") n = "setp_" + in.comp;
  if (in.op == "dcl" && !in.usage.empty())
    n += "_" + in.usage + (in.usage_index ? std::to_string(in.usage_index) : "");
  static const char* kShifts[] = {"", "_x2", "_x4", "_x8"};
  static const char* kDivides[] = {"", "_d2", "_d4", "_d8"};
  if (in.shift > 0 && in.shift < 4) n += kShifts[in.shift];
  if (in.shift < 0 && in.shift > -4) n += kDivides[-in.shift];
  if (in.sat) n += "_sat";
  if (in.pp) n += "_pp";
  if (in.centroid) n += "_centroid";
  return n;
}

namespace {

bool unnumbered(const std::string& type) {
  return type == "oPos" || type == "oFog" || type == "oPts" || type == "oDepth" || type == "aL" ||
         type == "vPos" || type == "vFace";
}

// fxc's spelling: the negation, 1 - x, the register, its modifier, the relative address, the
// swizzle or mask.
std::string operand_text(const Operand& o) {
  if (o.is_number) return o.number;
  std::string out;
  if (o.negate) out += o.negate_not ? "!" : "-";
  std::string mod = o.mod;
  if (mod == "comp") out += "1 - ", mod.clear();
  out += o.type + (unnumbered(o.type) ? "" : std::to_string(o.index));
  if (!mod.empty()) {
    std::replace(mod.begin(), mod.end(), '+', '_');
    out += "_" + mod;
  }
  if (o.relative) out += o.rel_type == "aL" ? std::string("[aL]") : std::string("[a0.") + o.rel_comp + "]";
  if (!o.swizzle.empty()) out += "." + o.swizzle;
  return out;
}

}  // namespace

std::string instruction_text(const Instruction& in) {
  std::string line;
  if (in.coissue) line += "+";
  if (in.predicated) line += "(" + std::string(in.pred_not ? "!" : "") + operand_text(in.predicate) + ") ";
  line += mnemonic(in);
  for (size_t k = 0; k < in.ops.size(); ++k) line += (k ? ", " : " ") + operand_text(in.ops[k]);
  return line;
}

std::string to_text(const Program& p) {
  std::string out = "    " + p.version.spelling + "\n";
  for (const Instruction& in : p.code) out += "    " + instruction_text(in) + "\n";
  return out;
}

std::string dump(const Program& p) {
  const Version& v = p.version;
  std::string out = std::string(is_pixel(v) ? "ps" : "vs") + " v" + std::to_string(v.v) + " profile " +
                    v.profile + (v.software ? " software" : "") + "\n";
  // Spellings that mean the same print the same: a source swizzle padded to four components
  // (.xy is .xyyy), a number by its value (1.0f is 1).
  auto operand = [](const Operand& o, bool dst) {
    if (o.is_number) {
      std::string n = o.number;
      while (!n.empty() && (n.back() == 'f' || n.back() == 'F' || n.back() == 'h' || n.back() == 'H')) n.pop_back();
      char* end = nullptr;
      double d = std::strtod(n.c_str(), &end);
      if (!n.empty() && end && *end == 0) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", d);
        n = buf;
      }
      return "#" + n;
    }
    std::string s = o.type + ":" + std::to_string(o.index) + (o.has_index ? "" : "?");
    if (o.relative) s += std::string("[") + o.rel_type + "." + o.rel_comp + "]";
    if (!o.swizzle.empty()) {
      std::string sw = o.swizzle;
      while (!dst && sw.size() < 4) sw += sw.back();
      s += "." + sw;
    }
    if (!o.mod.empty()) s += " mod=" + o.mod;
    if (o.negate) s += o.negate_not ? " not" : " neg";
    return s;
  };
  for (const Instruction& in : p.code) {
    out += in.op;
    if (!in.comp.empty()) out += " comp=" + in.comp;
    if (in.sat) out += " sat";
    if (in.pp) out += " pp";
    if (in.centroid) out += " centroid";
    if (in.shift) out += " shift=" + std::to_string(in.shift);
    if (in.coissue) out += " coissue";
    if (in.predicated)
      out += std::string(" pred=") + (in.pred_not ? "!" : "") + operand(in.predicate, false);
    if (!in.usage.empty()) out += " usage=" + in.usage + std::to_string(in.usage_index);
    for (size_t k = 0; k < in.ops.size(); ++k)
      out += " | " + operand(in.ops[k], k == 0 && in.info && in.info->dst);
    out += "\n";
  }
  return out;
}

}  // namespace fx::shader_asm
