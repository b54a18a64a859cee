#include "asm_shader.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <set>

#include "fx/states.h"
#include "fx/validate.h"
#include "fixed_function.h"

namespace fx {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Shader model versions as major * 10 + minor; 2_x, 2_a, 2_b and 2_sw count as 21.
constexpr int kNo = 99;

enum class OpKind { Arith, Texture, Flow, Decl, Phase };

struct OpInfo {
  const char* name;
  bool dst;             // the first operand is written
  int min_srcs, max_srcs;
  int vs_min, vs_max;   // kNo: not in vertex shaders
  int ps_min, ps_max;
  OpKind kind;
};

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

// m4x4, m4x3, m3x4, m3x3, m3x2: how many rows (constant registers, instruction slots) the
// matrix spans; 0 for any other instruction.
int matrix_rows(const std::string& op) {
  return op.size() == 4 && op[0] == 'm' && op[2] == 'x' ? op[3] - '0' : 0;
}

const OpInfo* find_op(const std::string& name) {
  for (const OpInfo& op : kOps)
    if (name == op.name) return &op;
  return nullptr;
}

struct Operand {
  std::string type;  // r v c a aL b i p s t oPos oD oT oC oDepth oFog oPts o vPos vFace l
  int index = 0;
  bool has_index = true;
  // c[a0.x + 4] / c4[a0.x] / v[aL]
  bool relative = false;
  std::string rel_type;  // a or aL
  char rel_comp = 'x';
  std::string swizzle;  // as written, xyzw letters (rgba mapped); empty: none
  std::string mod;      // bias bx2 x2 comp dz db dw da abs
  bool negate = false;
  bool is_number = false;  // def values, literal loop counts
  std::string number;
  SourceLoc loc;
};

struct Instruction {
  std::string op;  // base name: mov, setp, ifc, breakc, dcl, ...
  const OpInfo* info = nullptr;
  std::string comp;  // gt lt ge le eq ne (setp, ifc, breakc)
  bool sat = false, pp = false, centroid = false;
  int shift = 0;  // _x2 = 1, _x4 = 2, _x8 = 3, _d2 = -1, _d4 = -2, _d8 = -3
  bool coissue = false;
  bool predicated = false, pred_not = false;
  std::string pred_swizzle;
  std::string usage;  // dcl_texcoord3 -> texcoord, dcl_2d -> 2d
  int usage_index = 0;
  std::vector<Operand> ops;
  SourceLoc loc;
};

struct Version {
  Stage stage = Stage::Vertex;
  int v = 0;                  // 11 .. 30
  std::string profile;        // what compile expressions name
  std::string spelling;       // as written
  bool software = false;      // vs_2_sw / vs_3_sw / ps_*_sw: the reference device's limits
};

bool is_pixel(const Version& v) {
  return v.stage == Stage::Pixel;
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

// ---- parsing ----

class AsmParser {
 public:
  AsmParser(const std::vector<Token>& t, TokenRange r, Diagnostics& d)
      : t_(t), end_(r.end), pos_(r.begin), diags_(d) {}

  bool run(SourceLoc block_loc, Version& ver, std::vector<Instruction>& out) {
    size_t errors = diags_.error_count();
    if (pos_ >= end_) {
      diags_.error(block_loc, "empty asm block: expected a shader version such as vs_1_1 or ps_2_0");
      return false;
    }
    // The version: ps_1_4, ps.1.4 (lexed as ps .1 .4), vs_2_x.
    SourceLoc vloc = t_[pos_].loc;
    std::string spelling = t_[pos_++].text;
    while (pos_ < end_ && !t_[pos_].space_before && !t_[pos_].line_start &&
           (t_[pos_].kind == TokenKind::FloatLiteral || t_[pos_].is(".") ||
            t_[pos_].kind == TokenKind::IntLiteral))
      spelling += t_[pos_++].text;
    auto v = parse_version(spelling);
    if (!v) {
      diags_.error(vloc, "expected a shader version (vs_1_0, vs_1_1, vs_2_0, vs_2_x, vs_3_0, ps_1_1..ps_1_4, "
                         "ps_2_0, ps_2_x, ps_3_0) to start the asm block, found '" +
                             spelling + "'");
      return false;
    }
    ver = *v;
    ver.spelling = spelling;
    while (pos_ < end_) {
      uint32_t start = pos_;
      if (!instruction(ver, out)) {
        // Recover at the next line: skip what is left of the line the error was on.
        uint32_t line = t_[pos_ > start ? pos_ - 1 : pos_].loc.line;
        if (pos_ == start) ++pos_;
        while (pos_ < end_ && t_[pos_].loc.line == line) ++pos_;
      }
    }
    return diags_.error_count() == errors;
  }

 private:
  const Token& peek() const { return t_[pos_]; }
  bool at_end() const { return pos_ >= end_; }
  bool accept(const char* p) {
    if (!at_end() && peek().is(p)) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool error(SourceLoc at, const std::string& msg) {
    diags_.error(at, msg);
    return false;
  }
  SourceLoc here() const { return at_end() ? t_[end_ - 1].loc : peek().loc; }

  bool instruction(const Version& ver, std::vector<Instruction>& out) {
    // ';' starts a comment: the lexer drops those it sees inside `asm {`, but an asm block
    // opened by a macro reaches here with them as tokens.
    if (peek().is(";")) {
      uint32_t line = peek().loc.line, file = peek().loc.file;
      while (!at_end() && peek().loc.line == line && peek().loc.file == file) ++pos_;
      return true;
    }
    Instruction in;
    in.loc = peek().loc;
    if (accept("+")) in.coissue = true;
    if (!at_end() && peek().is("(")) {
      // (p0.x) / (!p0) predication.
      ++pos_;
      in.predicated = true;
      if (accept("!")) in.pred_not = true;
      Operand p;
      if (!operand(p, false) || p.type != "p") return error(p.loc, "expected the predicate register p0");
      in.pred_swizzle = p.swizzle;
      if (!accept(")")) return error(here(), "expected ')' after the predicate");
    }
    if (at_end() || !peek().is_ident())
      return error(here(), "expected an instruction, found '" + (at_end() ? "" : peek().text) + "'");
    const Token& name = t_[pos_++];
    in.loc = in.coissue || in.predicated ? in.loc : name.loc;
    if (!opcode(name, ver, in)) return false;
    // Operands: the first, then one more after each ','.
    if (in.info->dst || in.info->max_srcs > 0) {
      while (!at_end()) {
        Operand o;
        bool numeric = (in.op == "def" || in.op == "defi" || in.op == "defb") && !in.ops.empty();
        if (!operand(o, numeric)) return false;
        in.ops.push_back(std::move(o));
        if (!accept(",")) break;
      }
    }
    return check(ver, in) && (out.push_back(std::move(in)), true);
  }

  bool opcode(const Token& tok, const Version& ver, Instruction& in) {
    std::string n = lower(tok.text);
    // Trailing modifiers: _sat _pp _centroid _x2 _x4 _x8 _d2 _d4 _d8.
    static const std::map<std::string, int> kShifts = {{"x2", 1},  {"x4", 2},  {"x8", 3},
                                                       {"d2", -1}, {"d4", -2}, {"d8", -3}};
    for (;;) {
      size_t u = n.rfind('_');
      if (u == std::string::npos || u == 0) break;
      std::string m = n.substr(u + 1);
      if (m == "sat")
        in.sat = true;
      else if (m == "pp")
        in.pp = true;
      else if (m == "centroid")
        in.centroid = true;
      else if (kShifts.count(m))
        in.shift = kShifts.at(m);
      else
        break;
      n.resize(u);
    }
    static const std::set<std::string> kComps = {"gt", "lt", "ge", "le", "eq", "ne"};
    if (n.rfind("dcl", 0) == 0) {
      in.op = "dcl";
      if (n.size() > 3) {
        if (n[3] != '_') return error(tok.loc, "unknown instruction '" + tok.text + "'");
        std::string u = n.substr(4);
        size_t d = u.size();
        while (d > 0 && std::isdigit(static_cast<unsigned char>(u[d - 1]))) --d;
        if (u == "2d" || u == "cube" || u == "volume" || u == "1d") {
          in.usage = u;
        } else {
          in.usage = u.substr(0, d);
          in.usage_index = d < u.size() ? std::atoi(u.c_str() + d) : 0;
        }
        static const std::set<std::string> kUsages = {
            "position", "blendweight", "blendindices", "normal", "psize",  "texcoord", "tangent",
            "binormal", "tessfactor",  "positiont",    "color",  "fog",    "depth",    "sample",
            "2d",       "cube",        "volume",       "1d"};
        if (!kUsages.count(in.usage))
          return error(tok.loc, "unknown declaration usage '" + tok.text.substr(4) + "'");
      }
    } else if (size_t u = n.find('_'); u != std::string::npos &&
                                       (n.substr(0, u) == "setp" || n.substr(0, u) == "if" ||
                                        n.substr(0, u) == "break")) {
      std::string base = n.substr(0, u), comp = n.substr(u + 1);
      if (!kComps.count(comp))
        return error(tok.loc, "unknown comparison '_" + comp + "' (expected _gt, _lt, _ge, _le, _eq or _ne)");
      in.comp = comp;
      in.op = base == "if" ? "ifc" : base == "break" ? "breakc" : "setp";
    } else {
      in.op = n;
      if (n == "setp") return error(tok.loc, "setp needs a comparison (setp_gt, setp_lt, ...)");
    }
    in.info = find_op(in.op);
    if (!in.info) return error(tok.loc, "unknown instruction '" + tok.text + "'");
    int lo = is_pixel(ver) ? in.info->ps_min : in.info->vs_min;
    int hi = is_pixel(ver) ? in.info->ps_max : in.info->vs_max;
    if (ver.v < lo || ver.v > hi)
      return error(tok.loc, "instruction '" + tok.text + "' is not available in " + ver.spelling);
    if (in.sat && in.info->kind == OpKind::Flow)
      return error(tok.loc, "'_sat' on a flow-control instruction");
    if (in.shift && !(is_pixel(ver) && ver.v <= 14))
      return error(tok.loc, "result shifts (_x2, _d2, ...) exist only in ps_1_x");
    return true;
  }

  // A register operand (or, with `numeric`, a def value).
  bool operand(Operand& o, bool numeric) {
    o.loc = here();
    if (at_end()) return error(o.loc, "expected an operand");
    if (numeric) {
      std::string s;
      if (accept("-")) s = "-";
      else accept("+");
      if (at_end()) return error(o.loc, "expected a number");
      const Token& n = t_[pos_++];
      if (n.kind != TokenKind::IntLiteral && n.kind != TokenKind::FloatLiteral &&
          !(n.is_ident() && (lower(n.text) == "true" || lower(n.text) == "false")))
        return error(n.loc, "expected a number, found '" + n.text + "'");
      o.is_number = true;
      o.number = s + n.text;
      return true;
    }
    if (accept("-") || accept("!")) o.negate = true;
    // 1-r0: the complement modifier.
    if (!at_end() && peek().kind == TokenKind::IntLiteral && peek().text == "1" && pos_ + 1 < end_ &&
        t_[pos_ + 1].is("-")) {
      pos_ += 2;
      o.mod = "comp";
    }
    if (at_end() || !peek().is_ident())
      return error(o.loc, "expected a register, found '" + (at_end() ? "" : peek().text) + "'");
    const Token& r = t_[pos_++];
    std::string name = r.text;
    if (size_t u = name.find('_'); u != std::string::npos) {
      if (!modifier(lower(name.substr(u + 1)), o, r.loc)) return false;
      name.resize(u);
    }
    if (!register_name(name, o, r.loc)) return false;
    if (accept("[")) {
      // c[a0.x + 4], c[aL], c4[a0.x], c[4 + a0.x]
      o.relative = true;
      int offset = 0;
      bool have_reg = false;
      while (!at_end() && !peek().is("]")) {
        if (accept("+")) continue;
        const Token& x = t_[pos_];
        if (x.kind == TokenKind::IntLiteral) {
          offset += std::atoi(x.text.c_str());
          ++pos_;
        } else if (x.is_ident()) {
          std::string rn = lower(x.text);
          ++pos_;
          if (rn == "a0") o.rel_type = "a";
          else if (rn == "al") o.rel_type = "aL";
          else return error(x.loc, "relative addressing uses a0 or aL, found '" + x.text + "'");
          have_reg = true;
          if (accept(".")) {
            if (at_end() || !peek().is_ident() || peek().text.size() != 1)
              return error(here(), "expected one component after the address register");
            o.rel_comp = swizzle_letter(peek().text[0]);
            if (!o.rel_comp) return error(here(), "bad component '" + peek().text + "'");
            ++pos_;
          }
        } else {
          return error(x.loc, "unexpected '" + x.text + "' in a relative address");
        }
      }
      if (!accept("]")) return error(here(), "expected ']' to close the relative address");
      if (!have_reg) {
        o.relative = false;  // c[4]: a plain index
        o.index += offset;
      } else {
        o.index = (o.has_index ? o.index : 0) + offset;
      }
      o.has_index = true;
    }
    if (!o.has_index) return error(r.loc, "register '" + r.text + "' needs a number");
    if (!at_end() && peek().is(".") && !t_[pos_].space_before) {
      ++pos_;
      if (at_end() || !peek().is_ident()) return error(here(), "expected a swizzle or write mask after '.'");
      const Token& s = t_[pos_++];
      std::string sw = s.text;
      if (size_t u = sw.find('_'); u != std::string::npos) {
        if (!modifier(lower(sw.substr(u + 1)), o, s.loc)) return false;
        sw.resize(u);
      }
      if (sw.empty() || sw.size() > 4) return error(s.loc, "bad swizzle '." + s.text + "'");
      for (char c : sw) {
        char m = swizzle_letter(c);
        if (!m) return error(s.loc, "bad swizzle '." + s.text + "' (components are xyzw or rgba)");
        o.swizzle += m;
      }
    }
    return true;
  }

  static char swizzle_letter(char c) {
    switch (std::tolower(static_cast<unsigned char>(c))) {
      case 'x': case 'r': return 'x';
      case 'y': case 'g': return 'y';
      case 'z': case 'b': return 'z';
      case 'w': case 'a': return 'w';
      default: return 0;
    }
  }

  bool modifier(const std::string& m, Operand& o, SourceLoc at) {
    static const std::set<std::string> kMods = {"bias", "bx2", "x2", "dz", "db", "dw", "da", "abs"};
    if (!kMods.count(m))
      return error(at, "unknown source modifier '_" + m + "' (expected _bias, _bx2, _x2, _dz, _dw or _abs)");
    if (!o.mod.empty() && !(o.mod == "abs" || m == "abs"))
      return error(at, "two source modifiers on one operand");
    o.mod = o.mod.empty() ? m : o.mod + "+" + m;
    return true;
  }

  bool register_name(const std::string& raw, Operand& o, SourceLoc at) {
    std::string n = lower(raw);
    static const std::pair<const char*, const char*> kNamed[] = {
        {"opos", "oPos"}, {"ofog", "oFog"}, {"opts", "oPts"}, {"odepth", "oDepth"},
        {"al", "aL"},     {"vpos", "vPos"}, {"vface", "vFace"}};
    for (auto [spelled, type] : kNamed)
      if (n == spelled) {
        o.type = type;
        o.index = 0;
        return true;
      }
    static const std::pair<const char*, const char*> kPrefixed[] = {
        {"od", "oD"}, {"ot", "oT"}, {"oc", "oC"}, {"r", "r"}, {"v", "v"}, {"c", "c"}, {"a", "a"},
        {"b", "b"},   {"i", "i"},   {"p", "p"},   {"s", "s"}, {"t", "t"}, {"o", "o"}, {"l", "l"}};
    for (auto [prefix, type] : kPrefixed) {
      std::string p = prefix;
      if (n.rfind(p, 0) != 0) continue;
      std::string digits = n.substr(p.size());
      if (digits.empty()) {
        // c[...], v[aL], o[aL]: the index comes in brackets.
        if (!(p == "c" || p == "v" || p == "o") || !(!at_end() && peek().is("["))) continue;
        o.type = type;
        o.has_index = false;
        return true;
      }
      if (!std::all_of(digits.begin(), digits.end(),
                       [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
        continue;
      o.type = type;
      o.index = std::atoi(digits.c_str());
      return true;
    }
    return error(at, "unknown register '" + raw + "'");
  }

  bool check(const Version& ver, const Instruction& in) {
    const OpInfo& op = *in.info;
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

  // Source modifiers per profile: vertex shaders and ps_2_0 negate only, *_3_0 add _abs,
  // ps_1_x have _bias _bx2 and 1-x (ps_1_4 also _x2 and the _dz/_dw projections).
  static bool modifier_allowed(const Version& ver, const std::string& mod) {
    if (mod == "abs") return ver.v >= 30;
    if (!is_pixel(ver) || ver.v > 14) return false;
    if (mod == "bias" || mod == "bx2" || mod == "comp") return true;
    return ver.v == 14 && (mod == "x2" || mod == "dz" || mod == "db" || mod == "dw" || mod == "da");
  }

  const std::vector<Token>& t_;
  uint32_t end_;
  uint32_t pos_;
  Diagnostics& diags_;
};

// ---- HLSL generation ----

std::string num(int i) {
  return std::to_string(i);
}

class AsmWriter {
 public:
  AsmWriter(const Version& ver, const std::vector<Instruction>& code, const std::string& name,
            const AsmStageStates* stages, SourceLoc block, Diagnostics& diags)
      : ver_(ver), code_(code), name_(name), stages_(stages), block_(block), diags_(diags) {}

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
        diags_.error(o.loc, "relative addressing of input registers is not supported");
        return "v0";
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
      std::string n = tn(), tc = texcoord(m);
      std::string uv = "float2(" + tc + ".x + " + bump(m, 0) + " * (" + n + ").x + " + bump(m, 2) + " * (" + n +
                       ").y, " + tc + ".y + " + bump(m, 1) + " * (" + n + ").x + " + bump(m, 3) + " * (" + n + ").y)";
      // COUNTn | PROJECTED: the offset coordinates divide by the projection component (the
      // drivers add the offset first: Wine's texbem_test, projected rows).
      std::string v = sample(m, projected(m, "float4(" + uv + ", " + tc + ".zw)"));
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
  bool relative_c_ = false, uses_a0_ = false, uses_aL_ = false, uses_p0_ = false;
  int flow_depth_ = 0, loop_id_ = 0, pad_count_ = 0, pads_used_ = 0;
};

}  // namespace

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

std::optional<AsmShader> translate_asm(const std::vector<Token>& tokens, TokenRange range,
                                       const std::string& name, const AsmStageStates* stages,
                                       SourceLoc block_loc, Diagnostics& diags) {
  Version ver;
  std::vector<Instruction> code;
  if (!AsmParser(tokens, range, diags).run(block_loc, ver, code)) return std::nullopt;
  return AsmWriter(ver, code, name, stages, block_loc, diags).run();
}

namespace {

// Lexes generated HLSL lines into tokens that point at the assembly they came from.
void lex_generated(const std::vector<std::pair<std::string, SourceLoc>>& lines,
                   std::vector<Token>& out) {
  // One lexer run over all lines (a run per line cost more than the lexing itself), then each
  // token takes its line's origin.
  std::string text;
  for (const auto& line : lines) text += line.first + "\n";
  SourceFile file("<fx9 asm>", std::move(text));
  Diagnostics scratch;
  std::vector<Token> tokens = lex(file, 0, scratch);
  out.reserve(out.size() + tokens.size());
  uint32_t last_line = 0;
  for (Token& tok : tokens) {
    if (tok.kind == TokenKind::End) break;
    uint32_t line = tok.loc.line;  // 1-based line of the joined text
    if (line == 0 || line > lines.size()) continue;
    tok.line_start = line != last_line;
    last_line = line;
    tok.loc = lines[line - 1].second;
    out.push_back(std::move(tok));
  }
}

void shift(TokenRange& r, uint32_t by) {
  r.begin += by;
  r.end += by;
}

class AsmLowering {
 public:
  AsmLowering(Effect& fx, Diagnostics& d) : fx_(fx), diags_(d) {}

  void run() {
    // lower() adds variables: walk the shader variables by index, holding their expressions.
    size_t n = fx_.variables.size();
    for (size_t i = 0; i < n; ++i) {
      const Variable& v = fx_.variables[i];
      if ((v.type.base != BaseType::VertexShader && v.type.base != BaseType::PixelShader) ||
          !v.initializer)
        continue;
      std::vector<std::pair<Pass*, StateAssignment*>> users = passes_using(v.name);
      const Pass* pass = users.empty() ? nullptr : users[0].first;
      std::vector<Expr*> blocks;
      if (v.initializer->kind == Expr::Kind::Asm) {
        // Another pass whose texture-stage states change the generated code (projected
        // coordinates, bump matrices, texture types) gets a function of its own, as D3D9 applies
        // each pass's own states to the one shader object.
        for (size_t k = 1; k < users.size(); ++k)
          if (reads_stages_differently(*v.initializer, *pass, *users[k].first))
            per_pass_.push_back({users[k].second, asm_copy(*v.initializer), users[k].first});
        blocks.push_back(v.initializer.get());
      }
      if (v.initializer->kind == Expr::Kind::InitList)
        for (auto& c : v.initializer->children)
          if (c->kind == Expr::Kind::Asm) blocks.push_back(c.get());
      for (Expr* e : blocks) lower(*e, pass);
    }
    for (PerPass& p : per_pass_) {
      lower(*p.block, p.pass);
      p.state->value = std::move(p.block);
    }
    // The samplers texture stages read (fixed-function passes and assembly): one per stage a
    // pass binds with Texture[n] or Sampler[n].
    for (const Technique& t : fx_.techniques)
      for (const Pass& p : t.passes)
        for (const StateAssignment& s : p.states) {
          if (!iequals(s.name, "Texture") && !iequals(s.name, "Sampler")) continue;
          uint32_t index = 0;
          if (s.index && !(s.index->kind == Expr::Kind::Int &&
                           (index = parse_bounded_uint(s.index->text, 15, 0).value_or(99)) < 16))
            continue;
          const Expr* e = s.value.get();
          while (e && e->kind == Expr::Kind::TextureRef) e = e->children[0].get();
          TextureDim dim = TextureDim::Tex2D;
          if (e && e->kind == Expr::Kind::Name)
            if (const Variable* v = fx_.find_variable(e->text))
              if (v->type.dim == TextureDim::Cube || v->type.dim == TextureDim::Tex3D) dim = v->type.dim;
          add_stage_sampler(index, dim, s.loc);
        }
    for (Technique& t : fx_.techniques)
      for (Pass& p : t.passes)
        for (StateAssignment& s : p.states)
          if (s.value && s.value->kind == Expr::Kind::Asm) {
            if (!iequals(s.name, "VertexShader") && !iequals(s.name, "PixelShader")) {
              diags_.error(s.value->loc, "an asm block can only be the value of VertexShader or PixelShader");
              continue;
            }
            lower(*s.value, &p);
          }
  }

 private:
  // The passes whose VertexShader/PixelShader state names the shader variable `name` (directly,
  // or an element of it), in order, with that state.
  std::vector<std::pair<Pass*, StateAssignment*>> passes_using(const std::string& name) {
    std::vector<std::pair<Pass*, StateAssignment*>> out;
    for (Technique& t : fx_.techniques)
      for (Pass& p : t.passes)
        for (StateAssignment& s : p.states) {
          const Expr* e = s.value.get();
          if (e && e->kind == Expr::Kind::Index) e = e->children[0].get();
          if (e && e->kind == Expr::Kind::Name && e->text == name) {
            out.push_back({&p, &s});
            break;
          }
        }
    return out;
  }

  // Whether `block` translates differently under pass b's texture-stage states than under a's.
  bool reads_stages_differently(const Expr& block, const Pass& a, const Pass& b) const {
    AsmStageStates sa = stage_states(a), sb = stage_states(b);
    Diagnostics scratch;  // the real lowering reports the block's errors once
    auto ga = translate_asm(fx_.tokens, block.tokens, "fx9asm_probe", &sa, block.loc, scratch);
    auto gb = translate_asm(fx_.tokens, block.tokens, "fx9asm_probe", &sb, block.loc, scratch);
    if (!ga || !gb) return ga.has_value() != gb.has_value();
    if (ga->lines.size() != gb->lines.size()) return true;
    for (size_t i = 0; i < ga->lines.size(); ++i)
      if (ga->lines[i].first != gb->lines[i].first) return true;
    return false;
  }

  static std::unique_ptr<Expr> asm_copy(const Expr& block) {
    auto e = std::make_unique<Expr>();
    e->kind = Expr::Kind::Asm;
    e->text = block.text;
    e->loc = block.loc;
    e->tokens = block.tokens;
    return e;
  }

  // The texture-stage states of a pass an assembly shader reads.
  AsmStageStates stage_states(const Pass& pass) const {
    AsmStageStates st;
    for (const StateAssignment& s : pass.states) {
      uint32_t index = 0;
      if (s.index) {
        if (s.index->kind != Expr::Kind::Int) continue;
        index = parse_bounded_uint(s.index->text, 15, 0).value_or(99);
        if (index > 15) continue;
      }
      std::string value = expr_to_hlsl(*s.value);
      static const char* kMat[] = {"BumpEnvMat00", "BumpEnvMat01", "BumpEnvMat10", "BumpEnvMat11"};
      for (int k = 0; k < 4; ++k)
        if (iequals(s.name, kMat[k]) && index < 8) st.bump_env_mat[index][k] = value;
      if (iequals(s.name, "BumpEnvLScale") && index < 8) st.bump_env_lscale[index] = value;
      if (iequals(s.name, "TextureTransformFlags") && index < 8) {
        uint32_t flags = uint32_t(eval_number(fx_, *s.value, find_pass_state(s.name)).value_or(0));
        st.projected[index] = (flags & 256) != 0;
        st.count[index] = flags & 0xff;
      }
      if (iequals(s.name, "BumpEnvLOffset") && index < 8) st.bump_env_loffset[index] = value;
      if (iequals(s.name, "Texture")) {
        const Expr* t = s.value.get();
        if (t->kind == Expr::Kind::TextureRef) t = t->children[0].get();
        if (t->kind == Expr::Kind::Name)
          if (const Variable* v = fx_.find_variable(t->text)) st.texture_dim[index] = v->type.dim;
      }
    }
    return st;
  }

  void lower(Expr& e, const Pass* pass) {
    std::string name = "fx9asm" + std::to_string(counter_++);
    AsmStageStates st;
    if (pass) st = stage_states(*pass);
    auto shader = translate_asm(fx_.tokens, e.tokens, name, pass ? &st : nullptr, e.loc, diags_);
    if (!shader) {
      e.kind = Expr::Kind::Null;  // reported; keeps later stages quiet
      return;
    }
    for (const AsmShader::Uniform& u : shader->uniforms) {
      Variable v;
      v.name = u.name;
      v.type = *builtin_type(u.type);
      v.array_dims = {u.count};
      v.register_binding = u.register_binding;
      v.loc = e.loc;
      add_variable(std::move(v));
    }
    for (const AsmShader::Sampler& s : shader->samplers) add_stage_sampler(s.reg, s.dim, e.loc);
    std::vector<std::pair<std::string, SourceLoc>> lines;
    if (!helpers_added_) {
      helpers_added_ = true;
      size_t at = 0;
      const std::string& h = asm_helper_source();
      while (at < h.size()) {
        size_t nl = h.find('\n', at);
        lines.push_back({h.substr(at, nl - at), e.loc});
        at = nl + 1;
      }
    }
    for (auto& l : shader->lines) lines.push_back(l);
    std::vector<Token> tokens;
    lex_generated(lines, tokens);
    Diagnostics local;
    std::unique_ptr<Effect> unit = parse(std::move(tokens), local);
    if (local.has_errors()) {
      // A bug in the generator, not the user's: say so at the block.
      diags_.error(e.loc, "internal error: the HLSL generated for this asm block does not parse: " +
                              local.list().front().message);
      e.kind = Expr::Kind::Null;
      return;
    }
    uint32_t by = uint32_t(fx_.tokens.size());
    for (Token& t : unit->tokens) fx_.tokens.push_back(std::move(t));
    for (Function& f : unit->functions) {
      shift(f.tokens, by);
      shift(f.return_type_tokens, by);
      for (Param& p : f.params) {
        shift(p.type_tokens, by);
        shift(p.default_tokens, by);
      }
      fx_.functions.push_back(std::move(f));
      fx_.items.push_back({Item::Kind::Function, uint32_t(fx_.functions.size() - 1)});
    }
    e.kind = Expr::Kind::Compile;
    e.text = shader->profile;
    e.name = name;
    e.name_loc = e.loc;
    e.children.clear();
  }

  void add_stage_sampler(uint32_t stage, TextureDim dim, SourceLoc loc) {
    std::string name = stage_sampler_name(stage, dim);
    if (fx_.find_variable(name)) return;
    Variable v;
    v.name = name;
    v.type = *builtin_type(std::string("sampler") + texture_dim_suffix(dim));
    v.register_binding = "s" + std::to_string(stage);
    v.loc = loc;
    add_variable(std::move(v));
  }

  void add_variable(Variable v) {
    fx_.variables.push_back(std::move(v));
    fx_.items.push_back({Item::Kind::Variable, uint32_t(fx_.variables.size() - 1)});
  }

  Effect& fx_;
  Diagnostics& diags_;
  int counter_ = 0;
  bool helpers_added_ = false;
  // Shader-variable uses that get their own function: the pass state to point at it.
  struct PerPass {
    StateAssignment* state;
    std::unique_ptr<Expr> block;
    const Pass* pass;
  };
  std::vector<PerPass> per_pass_;
};

}  // namespace

void lower_asm_shaders(Effect& effect, Diagnostics& diags) {
  AsmLowering(effect, diags).run();
}

}  // namespace fx
