// Recursive-descent parser for the effect language. HLSL bodies are not parsed here (glslang
// does that); the parser records where they are and what they reference.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "fx/ast.h"
#include "fx/validate.h"
#include "asm_shader.h"
#include "d3d10_objects.h"
#include "d3d10_states.h"

namespace fx {

namespace {

struct ParseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const std::set<std::string> kStorage = {"static", "const",    "uniform", "shared",
                                        "extern", "volatile", "inline",  "groupshared"};
const std::set<std::string> kTypeModifiers = {
    "row_major",       "column_major", "precise",  "snorm",         "unorm",
    "nointerpolation", "linear",       "centroid", "noperspective", "sample"};
const std::set<std::string> kParamQualifiers = {
    "in",       "out",       "inout",           "uniform",       "const",
    "centroid", "linear",    "nointerpolation", "noperspective", "sample",
    "precise",  "row_major", "column_major",    "point",         "line",
    "triangle", "lineadj",   "triangleadj"};

// Effect keywords are case-insensitive in fxc (Technique, PASS, Sampler_State, null).
bool is_technique_keyword(const std::string& s) {
  return iequals(s, "technique") || iequals(s, "technique9") || iequals(s, "technique10");
}
bool is_keyword(const Token& t, const char* keyword) {
  return t.is_ident() && iequals(t.text, keyword);
}

class Parser {
 public:
  Parser(Effect& fx, Diagnostics& d, const ParseOptions& o)
      : fx_(fx), t_(fx.tokens), diags_(d), opt_(o) {}

  void run() {
    while (!at_end()) {
      size_t start = pos_;
      try {
        top_level();
      } catch (const ParseError&) {
        sync(start);
        if (pos_ == start) ++pos_;
      }
    }
  }

 private:
  // ---- token helpers ----
  const Token& peek(size_t ahead = 0) const {
    size_t i = std::min(pos_ + ahead, t_.size() - 1);
    return t_[i];
  }
  bool at_end() const { return peek().kind == TokenKind::End; }
  bool check(const char* s) const { return peek().is(s); }
  bool accept(const char* s) {
    if (!check(s)) return false;
    ++pos_;
    return true;
  }
  const Token& next() {
    const Token& t = peek();
    if (!at_end()) ++pos_;
    return t;
  }
  [[noreturn]] void fail(const Token& at, const std::string& msg) {
    diags_.error(at.loc, msg);
    throw ParseError(msg);
  }
  static std::string describe(const Token& t) {
    if (t.kind == TokenKind::End) return "end of file";
    return "'" + t.text + "'";
  }
  void expect(const char* s, const char* context) {
    if (!accept(s))
      fail(peek(), std::string("expected '") + s + "' " + context + ", found " + describe(peek()));
  }
  const Token& expect_ident(const char* what) {
    if (!peek().is_ident())
      fail(peek(), std::string("expected ") + what + ", found " + describe(peek()));
    return next();
  }
  // Recovers after an error in the top-level item that began at `start`: skips to the end of
  // that item, i.e. past the '}' that closes every brace opened since `start`, or past the next
  // ';' at depth 0 when no brace is open.
  void sync(size_t start) {
    int depth = 0;
    for (size_t i = start; i < pos_ && i < t_.size(); ++i) {
      if (t_[i].is("{"))
        ++depth;
      else if (t_[i].is("}"))
        --depth;
    }
    if (depth < 0) depth = 0;
    if (depth == 0 && pos_ > start && t_[pos_ - 1].is(";")) return;
    while (!at_end()) {
      const Token& t = next();
      if (t.is("{"))
        ++depth;
      else if (t.is("}")) {
        if (--depth <= 0) {
          accept(";");
          return;
        }
      } else if (t.is(";") && depth <= 0)
        return;
    }
  }
  // Skips a balanced (), [] or {} group starting at the current token.
  void skip_group() {
    const Token& open = peek();
    std::string o = open.text;
    std::string c = o == "(" ? ")" : o == "[" ? "]" : "}";
    int depth = 0;
    while (!at_end()) {
      const Token& t = next();
      if (t.is(o.c_str()))
        ++depth;
      else if (t.is(c.c_str()) && --depth == 0)
        return;
    }
    fail(open, "unbalanced '" + o + "': no matching '" + c + "' before the end of the file");
  }

