#include "text_parser.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <map>
#include <set>

namespace fx::shader_asm {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

class AsmParser {
 public:
  AsmParser(const std::vector<Token>& t, TokenRange r, Diagnostics& d)
      : t_(t), end_(r.end), pos_(r.begin), diags_(d) {}

  bool run(SourceLoc block_loc, Program& program) {
    Version& ver = program.version;
    std::vector<Instruction>& out = program.code;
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
      in.predicate = p;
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
    return check_operands(ver, in, diags_) && (out.push_back(std::move(in)), true);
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
    return check_opcode(ver, in, tok.text, tok.loc, diags_);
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
    if (accept("-")) o.negate = true;
    else if (accept("!")) o.negate = o.negate_not = true;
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

  const std::vector<Token>& t_;
  uint32_t end_;
  uint32_t pos_;
  Diagnostics& diags_;
};

}  // namespace

bool parse_text(const std::vector<Token>& tokens, TokenRange range, SourceLoc block_loc,
                Diagnostics& diags, Program& out) {
  return AsmParser(tokens, range, diags).run(block_loc, out);
}

}  // namespace fx::shader_asm
