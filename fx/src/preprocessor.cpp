#include "fx/preprocessor.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

namespace fx {

std::optional<std::string> read_text_file(const std::string& path) {
  // One open and one read sized by fstat, no stream buffers in between.
  int fd = open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st;
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    close(fd);
    return std::nullopt;
  }
  std::string text(size_t(st.st_size), '\0');
  size_t got = 0;
  for (;;) {
    if (got == text.size()) text.resize(text.size() + 4096);  // the file grew since fstat
    ssize_t n = read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      close(fd);
      return std::nullopt;
    }
    if (n == 0) break;
    got += size_t(n);
  }
  close(fd);
  text.resize(got);
  return text;
}

std::pair<std::string, std::string> parse_define(const std::string& text) {
  size_t eq = text.find('=');
  if (eq == std::string::npos) return {text, "1"};
  return {text.substr(0, eq), text.substr(eq + 1)};
}

namespace {

// Windows resolves include paths without regard to case: finds `path` component by component,
// matching each name case-insensitively where the exact name does not exist.
std::optional<std::string> find_ignoring_case(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path found = path.root_path();
  for (const fs::path& part : path.relative_path()) {
    if (part == "." || part == ".." || fs::exists(found / part, ec)) {
      found /= part;
      continue;
    }
    bool matched = false;
    fs::directory_iterator it(found.empty() ? fs::path(".") : found, ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
      std::string name = it->path().filename().string();
      if (iequals(name, part.string())) {
        found /= name;
        matched = true;
        break;
      }
    }
    if (!matched) return std::nullopt;
  }
  return found.string();
}

using HideSet = std::shared_ptr<const std::set<std::string>>;

struct PPToken {
  Token tok;
  HideSet hide;
};

struct Macro {
  bool function_like = false;
  bool variadic = false;
  std::vector<std::string> params;
  std::vector<Token> body;
  SourceLoc loc;
};

HideSet with(const HideSet& h, const std::string& name) {
  auto s =
      h ? std::make_shared<std::set<std::string>>(*h) : std::make_shared<std::set<std::string>>();
  s->insert(name);
  return s;
}
HideSet intersect(const HideSet& a, const HideSet& b) {
  auto s = std::make_shared<std::set<std::string>>();
  if (a && b)
    std::set_intersection(a->begin(), a->end(), b->begin(), b->end(),
                          std::inserter(*s, s->begin()));
  return s;
}
bool hidden(const PPToken& t) {
  return t.hide && t.hide->count(t.tok.text);
}

std::string spell(const std::vector<Token>& toks) {
  std::string s;
  for (size_t i = 0; i < toks.size(); ++i) {
    if (i && toks[i].space_before) s += ' ';
    s += toks[i].text;
  }
  return s;
}

std::string escape_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

class Preprocessor {
 public:
  Preprocessor(SourceManager& sm, const PreprocessOptions& o, Diagnostics& d)
      : sources_(sm), options_(o), diags_(d) {
    for (const auto& [name, value] : o.defines) {
      Macro m;
      uint32_t id = sources_.add("<command line>", value.empty() ? "1" : value);
      Diagnostics ignored;
      m.body = lex(sources_.file(id), id, ignored);
      m.body.pop_back();  // End
      macros_[name] = std::move(m);
    }
  }

  std::vector<Token> run(uint32_t main_file) {
    process_file(main_file, SourceLoc{});
    Token end;
    end.kind = TokenKind::End;
    end.loc = end_loc_;
    out_.push_back(end);
    return std::move(out_);
  }

 private:
  struct Cond {
    bool active;  // this branch's tokens are emitted
    bool taken;   // some branch of this #if has been active
    bool parent_active;
    bool seen_else;
    SourceLoc loc;
  };