  // ---- top level ----
  void top_level() {
    const Token& t = peek();
    if (t.kind == TokenKind::Pragma) {
      fx_.raw_items.push_back({uint32_t(pos_), uint32_t(pos_ + 1)});
      fx_.items.push_back({Item::Kind::Pragma, uint32_t(fx_.raw_items.size() - 1)});
      ++pos_;
      return;
    }
    if (accept(";")) return;
    if (opt_.standalone && t.loc.file != opt_.effect_file && t.is_ident() &&
        (is_technique_keyword(t.text) || is_keyword(t, "technique11") || is_keyword(t, "fxgroup")))
      return ignored_technique();
    if (t.is_ident() && is_technique_keyword(t.text)) return technique();
    if (is_keyword(t, "technique11") || is_keyword(t, "fxgroup"))
      fail(t, "'" + t.text +
                  "' belongs to Direct3D 11 effects (fx_5_0); a Direct3D 9 effect uses 'technique'");
    if (t.is_ident() && state_object_kind(t.text) && peek(1).is_ident()) return state_object();
    if (t.is("struct") && ((peek(1).is_ident() && peek(2).is("{")) || peek(1).is("{")))
      return struct_decl();
    if (t.is("typedef")) return typedef_decl();
    if ((t.is("cbuffer") || t.is("tbuffer")) && peek(1).is_ident()) return cbuffer();
    if (t.is("}")) fail(t, "unexpected '}' at file scope (unbalanced braces?)");
    if (is_keyword(t, "pass")) fail(t, "'" + t.text + "' outside a technique");
    declaration(pos_, "");
  }

  // technique11 T <...> { ... } or fxgroup G { ... } in a stand-alone shader: fxc outside the
  // effect profiles parses it and ignores it.
  void ignored_technique() {
    next();
    if (peek().is_ident()) next();
    if (check("<")) annotations();
    if (!check("{")) fail(peek(), "expected '{' to open the technique, found " + describe(peek()));
    skip_group();
    accept(";");
  }

  // Effect files reserve these words (in any case): fxc rejects them as names there.
  bool reserved_name(const Token& n) {
    static const char* const kReserved[] = {"technique", "pass",         "compile",
                                            "vertexshader", "pixelshader", "sampler_state"};
    if (opt_.standalone) return false;
    for (const char* r : kReserved)
      if (iequals(n.text, r)) {
        diags_.error(n.loc, "'" + n.text + "' is a reserved word in effects and cannot name a " +
                                "variable");
        return true;
      }
    return false;
  }

  // typedef [const] type name[, name]; an alias keeps its target's kind (typedef float4 color).
  void typedef_decl() {
    size_t begin = pos_;
    next();
    while (peek().is_ident() && (kStorage.count(peek().text) || kTypeModifiers.count(peek().text)))
      next();
    if (check("struct")) {
      // typedef struct { ... } Name;  or  typedef struct S Name;
      next();
      if (peek().is_ident()) next();
      if (check("{")) skip_group();
      for (;;) {
        const Token& n = expect_ident("a type name");
        types_.insert(n.text);
        if (!accept(",")) break;
      }
    } else {
      Type target = parse_type();
      for (;;) {
        const Token& n = expect_ident("a type name");
        if (!check("[")) {
          // typedef VS_OUTPUT PS_INPUT; names the struct itself (its members are looked up
          // by the struct's name); other aliases keep their own name.
          Type alias = target;
          if (target.base != BaseType::Struct) alias.name = n.text;
          aliases_[n.text] = alias;
        } else {
          array_dims();
          types_.insert(n.text);
        }
        if (!accept(",")) break;
      }
    }
    expect(";", "after typedef");
    fx_.raw_items.push_back({uint32_t(begin), uint32_t(pos_)});
    fx_.items.push_back({Item::Kind::Typedef, uint32_t(fx_.raw_items.size() - 1)});
  }

  static std::optional<StateObject::Kind> state_object_kind(const std::string& type) {
    if (iequals(type, "RasterizerState")) return StateObject::Kind::Rasterizer;
    if (iequals(type, "DepthStencilState")) return StateObject::Kind::DepthStencil;
    if (iequals(type, "BlendState")) return StateObject::Kind::Blend;
    return std::nullopt;
  }

  // RasterizerState name { CullMode = None; };  (also BlendState, DepthStencilState)
  void state_object() {
    const Token& type = next();
    StateObject o;
    o.kind = *state_object_kind(type.text);
    const Token& n = expect_ident("a state object name");
    o.name = n.text;
    o.loc = n.loc;
    if (check("[")) fail(peek(), "arrays of " + type.text + " objects are not supported");
    if (check("<")) annotations();
    if (check("{")) o.states = state_block(type.text.c_str());
    expect(";", ("after " + type.text + " '" + o.name + "'").c_str());
    fx_.state_objects.push_back(std::move(o));
  }

  void cbuffer() {
    next();
    std::string name = next().text;
    while (accept(":")) {
      expect_ident("a register");
      if (check("(")) skip_group();
    }
    expect("{", "to open the cbuffer");
    while (!at_end() && !check("}")) {
      size_t start = pos_;
      try {
        declaration(pos_, name);
      } catch (const ParseError&) {
        sync(start);
        if (pos_ == start) ++pos_;
      }
    }
    expect("}", "to close the cbuffer");
    accept(";");
  }

