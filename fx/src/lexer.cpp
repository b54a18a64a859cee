#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "fx/token.h"

namespace fx {

std::optional<uint32_t> parse_bounded_uint(std::string_view text, uint32_t max, int base) {
  std::string s(text);
  if (s.empty() || !std::isdigit(static_cast<unsigned char>(s[0]))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  unsigned long long v = std::strtoull(s.c_str(), &end, base);
  if (errno != 0 || end != s.c_str() + s.size() || v > max) return std::nullopt;
  return uint32_t(v);
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

const std::vector<std::vector<std::string>>& binary_operator_levels() {
  static const std::vector<std::vector<std::string>> kLevels = {
      {"||"},       {"&&"},     {"|"},          {"^"}, {"&"}, {"==", "!="}, {"<", ">", "<=", ">="},
      {"<<", ">>"}, {"+", "-"}, {"*", "/", "%"}};
  return kLevels;
}

namespace {

bool is_ident_start(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// Longest match first.
constexpr std::string_view kPuncts[] = {
    "<<=", ">>=", "...", "::", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&",
    "||",  "+=",  "-=",  "*=", "/=", "%=", "&=", "|=", "^=", "##", "+",  "-",  "*",
    "/",   "%",   "<",   ">",  "=",  "!",  "~",  "&",  "|",  "^",  "?",  ":",  ";",
    ",",   ".",   "(",   ")",  "[",  "]",  "{",  "}",  "#",  "@",  "\\"};

class Lexer {
 public:
  Lexer(const SourceFile& f, uint32_t id, Diagnostics& d, bool defer)
      : file_(f), id_(id), diags_(d), defer_(defer) {
    // A stand-alone assembly file (.vsh, .psh: it starts with its version) is assembly
    // throughout.
    if (!assembly_version(f.text).empty()) asm_depth_ = 1 << 20;
  }

  std::vector<Token> run() {
    std::vector<Token> out;
    const std::string& s = file_.text;
    bool line_start = true, space = false;
    while (pos_ < s.size()) {
      char c = s[pos_];
      if (c == '\n') {
        newline();
        line_start = true;
        space = true;
        continue;
      }
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        advance();
        space = true;
        continue;
      }
      if (c == '\\' && pos_ + 1 < s.size() && (s[pos_ + 1] == '\n' || s[pos_ + 1] == '\r')) {
        // Line continuation: joins lines without starting a new logical line.
        advance();
        if (s[pos_] == '\r') advance();
        if (pos_ < s.size() && s[pos_] == '\n') newline();
        space = true;
        continue;
      }
      // D3D9 assembly (`asm { ... }`) comments with ';' to the end of the line, as fxc's
      // assembler does; such a comment may hold anything ("don't", unbalanced quotes).
      if ((c == '/' && pos_ + 1 < s.size() && s[pos_ + 1] == '/') || (c == ';' && asm_depth_ > 0)) {
        while (pos_ < s.size() && s[pos_] != '\n') advance();
        space = true;
        continue;
      }
      if (c == '/' && pos_ + 1 < s.size() && s[pos_ + 1] == '*') {
        SourceLoc start = loc();
        advance();
        advance();
        bool closed = false;
        while (pos_ < s.size()) {
          if (s[pos_] == '*' && pos_ + 1 < s.size() && s[pos_ + 1] == '/') {
            advance();
            advance();
            closed = true;
            break;
          }
          if (s[pos_] == '\n')
            newline();
          else
            advance();
        }
        if (!closed) diags_.error(start, "unterminated /* comment");
        space = true;
        continue;
      }
      Token t;
      t.loc = loc();
      t.line_start = line_start;
      t.space_before = space;
      line_start = false;
      space = false;
      size_t begin = pos_;
      if (is_ident_start(c)) {
        while (pos_ < s.size() && is_ident_char(s[pos_])) advance();
        t.kind = TokenKind::Identifier;
      } else if (is_digit(c) || (c == '.' && pos_ + 1 < s.size() && is_digit(s[pos_ + 1]))) {
        t.kind = lex_number();
      } else if (c == '"') {
        advance();
        bool closed = false;
        while (pos_ < s.size() && s[pos_] != '\n') {
          // A backslash right after a non-ASCII byte is the trail byte of a Shift-JIS (or other
          // double-byte) character, as in Japanese annotation strings, not an escape.
          bool trail = pos_ > begin + 1 && static_cast<unsigned char>(s[pos_ - 1]) >= 0x80;
          if (s[pos_] == '\\' && !trail && pos_ + 1 < s.size() && s[pos_ + 1] != '\n')
            advance();
          else if (s[pos_] == '"') {
            advance();
            closed = true;
            break;
          }
          advance();
        }
        if (!closed) report(out, t.loc, "unterminated string literal", t.line_start);
        t.kind = TokenKind::StringLiteral;
      } else {
        std::string_view rest(s.data() + pos_, s.size() - pos_);
        std::string_view match;
        for (std::string_view p : kPuncts)
          if (p[0] == c && rest.substr(0, p.size()) == p) {  // first char first: the scan is hot
            match = p;
            break;
          }
        if (match.empty()) {
          report(out, t.loc,
                 std::string("unexpected character '") +
                     (std::isprint(static_cast<unsigned char>(c))
                          ? std::string(1, c)
                          : "\\x" + hex(static_cast<unsigned char>(c))) +
                     "'",
                 t.line_start);
          advance();
          continue;
        }
        for (size_t i = 0; i < match.size(); ++i) advance();
        t.kind = (match == "#") ? TokenKind::Hash : TokenKind::Punct;
      }
      t.text.assign(s, begin, pos_ - begin);
      if (!closed_string(t)) t.text += '"';
      track_asm_block(t);
      out.push_back(std::move(t));
    }
    Token end;
    end.kind = TokenKind::End;
    end.loc = loc();
    end.line_start = true;
    out.push_back(end);
    return out;
  }

 private:
  // A lexical error: reported now, or held back as an Invalid token for the preprocessor.
  void report(std::vector<Token>& out, SourceLoc at, std::string message, bool line_start) {
    if (!defer_) {
      diags_.error(at, message);
      return;
    }
    Token e;
    e.kind = TokenKind::Invalid;
    e.text = std::move(message);
    e.loc = at;
    e.line_start = line_start;
    out.push_back(std::move(e));
  }

  // Follows `asm {` ... `}` so that ';' starts a comment inside (braces nest).
  void track_asm_block(const Token& t) {
    // Inside a directive (#define X asm { ...) the block's text is not here: leave ';' alone.
    if (t.line_start) in_directive_ = t.kind == TokenKind::Hash;
    if (in_directive_) return;
    if (t.kind == TokenKind::Identifier && t.text == "asm" && asm_depth_ == 0) {
      asm_open_ = true;
      return;
    }
    if (t.kind == TokenKind::Punct && t.text == "{") {
      if (asm_open_ || asm_depth_ > 0) ++asm_depth_;
    } else if (t.kind == TokenKind::Punct && t.text == "}" && asm_depth_ > 0) {
      --asm_depth_;
    }
    asm_open_ = false;
  }

  static std::string hex(unsigned v) {
    const char* d = "0123456789abcdef";
    return {d[v >> 4], d[v & 15]};
  }
  // An unterminated string is closed so later stages never see a malformed literal.
  static bool closed_string(const Token& t) {
    return t.kind != TokenKind::StringLiteral || (t.text.size() >= 2 && t.text.back() == '"');
  }

  TokenKind lex_number() {
    const std::string& s = file_.text;
    bool is_float = false;
    if (s[pos_] == '0' && pos_ + 1 < s.size() && (s[pos_ + 1] == 'x' || s[pos_ + 1] == 'X')) {
      advance();
      advance();
      while (pos_ < s.size() && std::isxdigit(static_cast<unsigned char>(s[pos_]))) advance();
    } else {
      while (pos_ < s.size() && is_digit(s[pos_])) advance();
      if (pos_ < s.size() && s[pos_] == '.') {
        is_float = true;
        advance();
        while (pos_ < s.size() && is_digit(s[pos_])) advance();
      }
      if (pos_ < s.size() && (s[pos_] == 'e' || s[pos_] == 'E')) {
        size_t save = pos_;
        advance();
        if (pos_ < s.size() && (s[pos_] == '+' || s[pos_] == '-')) advance();
        if (pos_ < s.size() && is_digit(s[pos_])) {
          is_float = true;
          while (pos_ < s.size() && is_digit(s[pos_])) advance();
        } else {
          col_ -= uint32_t(pos_ - save);
          pos_ = save;
        }
      }
    }
    // Suffixes: f h F H l L (float), u U l L (int).
    while (pos_ < s.size() && std::strchr("fFhHuUlL", s[pos_]) && s[pos_] != '\0') {
      if (std::strchr("fFhH", s[pos_])) is_float = true;
      advance();
    }
    // Like C's pp-numbers, letters glued to a number stay in its token ("2D" in tex##2D).
    while (pos_ < s.size() && is_ident_char(s[pos_])) advance();
    return is_float ? TokenKind::FloatLiteral : TokenKind::IntLiteral;
  }

  SourceLoc loc() const { return SourceLoc{id_, line_, col_}; }
  void advance() {
    ++pos_;
    ++col_;
  }
  void newline() {
    ++pos_;
    ++line_;
    col_ = 1;
  }

  const SourceFile& file_;
  uint32_t id_;
  Diagnostics& diags_;
  bool defer_ = false;  // lexical errors become Invalid tokens
  bool asm_open_ = false;  // the last token was `asm`
  bool in_directive_ = false;  // on a '#' line
  int asm_depth_ = 0;      // brace depth inside an asm block
  size_t pos_ = 0;
  uint32_t line_ = 1, col_ = 1;
};

}  // namespace

std::string assembly_version(std::string_view text) {
  size_t i = 0;
  while (i < text.size()) {
    char c = text[i];
    // Comments and preprocessor lines (#define CV_ONE 1) may come before the version.
    if (c == ';' || c == '#' || (c == '/' && i + 1 < text.size() && text[i + 1] == '/')) {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      size_t end = text.find("*/", i + 2);
      i = end == std::string_view::npos ? text.size() : end + 2;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else {
      size_t b = i;
      while (i < text.size() && (is_ident_char(text[i]) || text[i] == '.')) ++i;
      std::string w(text.substr(b, i - b));
      for (char& ch : w) ch = char(std::tolower(static_cast<unsigned char>(ch)));
      for (char& ch : w)
        if (ch == '.') ch = '_';
      // vs_1_1, ps_1_4, ps_2_x, vs_3_sw, ps_2_0 ...
      bool version = w.size() >= 6 && (w[0] == 'v' || w[0] == 'p') && w[1] == 's' && w[2] == '_' &&
                     std::isdigit(static_cast<unsigned char>(w[3])) && w[4] == '_';
      return version ? std::string(text.substr(b, i - b)) : "";
    }
  }
  return "";
}

std::vector<Token> lex(const SourceFile& file, uint32_t file_id, Diagnostics& diags,
                       bool defer_errors) {
  return Lexer(file, file_id, diags, defer_errors).run();
}

}  // namespace fx