  void process_file(uint32_t file_id, SourceLoc include_loc) {
    const SourceFile& file = sources_.file(file_id);
    if (once_.count(file.path)) return;
    if (include_stack_.size() >= options_.max_include_depth) {
      diags_.error(include_loc, "#include nested more than " +
                                    std::to_string(options_.max_include_depth) + " levels deep");
      return;
    }
    include_stack_.push_back(file.path);
    std::vector<Token> toks = lex(file, file_id, diags_, /*defer_errors=*/true);
    if (include_stack_.size() == 1) end_loc_ = toks.back().loc;  // "end of file" is the main file's
    std::vector<Cond> conds;
    std::vector<PPToken> pending;
    auto active = [&] { return conds.empty() || conds.back().active; };
    size_t i = 0;
    while (toks[i].kind != TokenKind::End) {
      if (toks[i].kind == TokenKind::Hash && toks[i].line_start) {
        size_t j = i + 1;
        while (toks[j].kind != TokenKind::End && !toks[j].line_start) ++j;
        std::vector<Token> line;
        for (size_t k = i + 1; k < j; ++k) {
          // A directive's lexical errors count in active groups only, and not in the free
          // text of #error and #warning ("#error don't build this").
          if (toks[k].kind != TokenKind::Invalid) {
            line.push_back(toks[k]);
          } else if (active() && toks[i + 1].text != "error" && toks[i + 1].text != "warning") {
            diags_.error(toks[k].loc, toks[k].text);
          }
        }
        flush(pending);
        directive(toks[i], line, conds, file_id);
        i = j;
        continue;
      }
      if (toks[i].kind == TokenKind::Invalid) {
        if (active()) diags_.error(toks[i].loc, toks[i].text);  // skipped groups hold any text
      } else if (active()) {
        pending.push_back({toks[i], nullptr});
      }
      ++i;
    }
    flush(pending);
    for (const Cond& c : conds)
      diags_.error(c.loc, "unterminated conditional directive (missing #endif)");
    include_stack_.pop_back();
  }

  void flush(std::vector<PPToken>& pending) {
    if (pending.empty()) return;
    std::vector<PPToken> expanded = expand(std::move(pending));
    for (PPToken& t : expanded) out_.push_back(std::move(t.tok));
    pending.clear();
  }

  void directive(const Token& hash, const std::vector<Token>& line, std::vector<Cond>& conds,
                 uint32_t file_id) {
    bool active = conds.empty() || conds.back().active;
    if (line.empty()) return;  // null directive
    const Token& name = line[0];
    const std::string& d = name.text;
    if (d == "if" || d == "ifdef" || d == "ifndef") {
      bool value = false;
      if (active) {
        if (d == "if") {
          value = eval_condition(std::vector<Token>(line.begin() + 1, line.end()), name.loc);
        } else if (line.size() < 2 || !line[1].is_ident()) {
          diags_.error(name.loc, "#" + d + " expects a macro name");
        } else {
          value = macros_.count(line[1].text) != 0;
          if (d == "ifndef") value = !value;
        }
      }
      conds.push_back({active && value, active && value, active, false, hash.loc});
      return;
    }
    if (d == "elif" || d == "else") {
      if (conds.empty() || conds.back().seen_else) {
        diags_.error(name.loc, conds.empty() ? "#" + d + " without #if" : "#" + d + " after #else");
        return;
      }
      Cond& c = conds.back();
      if (d == "else") {
        c.seen_else = true;
        c.active = c.parent_active && !c.taken;
      } else {
        bool v = c.parent_active && !c.taken &&
                 eval_condition(std::vector<Token>(line.begin() + 1, line.end()), name.loc);
        c.active = v;
      }
      c.taken = c.taken || c.active;
      return;
    }
    if (d == "endif") {
      if (conds.empty())
        diags_.error(name.loc, "#endif without #if");
      else
        conds.pop_back();
      return;
    }
    if (!active) return;
    if (d == "define") return define(line, name.loc);
    if (d == "undef") {
      if (line.size() < 2 || !line[1].is_ident())
        diags_.error(name.loc, "#undef expects a macro name");
      else
        macros_.erase(line[1].text);
      return;
    }
    if (d == "include") return include(line, name.loc, file_id);
    if (d == "error") {
      diags_.error(hash.loc, "#error " + spell(std::vector<Token>(line.begin() + 1, line.end())));
      return;
    }
    if (d == "warning") {
      diags_.warning(hash.loc,
                     "#warning " + spell(std::vector<Token>(line.begin() + 1, line.end())));
      return;
    }
    if (d == "pragma") {
      if (line.size() >= 2 && line[1].text == "once") {
        once_.insert(sources_.file(file_id).path);
        return;
      }
      Token p;
      p.kind = TokenKind::Pragma;
      p.loc = hash.loc;
      p.line_start = true;
      p.text = "#pragma " + spell(std::vector<Token>(line.begin() + 1, line.end()));
      out_.push_back(p);
      return;
    }
    if (d == "line") return;  // Accepted; locations keep pointing at the real file and line.
    diags_.error(name.loc, "unknown preprocessor directive '#" + d + "'");
  }