  void struct_decl() {
    Struct s;
    size_t begin = pos_;
    s.loc = next().loc;  // struct
    if (check("{")) {
      // struct { ... } var;  an anonymous struct gets a name fx9 re-emits it under.
      s.name = "fx9_anonymous_struct" + std::to_string(fx_.structs.size());
      s.anonymous = true;
    } else {
      s.name = next().text;
    }
    types_.insert(s.name);
    expect("{", "to open the struct");
    while (!at_end() && !check("}")) {
      std::vector<std::string> mods;
      while (peek().is_ident() &&
             (kTypeModifiers.count(peek().text) || kStorage.count(peek().text)))
        mods.push_back(next().text);
      Type type = parse_type();
      for (;;) {
        StructMember m;
        m.type = type;
        m.modifiers = mods;
        const Token& n = expect_ident("a member name");
        m.name = n.text;
        m.loc = n.loc;
        if (type.base == BaseType::Texture)
          diags_.error(n.loc, "a struct member cannot be a texture ('" + m.name + "' in '" +
                                  s.name + "')");
        m.array_dims = array_dims();
        if (accept(":")) m.semantic = expect_ident("a semantic").text;
        s.members.push_back(std::move(m));
        if (!accept(",")) break;
      }
      expect(";", "after a struct member");
    }
    expect("}", "to close the struct");
    if (peek().is_ident()) {
      // struct S { ... } var;  declares a variable too; re-emit the struct alone.
      s.tokens = {uint32_t(begin), uint32_t(pos_)};
      fx_.structs.push_back(std::move(s));
      fx_.items.push_back({Item::Kind::Struct, uint32_t(fx_.structs.size() - 1)});
      Type vt;
      vt.base = BaseType::Struct;
      vt.name = fx_.structs.back().name;
      declarators(vt, {}, {}, {uint32_t(begin), uint32_t(begin)}, "", begin);
      return;
    }
    expect(";", "after the struct");
    s.tokens = {uint32_t(begin), uint32_t(pos_)};
    fx_.structs.push_back(std::move(s));
    fx_.items.push_back({Item::Kind::Struct, uint32_t(fx_.structs.size() - 1)});
  }

  std::vector<uint32_t> array_dims() {
    std::vector<uint32_t> dims;
    while (check("[")) {
      const Token& open = next();
      if (accept("]")) {
        dims.push_back(0);  // unsized: from the initializer
        continue;
      }
      auto e = expression(false);
      // Literals, #defines (already expanded) and static const ints declared above.
      // HLSL divides ints as integers: 13 / 2 is 6.
      auto v = eval_number(fx_, *e, nullptr);
      if (!v || !std::isfinite(*v))
        fail(open, "array size '" + expr_to_hlsl(*e) + "' is not an integer constant");
      *v = std::trunc(*v);
      if (*v <= 0 || *v > 65536)
        fail(open, "array size " + expr_to_hlsl(*e) + " is out of range (1..65536)");
      dims.push_back(uint32_t(*v));
      expect("]", "after the array size");
    }
    return dims;
  }

  Type parse_type() {
    const Token& t = peek();
    if (!t.is_ident()) fail(t, "expected a type, found " + describe(t));
    if ((t.text == "vector" || t.text == "matrix") && peek(1).is("<")) {
      next();
      next();
      Type elem = parse_type();
      Type r = elem;
      r.name = t.text + "<" + elem.name;
      auto dim = [&]() {
        expect(",", "in the template argument list");
        const Token& n = next();
        auto d = n.kind == TokenKind::IntLiteral ? parse_bounded_uint(n.text, 4) : std::nullopt;
        if (!d || *d == 0) fail(n, "expected a dimension 1..4, found " + describe(n));
        r.name += "," + n.text;
        return *d;
      };
      if (t.text == "vector") {
        r.cols = dim();
      } else {
        r.is_matrix = true;
        r.rows = dim();
        r.cols = dim();
      }
      r.name += ">";
      expect(">", "to close the template argument list");
      return r;
    }
    if (auto b = builtin_type(t.text)) {
      next();
      // D3D10 Texture2D<float4>: skip the element type.
      if (b->base == BaseType::Texture && check("<")) {
        int depth = 0;
        do {
          if (check("<")) ++depth;
          if (check(">")) --depth;
          next();
        } while (depth > 0 && !at_end());
      }
      return *b;
    }
    if (auto alias = aliases_.find(t.text); alias != aliases_.end()) {
      next();
      return alias->second;
    }
    if (types_.count(t.text)) {
      next();
      Type s;
      s.base = BaseType::Struct;
      s.name = t.text;
      return s;
    }
    fail(t, "unknown type '" + t.text + "'");
  }

  // In a function signature an unknown type is reported and parsing goes on, so one missing
  // struct does not hide the next (listing 2.2 of the thesis names two).
  Type parse_type_lenient() {
    const Token& t = peek();
    if (t.is_ident() && !builtin_type(t.text) && !types_.count(t.text) && !aliases_.count(t.text) &&
        t.text != "vector" &&
        t.text != "matrix" && peek(1).is_ident()) {
      diags_.error(t.loc, "unknown type '" + t.text + "'");
      next();
      Type unknown;
      unknown.name = t.text;
      return unknown;
    }
    return parse_type();
  }

  // A global declaration: variables or a function.
  void declaration(size_t begin, const std::string& cbuffer_name) {
    // Function attributes such as [numthreads(...)] or [maxvertexcount(3)].
    while (check("[")) skip_group();
    std::vector<std::string> storage, mods;
    for (;;) {
      const Token& t = peek();
      if (!t.is_ident()) break;
      if (kStorage.count(t.text))
        storage.push_back(next().text);
      else if (kTypeModifiers.count(t.text))
        mods.push_back(next().text);
      else
        break;
    }
    if (check("struct") && peek(1).is_ident() && !peek(2).is("{")) next();  // "struct S var;"
    size_t type_begin = pos_;
    bool is_function = peek(1).is_ident() && peek(2).is("(");
    Type type = is_function ? parse_type_lenient() : parse_type();
    TokenRange type_range{uint32_t(type_begin), uint32_t(pos_)};
    if (peek().is_ident() && peek(1).is("(")) return function(begin, type, type_range);
    declarators(type, storage, mods, type_range, cbuffer_name, begin);
  }

  void declarators(const Type& type, const std::vector<std::string>& storage,
                   const std::vector<std::string>& mods, TokenRange type_range,
                   const std::string& cbuffer_name, size_t begin) {
    size_t first = fx_.variables.size();
    for (;;) {
      Variable v;
      v.type = type;
      v.storage = storage;
      v.modifiers = mods;
      v.type_tokens = type_range;
      v.cbuffer = cbuffer_name;
      const Token& n = expect_ident("a variable name");
      reserved_name(n);
      v.name = n.text;
      v.loc = n.loc;
      v.array_dims = array_dims();
      while (accept(":")) {
        const Token& s = expect_ident("a semantic or register");
        if ((s.text == "register" || s.text == "packoffset") && check("(")) {
          size_t b = pos_;
          skip_group();
          std::string r;
          for (size_t i = b + 1; i + 1 < pos_; ++i) r += t_[i].text;
          if (s.text == "register") v.register_binding = r;
        } else {
          v.semantic = s.text;
        }
      }
      if (check("<")) v.annotations = annotations();
      if (accept("=")) {
        size_t ib = pos_;
        v.initializer = initializer(v);
        v.init_tokens = {uint32_t(ib), uint32_t(pos_)};
        // float w[] = {...}: the size is the initializer's element count (flattened for vectors).
        if (!v.array_dims.empty() && v.array_dims[0] == 0 &&
            v.initializer->kind == Expr::Kind::InitList)
          v.array_dims[0] = unsized_count(v, *v.initializer);
      } else if (check("{") && opt_.standalone) {
        // float u : register(c1) {}; sampler s { FOO = bar; SetBlendState(a, b, c); }: a
        // state block fxc ignores outside effects, whatever it holds.
        skip_group();
      } else if (check("{") && (type.base == BaseType::Sampler)) {
        // D3D10: SamplerState s { Filter = ...; };
        auto e = std::make_unique<Expr>();
        e->kind = Expr::Kind::SamplerState;
        e->loc = peek().loc;
        e->states = state_block("sampler state");
        v.initializer = std::move(e);
      }
      fx_.variables.push_back(std::move(v));
      fx_.items.push_back({Item::Kind::Variable, uint32_t(fx_.variables.size() - 1)});
      if (!accept(",")) break;
    }
    expect(";", "after the declaration");
    for (size_t i = first; i < fx_.variables.size(); ++i)
      fx_.variables[i].tokens = {uint32_t(begin), uint32_t(pos_)};
  }

  std::unique_ptr<Expr> initializer(const Variable& v) {
    if (is_keyword(peek(), "sampler_state")) {
      auto e = std::make_unique<Expr>();
      e->kind = Expr::Kind::SamplerState;
      e->loc = next().loc;
      e->states = state_block("sampler_state");
      return e;
    }
    if (v.type.base == BaseType::Texture) {
      // texture t = NULL; or = 0; (fxc's spellings of "no texture bound yet", as SDK samples
      // and engines write them).
      if (is_keyword(peek(), "NULL") || (peek().kind == TokenKind::IntLiteral && peek().text == "0"))
        return make(Expr::Kind::Null, next(), "NULL");
      fail(peek(), "a texture cannot have an initializer");
    }
    return expression(false);
  }