  void define(const std::vector<Token>& line, SourceLoc loc) {
    if (line.size() < 2 || !line[1].is_ident()) {
      diags_.error(loc, "#define expects a macro name");
      return;
    }
    Macro m;
    m.loc = line[1].loc;
    size_t i = 2;
    if (i < line.size() && line[i].is("(") && !line[i].space_before) {
      m.function_like = true;
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i].is(")")) {
          closed = true;
          ++i;
          break;
        }
        if (line[i].is("..."))
          m.variadic = true;
        else if (line[i].is_ident())
          m.params.push_back(line[i].text);
        else if (!line[i].is(",")) {
          diags_.error(line[i].loc, "unexpected '" + line[i].text + "' in macro parameter list");
          return;
        }
        ++i;
      }
      if (!closed) {
        diags_.error(loc, "missing ')' in macro parameter list");
        return;
      }
    }
    m.body.assign(line.begin() + long(i), line.end());
    macros_[line[1].text] = std::move(m);
  }

  void include(const std::vector<Token>& line, SourceLoc loc, uint32_t file_id) {
    std::string target;
    bool angled = false;
    if (line.size() >= 2 && line[1].kind == TokenKind::StringLiteral) {
      target = line[1].text.substr(1, line[1].text.size() - 2);
    } else if (line.size() >= 2 && line[1].is("<")) {
      angled = true;
      for (size_t i = 2; i < line.size() && !line[i].is(">"); ++i) target += line[i].text;
    } else {
      diags_.error(loc, "#include expects \"file\" or <file>");
      return;
    }
    namespace fs = std::filesystem;
    // fxc on Windows: backslash separators ("inc\\common.fxh", ".\\x.fxh").
    std::replace(target.begin(), target.end(), '\\', '/');
    std::vector<std::string> candidates;
    std::string here = fs::path(sources_.file(file_id).path).parent_path().string();
    if (fs::path(target).is_absolute())
      candidates.push_back(target);
    else {
      if (!angled) candidates.push_back((fs::path(here) / target).lexically_normal().string());
      for (const std::string& dir : options_.include_dirs)
        candidates.push_back((fs::path(dir) / target).lexically_normal().string());
      if (angled) candidates.push_back((fs::path(here) / target).lexically_normal().string());
    }
    for (const std::string& path : candidates) {
      if (std::find(include_stack_.begin(), include_stack_.end(), path) != include_stack_.end()) {
        diags_.error(loc, "recursive #include of '" + target + "'");
        return;
      }
      auto text = options_.read_file ? options_.read_file(path) : read_text_file(path);
      if (!text) continue;
      uint32_t id = sources_.add(path, std::move(*text));
      process_file(id, loc);
      return;
    }
    if (!options_.read_file) {
      for (const std::string& path : candidates) {
        auto real = find_ignoring_case(path);
        if (!real) continue;
        auto text = read_text_file(*real);
        if (!text) continue;
        if (std::find(include_stack_.begin(), include_stack_.end(), *real) !=
            include_stack_.end()) {
          diags_.error(loc, "recursive #include of '" + target + "'");
          return;
        }
        diags_.warning(loc, "'" + target + "' is '" +
                                fs::path(*real).lexically_relative(here.empty() ? "." : here)
                                    .generic_string() +
                                "' on disk (names differ in case; Windows ignores that, other "
                                "systems do not)");
        uint32_t id = sources_.add(*real, std::move(*text));
        process_file(id, loc);
        return;
      }
    }
    diags_.error(loc, "cannot open include file '" + target + "'");
  }

  // ---- macro expansion (Prosser's hide-set algorithm) ----

  std::vector<PPToken> expand(std::vector<PPToken> input) {
    std::vector<PPToken> out;
    std::reverse(input.begin(), input.end());  // a stack: back() is the next token
    while (!input.empty()) {
      PPToken t = std::move(input.back());
      input.pop_back();
      if (t.tok.is_ident() && t.tok.text == "__LINE__") {
        t.tok.kind = TokenKind::IntLiteral;
        t.tok.text = std::to_string(t.tok.loc.line);
        out.push_back(std::move(t));
        continue;
      }
      if (t.tok.is_ident() && t.tok.text == "__FILE__" && t.tok.loc.valid()) {
        t.tok.kind = TokenKind::StringLiteral;
        t.tok.text = escape_string(sources_.file(t.tok.loc.file).path);
        out.push_back(std::move(t));
        continue;
      }
      auto it = t.tok.is_ident() && !hidden(t) ? macros_.find(t.tok.text) : macros_.end();
      if (it == macros_.end()) {
        out.push_back(std::move(t));
        continue;
      }
      const Macro& m = it->second;
      if (!m.function_like) {
        push_replacement(input, substitute(m, {}, t, with(t.hide, t.tok.text)));
        continue;
      }
      if (input.empty() || !input.back().tok.is("(")) {
        out.push_back(std::move(t));
        continue;
      }
      input.pop_back();  // (
      std::vector<std::vector<PPToken>> args(1);
      int depth = 0;
      bool closed = false;
      HideSet rparen_hide;
      while (!input.empty()) {
        PPToken a = std::move(input.back());
        input.pop_back();
        if (a.tok.is("(")) ++depth;
        if (a.tok.is(")")) {
          if (depth == 0) {
            closed = true;
            rparen_hide = a.hide;
            break;
          }
          --depth;
        }
        if (a.tok.is(",") && depth == 0 && !(m.variadic && args.size() > m.params.size())) {
          args.emplace_back();
          continue;
        }
        args.back().push_back(std::move(a));
      }
      if (!closed) {
        diags_.error(t.tok.loc, "unterminated call of macro '" + t.tok.text + "'");
        return out;
      }
      if (args.size() == 1 && args[0].empty() && m.params.empty()) args.clear();
      size_t expected = m.params.size() + (m.variadic ? 1 : 0);
      if (args.size() < m.params.size() && m.variadic) args.resize(expected);
      if (args.size() != expected && !(m.params.size() == 1 && args.empty())) {
        diags_.error(t.tok.loc, "macro '" + t.tok.text + "' takes " +
                                    std::to_string(m.params.size()) + " arguments, " +
                                    std::to_string(args.size()) + " given");
        continue;
      }
      if (args.empty() && m.params.size() == 1) args.emplace_back();
      HideSet hs = with(intersect(t.hide, rparen_hide), t.tok.text);
      push_replacement(input, substitute(m, args, t, hs));
    }
    return out;
  }

  void push_replacement(std::vector<PPToken>& input, std::vector<PPToken> repl) {
    for (auto r = repl.rbegin(); r != repl.rend(); ++r) input.push_back(std::move(*r));
  }

  std::vector<PPToken> substitute(const Macro& m, const std::vector<std::vector<PPToken>>& args,
                                  const PPToken& use, const HideSet& hs) {
    auto param_index = [&](const Token& t) -> int {
      if (!t.is_ident()) return -1;
      for (size_t i = 0; i < m.params.size(); ++i)
        if (m.params[i] == t.text) return int(i);
      if (m.variadic && t.text == "__VA_ARGS__") return int(m.params.size());
      return -1;
    };
    std::vector<PPToken> out;
    const std::vector<Token>& body = m.body;
    for (size_t i = 0; i < body.size(); ++i) {
      const Token& b = body[i];
      if (m.function_like && b.kind == TokenKind::Hash && i + 1 < body.size() &&
          param_index(body[i + 1]) >= 0) {
        std::vector<Token> raw;
        for (const PPToken& a : args[size_t(param_index(body[i + 1]))]) raw.push_back(a.tok);
        Token s;
        s.kind = TokenKind::StringLiteral;
        s.text = escape_string(spell(raw));
        s.space_before = b.space_before;
        out.push_back({s, hs});
        ++i;
        continue;
      }
      bool pasted_next = i + 1 < body.size() && body[i + 1].is("##");
      bool pasted_prev = i > 0 && body[i - 1].is("##");
      if (b.is("##")) continue;
      int pi = param_index(b);
      std::vector<PPToken> piece;
      if (pi >= 0) {
        piece = (pasted_next || pasted_prev) ? args[size_t(pi)] : expand(args[size_t(pi)]);
      } else {
        piece.push_back({b, hs});
      }
      if (pasted_prev && !out.empty() && !piece.empty()) {
        // The pasted token keeps the left operand's kind: tex ## 2D is an identifier.
        out.back().tok.text += piece.front().tok.text;
        piece.erase(piece.begin());
      }
      for (PPToken& p : piece) out.push_back(std::move(p));
    }
    for (size_t i = 0; i < out.size(); ++i) {
      out[i].tok.loc = use.tok.loc;
      out[i].tok.line_start = false;
      if (i == 0) out[i].tok.space_before = use.tok.space_before;
      out[i].hide = out[i].hide ? out[i].hide : hs;
      if (out[i].hide != hs) {
        auto merged = std::make_shared<std::set<std::string>>(*out[i].hide);
        merged->insert(hs->begin(), hs->end());
        out[i].hide = merged;
      }
    }
    return out;
  }

  // ---- #if expressions ----

  bool eval_condition(const std::vector<Token>& line, SourceLoc loc) {
    std::vector<PPToken> pre;
    for (size_t i = 0; i < line.size(); ++i) {
      if (line[i].is_ident() && line[i].text == "defined") {
        size_t j = i + 1;
        bool paren = j < line.size() && line[j].is("(");
        if (paren) ++j;
        if (j >= line.size() || !line[j].is_ident()) {
          diags_.error(line[i].loc, "'defined' expects a macro name");
          return false;
        }
        Token v = line[i];
        v.kind = TokenKind::IntLiteral;
        v.text = macros_.count(line[j].text) ? "1" : "0";
        pre.push_back({v, nullptr});
        i = j + (paren ? 1 : 0);
        if (paren && (i >= line.size() || !line[i].is(")"))) {
          diags_.error(line[i - 1].loc, "missing ')' after 'defined'");
          return false;
        }
        continue;
      }
      pre.push_back({line[i], nullptr});
    }
    std::vector<PPToken> expanded = expand(std::move(pre));
    cond_toks_.clear();
    for (PPToken& t : expanded) cond_toks_.push_back(std::move(t.tok));
    cond_pos_ = 0;
    cond_error_ = false;
    if (cond_toks_.empty()) {
      diags_.error(loc, "#if with no expression");
      return false;
    }
    long long v = cond_ternary();
    if (!cond_error_ && cond_pos_ < cond_toks_.size())
      cond_fail(cond_toks_[cond_pos_].loc,
                "unexpected '" + cond_toks_[cond_pos_].text + "' in #if expression");
    return !cond_error_ && v != 0;
  }

  void cond_fail(SourceLoc loc, std::string msg) {
    if (!cond_error_) diags_.error(loc, std::move(msg));
    cond_error_ = true;
  }
  const Token* cond_peek() const {
    return cond_pos_ < cond_toks_.size() ? &cond_toks_[cond_pos_] : nullptr;
  }
  bool cond_accept(const char* p) {
    if (cond_peek() && cond_peek()->kind == TokenKind::Punct && cond_peek()->text == p) {
      ++cond_pos_;
      return true;
    }
    return false;
  }
  long long cond_ternary() {
    long long c = cond_binary(0);
    if (cond_accept("?")) {
      long long a = cond_ternary();
      if (!cond_accept(":")) cond_fail(cond_loc(), "expected ':' in #if expression");
      long long b = cond_ternary();
      return c ? a : b;
    }
    return c;
  }
  SourceLoc cond_loc() const {
    return cond_peek() ? cond_peek()->loc
                       : (cond_toks_.empty() ? SourceLoc{} : cond_toks_.back().loc);
  }
  long long cond_binary(int level) {
    const auto& kLevels = binary_operator_levels();
    if (level == int(kLevels.size())) return cond_unary();
    long long lhs = cond_binary(level + 1);
    for (;;) {
      const Token* t = cond_peek();
      if (!t || t->kind != TokenKind::Punct) return lhs;
      const auto& ops = kLevels[size_t(level)];
      if (std::find(ops.begin(), ops.end(), t->text) == ops.end()) return lhs;
      std::string op = t->text;
      SourceLoc oploc = t->loc;
      ++cond_pos_;
      long long rhs = cond_binary(level + 1);
      if (op == "||")
        lhs = lhs || rhs;
      else if (op == "&&")
        lhs = lhs && rhs;
      else if (op == "|")
        lhs |= rhs;
      else if (op == "^")
        lhs ^= rhs;
      else if (op == "&")
        lhs &= rhs;
      else if (op == "==")
        lhs = lhs == rhs;
      else if (op == "!=")
        lhs = lhs != rhs;
      else if (op == "<")
        lhs = lhs < rhs;
      else if (op == ">")
        lhs = lhs > rhs;
      else if (op == "<=")
        lhs = lhs <= rhs;
      else if (op == ">=")
        lhs = lhs >= rhs;
      else if (op == "<<")
        lhs = (rhs >= 0 && rhs < 63) ? (long long)((unsigned long long)lhs << rhs) : 0;
      else if (op == ">>")
        lhs = (rhs >= 0 && rhs < 63) ? lhs >> rhs : 0;
      else if (op == "+")
        lhs = (long long)((unsigned long long)lhs + (unsigned long long)rhs);
      else if (op == "-")
        lhs = (long long)((unsigned long long)lhs - (unsigned long long)rhs);
      else if (op == "*")
        lhs = (long long)((unsigned long long)lhs * (unsigned long long)rhs);
      else if (rhs == 0 || (lhs == LLONG_MIN && rhs == -1)) {
        cond_fail(oploc, "division by zero in #if expression");
        lhs = 0;
      } else
        lhs = op == "/" ? lhs / rhs : lhs % rhs;
    }
  }
  long long cond_unary() {
    if (cond_accept("!")) return !cond_unary();
    if (cond_accept("-")) return (long long)(0ull - (unsigned long long)cond_unary());
    if (cond_accept("+")) return cond_unary();
    if (cond_accept("~")) return ~cond_unary();
    if (cond_accept("(")) {
      long long v = cond_ternary();
      if (!cond_accept(")")) cond_fail(cond_loc(), "expected ')' in #if expression");
      return v;
    }
    const Token* t = cond_peek();
    if (!t) {
      cond_fail(cond_loc(), "#if expression ends too early");
      return 0;
    }
    ++cond_pos_;
    if (t->kind == TokenKind::IntLiteral) {
      try {
        return (long long)std::stoull(t->text, nullptr, 0);
      } catch (...) {
        cond_fail(t->loc, "bad number '" + t->text + "' in #if expression");
        return 0;
      }
    }
    if (t->kind == TokenKind::Identifier) {
      if (t->text == "true") return 1;
      return 0;  // an undefined name counts as 0, as in C
    }
    cond_fail(t->loc, "unexpected '" + t->text + "' in #if expression");
    return 0;
  }

  SourceManager& sources_;
  const PreprocessOptions& options_;
  Diagnostics& diags_;
  std::map<std::string, Macro> macros_;
  std::vector<std::string> include_stack_;
  std::set<std::string> once_;
  std::vector<Token> out_;
  SourceLoc end_loc_;
  std::vector<Token> cond_toks_;
  size_t cond_pos_ = 0;
  bool cond_error_ = false;
};

}  // namespace

std::vector<Token> preprocess(SourceManager& sources, uint32_t main_file,
                              const PreprocessOptions& options, Diagnostics& diags) {
  return Preprocessor(sources, options, diags).run(main_file);
}

}  // namespace fx