  // < [const|static|uniform] type name[dims] = value [, name = value]; ... >
  static uint32_t unsized_count(const Variable& v, const Expr& list) {
    uint32_t per_element = v.type.rows * v.type.cols;
    for (size_t d = 1; d < v.array_dims.size(); ++d) per_element *= std::max(1u, v.array_dims[d]);
    bool nested = !list.children.empty() && list.children[0]->kind == Expr::Kind::InitList;
    if (nested || per_element <= 1) return uint32_t(list.children.size());
    return uint32_t((list.children.size() + per_element - 1) / per_element);
  }

  std::vector<Annotation> annotations() {
    expect("<", "to open annotations");
    std::vector<Annotation> out;
    while (!at_end() && !check(">")) {
      if (accept(";")) continue;
      while (peek().is_ident() && (kStorage.count(peek().text) || kTypeModifiers.count(peek().text))) {
        if (peek().text == "static" && !opt_.standalone)
          diags_.error(peek().loc, "an annotation cannot be 'static'");
        next();
      }
      Type type = parse_type();
      for (;;) {
        Annotation a;
        a.type = type;
        const Token& n = expect_ident("an annotation name");
        a.name = n.text;
        a.loc = n.loc;
        array_dims();
        expect("=", "after the annotation name");
        a.value = expression(true);
        if (!opt_.standalone)
          if (const Expr* ref = annotation_reference(*a.value, out))
            diags_.error(ref->loc, "annotation '" + a.name + "' refers to annotation '" +
                                       ref->text + "'; an annotation's value must be a constant");
        bool twice = std::any_of(out.begin(), out.end(),
                                 [&](const Annotation& prev) { return prev.name == a.name; });
        if (twice)
          diags_.error(n.loc, "annotation '" + a.name + "' is given twice");
        else
          out.push_back(std::move(a));
        if (!accept(",")) break;
      }
      expect(";", "after the annotation value");
    }
    expect(">", "to close annotations");
    return out;
  }

  // A name in an annotation's value that is an earlier annotation of the same list.
  static const Expr* annotation_reference(const Expr& e, const std::vector<Annotation>& earlier) {
    if (e.kind == Expr::Kind::Name)
      for (const Annotation& a : earlier)
        if (a.name == e.text) return &e;
    for (const auto& c : e.children)
      if (const Expr* r = annotation_reference(*c, earlier)) return r;
    return nullptr;
  }

  // Locals are never annotated in effects (float x <string s = "";> = 1; in a body), and they
  // cannot take the reserved words as names either.
  void check_locals(TokenRange body) {
    if (opt_.standalone) return;
    for (uint32_t i = body.begin + 1; i + 3 < body.end; ++i) {
      const Token& type = t_[i];
      const Token& name = t_[i + 1];
      if (!type.is_ident() || !name.is_ident() || t_[i - 1].is(".")) continue;
      bool is_type = builtin_type(type.text) || types_.count(type.text) || aliases_.count(type.text);
      if (!is_type) continue;
      const Token& after = t_[i + 2];
      if (after.is("<") && t_[i + 3].is_ident() &&
          (builtin_type(t_[i + 3].text) || iequals(t_[i + 3].text, "string")))
        diags_.error(after.loc, "local variable '" + name.text + "' cannot have annotations");
      else if (after.is("=") || after.is(";") || after.is(",") || after.is("[") || after.is(":"))
        reserved_name(name);
    }
  }

  void function(size_t begin, const Type& ret, TokenRange ret_range) {
    Function f;
    f.return_type = ret;
    f.return_type_tokens = ret_range;
    const Token& n = next();
    f.name = n.text;
    f.loc = n.loc;
    expect("(", "to open the parameter list");
    if (check("void") && peek(1).is(")")) next();
    while (!at_end() && !check(")")) {
      Param p;
      while (peek().is_ident() && kParamQualifiers.count(peek().text))
        p.qualifiers.push_back(next().text);
      size_t tb = pos_;
      p.type = parse_type_lenient();
      p.type_tokens = {uint32_t(tb), uint32_t(pos_)};
      const Token& pn = expect_ident("a parameter name");
      reserved_name(pn);
      p.name = pn.text;
      p.loc = pn.loc;
      p.array_dims = array_dims();
      while (accept(":")) {
        const Token& s = expect_ident("a semantic");
        if (s.text == "register" && check("(")) {
          size_t b = pos_;
          skip_group();
          for (size_t i = b + 1; i + 1 < pos_; ++i) p.register_binding += t_[i].text;
        } else {
          p.semantic = s.text;
        }
      }
      if (accept("=")) {
        size_t db = pos_;
        expression(false);
        p.has_default = true;
        p.default_tokens = {uint32_t(db), uint32_t(pos_)};
      }
      f.params.push_back(std::move(p));
      if (!accept(",")) break;
      if (check(")")) fail(peek(), "expected a parameter after ','");
    }
    expect(")", "to close the parameter list");
    if (accept(":")) f.return_semantic = expect_ident("a semantic").text;
    if (accept(";")) {
      f.is_definition = false;
    } else {
      if (!check("{"))
        fail(peek(),
             "expected '{' to open the body of '" + f.name + "', found " + describe(peek()));
      size_t body = pos_;
      skip_group();
      f.referenced = identifiers_in(t_, {uint32_t(body), uint32_t(pos_)});
      check_locals({uint32_t(body), uint32_t(pos_)});
    }
    f.tokens = {uint32_t(begin), uint32_t(pos_)};
    fx_.functions.push_back(std::move(f));
    fx_.items.push_back({Item::Kind::Function, uint32_t(fx_.functions.size() - 1)});
  }

  // ---- techniques ----
  void technique() {
    Technique tech;
    tech.loc = next().loc;
    if (peek().is_ident()) tech.name = next().text;
    if (check("<")) tech.annotations = annotations();
    expect("{", "to open the technique");
    while (!at_end() && !check("}")) {
      if (!is_keyword(peek(), "pass"))
        fail(peek(), "expected 'pass' inside technique, found " + describe(peek()));
      Pass p;
      p.loc = next().loc;
      if (peek().is_ident()) p.name = next().text;
      if (check("<")) p.annotations = annotations();
      p.states = state_block("pass");
      accept(";");
      tech.passes.push_back(std::move(p));
    }
    expect("}", "to close the technique");
    accept(";");
    fx_.techniques.push_back(std::move(tech));
    fx_.items.push_back({Item::Kind::Technique, uint32_t(fx_.techniques.size() - 1)});
  }

  std::vector<StateAssignment> state_block(const char* what) {
    expect("{", (std::string("to open the ") + what).c_str());
    std::vector<StateAssignment> out;
    while (!at_end() && !check("}")) {
      StateAssignment s;
      const Token& n = peek();
      if (!n.is_ident())
        fail(n, std::string("expected a state name in ") + what + ", found " + describe(n));
      next();
      s.name = n.text;
      s.loc = n.loc;
      if (check("(") && n.text.rfind("Set", 0) == 0) {
        out.push_back(d3d10_call(n));
        continue;
      }
      if (accept("[")) {
        s.index = expression(false);
        expect("]", "after the state index");
      }
      expect("=", ("after state '" + s.name + "'").c_str());
      s.value_loc = peek().loc;
      s.value = expression(false);
      // PixelShader = 0; is fxc's spelling of NULL, and <VS> a reference like (VS).
      if (iequals(s.name, "VertexShader") || iequals(s.name, "PixelShader")) {
        if (s.value->kind == Expr::Kind::Int && s.value->text == "0")
          s.value->kind = Expr::Kind::Null;
        if (s.value->kind == Expr::Kind::TextureRef) s.value = std::move(s.value->children[0]);
      }
      // Sampler[0] = <DiffuseSampler>; (MAME's effects) names the sampler as (DiffuseSampler).
      if (iequals(s.name, "Sampler") && s.value->kind == Expr::Kind::TextureRef)
        s.value = std::move(s.value->children[0]);
      expect(";", ("after the value of state '" + s.name + "'").c_str());
      out.push_back(std::move(s));
    }
    expect("}", (std::string("to close the ") + what).c_str());
    return out;
  }

  // D3D10 spellings: SetVertexShader(CompileShader(vs_4_0, VS())); SetPixelShader(NULL);
  StateAssignment d3d10_call(const Token& n) {
    StateAssignment s;
    s.loc = n.loc;
    expect("(", "after the state call");
    s.value_loc = peek().loc;
    if (n.text == "SetVertexShader" || n.text == "SetPixelShader" ||
        n.text == "SetGeometryShader") {
      s.name = n.text.substr(3);
      if (is_keyword(peek(), "NULL")) {
        next();
        s.value = std::make_unique<Expr>();
        s.value->kind = Expr::Kind::Null;
        s.value->loc = s.value_loc;
      } else if (check("CompileShader")) {
        auto e = std::make_unique<Expr>();
        e->kind = Expr::Kind::Compile;
        e->loc = next().loc;
        expect("(", "after CompileShader");
        e->text = expect_ident("a shader profile").text;
        expect(",", "after the profile");
        e->name_loc = peek().loc;
        e->name = expect_ident("a function name").text;
        call_args(*e);
        expect(")", "to close CompileShader");
        s.value = std::move(e);
      } else {
        s.value = expression(false);
        // SetGeometryShader(0) is NULL, as in a pass state.
        if (s.value->kind == Expr::Kind::Int && s.value->text == "0") s.value->kind = Expr::Kind::Null;
      }
    } else {
      // SetBlendState(b, factor, mask) / SetDepthStencilState(d, ref) / SetRasterizerState(r):
      // a Call whose arguments lower_state_objects expands into D3D9 pass states.
      s.name = n.text;
      s.value = make(Expr::Kind::Call, n, n.text);
      while (!at_end() && !check(")")) {
        s.value->children.push_back(expression(false));
        if (!accept(",")) break;
      }
    }
    expect(")", "to close the state call");
    expect(";", "after the state call");
    return s;
  }

  void call_args(Expr& e) {
    expect("(", "to open the argument list");
    while (!at_end() && !check(")")) {
      e.children.push_back(expression(false));
      if (!accept(",")) break;
    }
    expect(")", "to close the argument list");
  }

  // ---- expressions ----
  std::unique_ptr<Expr> make(Expr::Kind k, const Token& t, std::string text) {
    auto e = std::make_unique<Expr>();
    e->kind = k;
    e->loc = t.loc;
    e->text = std::move(text);
    return e;
  }

  std::unique_ptr<Expr> expression(bool no_gt) {
    auto c = binary(0, no_gt);
    if (check("?")) {
      const Token& q = next();
      auto e = make(Expr::Kind::Ternary, q, "?");
      e->children.push_back(std::move(c));
      e->children.push_back(expression(no_gt));
      expect(":", "in the conditional expression");
      e->children.push_back(expression(no_gt));
      return e;
    }
    return c;
  }

  std::unique_ptr<Expr> binary(int level, bool no_gt) {
    const auto& kLevels = binary_operator_levels();
    if (level == int(kLevels.size())) return unary(no_gt);
    auto lhs = binary(level + 1, no_gt);
    for (;;) {
      const Token& t = peek();
      if (t.kind != TokenKind::Punct) return lhs;
      const auto& ops = kLevels[size_t(level)];
      if (std::find(ops.begin(), ops.end(), t.text) == ops.end()) return lhs;
      if (no_gt && (t.text == ">" || t.text == ">=" || t.text == ">>")) return lhs;
      next();
      auto e = make(Expr::Kind::Binary, t, t.text);
      e->children.push_back(std::move(lhs));
      e->children.push_back(binary(level + 1, no_gt));
      lhs = std::move(e);
    }
  }

  std::unique_ptr<Expr> unary(bool no_gt) {
    const Token& t = peek();
    if (t.kind == TokenKind::Punct &&
        (t.text == "-" || t.text == "+" || t.text == "!" || t.text == "~")) {
      next();
      auto e = make(Expr::Kind::Unary, t, t.text);
      e->children.push_back(unary(no_gt));
      return e;
    }
    // C-style cast: (float)x, (float4)0
    // C-style cast: (float)x, (float4)0. Not (Texture) alone, which names a parameter.
    if (t.is("(") && peek(1).is_ident() && peek(2).is(")") && is_numeric_type(peek(1).text) &&
        starts_operand(peek(3))) {
      next();
      const Token& ty = next();
      next();
      auto e = make(Expr::Kind::Call, ty, ty.text);
      e->name = "cast";
      e->children.push_back(unary(no_gt));
      return e;
    }
    return postfix(primary());
  }

  static bool is_numeric_type(const std::string& name) {
    auto b = builtin_type(name);
    return b && b->is_numeric();
  }
  static bool starts_operand(const Token& t) {
    if (t.kind == TokenKind::Identifier || t.kind == TokenKind::IntLiteral ||
        t.kind == TokenKind::FloatLiteral)
      return true;
    return t.is("(") || t.is("-") || t.is("+") || t.is("!") || t.is("~") || t.is("{");
  }

  std::unique_ptr<Expr> postfix(std::unique_ptr<Expr> e) {
    for (;;) {
      if (check("[")) {
        const Token& b = next();
        auto ix = make(Expr::Kind::Index, b, "[]");
        ix->children.push_back(std::move(e));
        ix->children.push_back(expression(false));
        expect("]", "after the index");
        e = std::move(ix);
      } else if (check(".")) {
        const Token& d = next();
        auto m = make(Expr::Kind::Member, d, expect_ident("a member name").text);
        m->children.push_back(std::move(e));
        e = std::move(m);
      } else {
        return e;
      }
    }
  }

  std::unique_ptr<Expr> primary() {
    const Token& t = peek();
    switch (t.kind) {
      case TokenKind::IntLiteral:
        next();
        return make(Expr::Kind::Int, t, t.text);
      case TokenKind::FloatLiteral:
        next();
        return make(Expr::Kind::Float, t, t.text);
      case TokenKind::StringLiteral: {
        std::string s;
        const Token& first = t;
        while (peek().kind == TokenKind::StringLiteral) s += unquote(next().text);
        return make(Expr::Kind::String, first, s);
      }
      default:
        break;
    }
    if (t.is("(")) {
      next();
      auto e = expression(false);
      // The comma operator, as C evaluates it: float4x4 m = (0.5, 0.0, ...); is its last value
      // (fxc reads the old SDK samples' parenthesized matrices so).
      while (accept(",")) e = expression(false);
      expect(")", "to close the parenthesis");
      return e;
    }
    if (t.is("{")) {
      next();
      auto e = make(Expr::Kind::InitList, t, "{}");
      while (!at_end() && !check("}")) {
        e->children.push_back(expression(false));
        if (!accept(",")) break;
      }
      expect("}", "to close the initializer list");
      return e;
    }
    if (t.is("<")) {
      next();
      auto e = make(Expr::Kind::TextureRef, t, "<>");
      const Token& n = expect_ident("a texture name");
      // <tex> or an element <textures[1]> (the index may not use '>').
      e->children.push_back(postfix(make(Expr::Kind::Name, n, n.text)));
      expect(">", "after the texture name");
      return e;
    }
    if (t.is_ident()) {
      if (iequals(t.text, "compile")) {
        next();
        auto e =
            make(Expr::Kind::Compile, t, expect_ident("a shader profile after 'compile'").text);
        e->name_loc = peek().loc;
        e->name = expect_ident("a function name after the profile").text;
        if (!check("("))
          fail(peek(),
               "expected '(' after the function name in 'compile', found " + describe(peek()));
        call_args(*e);
        return e;
      }
      if (iequals(t.text, "NULL")) {
        next();
        return make(Expr::Kind::Null, t, "NULL");
      }
      if (iequals(t.text, "decl") && peek(1).is("{")) {
        // D3D8's vertex declaration before the assembly (decl { stream 0; float v0[3]; } asm
        // {...}): D3DX9 keeps D3D8's fixed register meanings (v0 position, v3 normal, v7..v14
        // texture coordinates), which assembly without dcl_ reads anyway.
        next();
        skip_group();
        if (!(peek().is("asm") && peek(1).is("{")))
          fail(peek(), "expected 'asm { ... }' after the vertex declaration, found " +
                           describe(peek()));
        return primary();
      }
      if (t.text == "asm" && peek(1).is("{")) {
        // D3D9 assembly: kept as tokens for lower_asm_shaders (asm_shader.h).
        next();
        auto e = make(Expr::Kind::Asm, t, "asm");
        size_t open = pos_;
        skip_group();
        e->tokens = {uint32_t(open + 1), uint32_t(pos_ - 1)};
        return e;
      }
      if (t.text == "true" || t.text == "false") {
        next();
        return make(Expr::Kind::Bool, t, t.text);
      }
      if (iequals(t.text, "sampler_state")) {
        next();
        auto e = make(Expr::Kind::SamplerState, t, "sampler_state");
        e->states = state_block("sampler_state");
        return e;
      }
      next();
      if (check("(")) {
        auto e = make(Expr::Kind::Call, t, t.text);
        call_args(*e);
        return e;
      }
      return make(Expr::Kind::Name, t, t.text);
    }
    fail(t, "expected a value, found " + describe(t));
  }

  static std::string unquote(const std::string& s) {
    std::string out;
    for (size_t i = 1; i + 1 < s.size(); ++i) {
      if (s[i] == '\\' && i + 2 < s.size()) {
        char c = s[++i];
        out += c == 'n' ? '\n' : c == 't' ? '\t' : c;
      } else {
        out += s[i];
      }
    }
    return out;
  }

  Effect& fx_;
  const std::vector<Token>& t_;
  Diagnostics& diags_;
  ParseOptions opt_;
  size_t pos_ = 0;
  std::set<std::string> types_;
  std::map<std::string, Type> aliases_;  // typedefs of built-in types
};

}  // namespace

std::unique_ptr<Effect> parse(std::vector<Token> tokens, Diagnostics& diags,
                              const ParseOptions& options) {
  auto fx = std::make_unique<Effect>();
  fx->tokens = std::move(tokens);
  if (fx->tokens.empty() || fx->tokens.back().kind != TokenKind::End) {
    Token end;
    end.kind = TokenKind::End;
    if (!fx->tokens.empty()) end.loc = fx->tokens.back().loc;
    fx->tokens.push_back(end);
  }
  // matrix, vector and asm are keywords in any case in D3D9 HLSL (XNA-era files write Matrix);
  // glslang and the rest of fx9 take them in lower case. No name can be spelled so.
  for (Token& t : fx->tokens)
    if (t.is_ident() && t.text.size() <= 6 &&
        !std::islower(static_cast<unsigned char>(t.text[0])) &&
        (iequals(t.text, "matrix") || iequals(t.text, "vector") || iequals(t.text, "asm")))
      for (char& c : t.text) c = char(std::tolower(static_cast<unsigned char>(c)));
  Parser(*fx, diags, options).run();
  lower_d3d10_objects(*fx);
  lower_state_objects(*fx, diags);
  lower_asm_shaders(*fx, diags);
  return fx;
}

}  // namespace fx
