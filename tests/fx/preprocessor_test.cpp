#include <gtest/gtest.h>

#include <map>

#include "fx/preprocessor.h"

namespace {

struct Result {
  std::string text;
  std::vector<fx::Token> tokens;
  fx::Diagnostics diags;
  fx::SourceManager sources;
};

// Preprocesses `main` with an in-memory file system.
std::unique_ptr<Result> pp(const std::string& main, std::map<std::string, std::string> files = {},
                           std::vector<std::pair<std::string, std::string>> defines = {}) {
  auto r = std::make_unique<Result>();
  fx::PreprocessOptions o;
  o.defines = std::move(defines);
  o.include_dirs = {"/inc"};
  o.read_file = [files](const std::string& path) -> std::optional<std::string> {
    auto it = files.find(path);
    if (it == files.end()) return std::nullopt;
    return it->second;
  };
  uint32_t id = r->sources.add("/src/main.fx", main);
  r->tokens = fx::preprocess(r->sources, id, o, r->diags);
  for (const fx::Token& t : r->tokens) {
    if (t.kind == fx::TokenKind::End) break;
    if (!r->text.empty()) r->text += ' ';
    r->text += t.text;
  }
  return r;
}

TEST(Preprocessor, ObjectAndFunctionMacros) {
  auto r = pp("#define N 4\n#define SQ(x) ((x) * (x))\nfloat a[N] = SQ(N + 1);");
  EXPECT_FALSE(r->diags.has_errors()) << r->diags.format(&r->sources);
  EXPECT_EQ(r->text, "float a [ 4 ] = ( ( 4 + 1 ) * ( 4 + 1 ) ) ;");
}

TEST(Preprocessor, StringifyPasteAndSelfReference) {
  auto r = pp(
      "#define S(x) #x\n#define CAT(a, b) a##b\n#define loop loop + 1\nS(a b) CAT(tex, 2D) loop");
  EXPECT_FALSE(r->diags.has_errors());
  EXPECT_EQ(r->text, "\"a b\" tex2D loop + 1");
}

TEST(Preprocessor, ConditionalsWithDefinedAndArithmetic) {
  auto r =
      pp("#define A 2\n#if defined(A) && A * 3 == 6\nyes\n#elif 1\nno1\n#else\nno2\n#endif\n"
         "#ifdef B\nno3\n#endif\n#ifndef B\nyes2\n#endif\n#if UNDEFINED_NAME\nno4\n#endif");
  EXPECT_FALSE(r->diags.has_errors());
  EXPECT_EQ(r->text, "yes yes2");
}

TEST(Preprocessor, SkippedGroupsMayHoldAnyText) {
  // As in C: a skipped group is not HLSL (notes with apostrophes, half a string, a missing
  // include); the same text in an active group is an error where it stands.
  auto r = pp("#if 0\nit's a note: don't \"parse\n#include \"missing.fxh\"\n#endif\nkept\n"
              "#error don't build with this\n");
  EXPECT_EQ(r->text, "kept");
  ASSERT_EQ(r->diags.list().size(), 1u) << r->diags.format(&r->sources);
  EXPECT_EQ(r->diags.list()[0].message.rfind("#error don", 0), 0u) << r->diags.list()[0].message;
  auto active = pp("#if 1\nit's\n#endif\n");
  ASSERT_EQ(active->diags.list().size(), 1u);
  EXPECT_EQ(active->diags.list()[0].message, "unexpected character '''");
  EXPECT_EQ(active->diags.list()[0].loc.line, 2u);
  EXPECT_EQ(active->diags.list()[0].loc.col, 3u);
}

TEST(Preprocessor, CommandLineDefines) {
  auto r = pp("#if QUALITY > 1\nhigh\n#else\nlow\n#endif PROFILE", {},
              {{"QUALITY", "2"}, {"PROFILE", "ps_3_0"}});
  EXPECT_EQ(r->text, "high");
  auto r2 = pp("PROFILE", {}, {{"PROFILE", "ps_3_0"}});
  EXPECT_EQ(r2->text, "ps_3_0");
}

TEST(Preprocessor, IncludesResolveRelativeThenIncludeDirsAndKeepLocations) {
  auto r = pp("#include \"a.fxh\"\n#include <b.fxh>\nmain_token",
              {{"/src/a.fxh", "\n\na_token"}, {"/inc/b.fxh", "b_token"}});
  ASSERT_FALSE(r->diags.has_errors()) << r->diags.format(&r->sources);
  ASSERT_EQ(r->text, "a_token b_token main_token");
  const fx::Token& a = r->tokens[0];
  EXPECT_EQ(r->sources.file(a.loc.file).path, "/src/a.fxh");
  EXPECT_EQ(a.loc.line, 3u);
  const fx::Token& m = r->tokens[2];
  EXPECT_EQ(r->sources.file(m.loc.file).path, "/src/main.fx");
  EXPECT_EQ(m.loc.line, 3u);
}

TEST(Preprocessor, MacroTokensCarryTheUseLocation) {
  auto r = pp("#define BAD undefined_thing\n\n  x = BAD;");
  const fx::Token& t = r->tokens[2];
  EXPECT_EQ(t.text, "undefined_thing");
  EXPECT_EQ(t.loc.line, 3u);
  EXPECT_EQ(t.loc.col, 7u);
}

TEST(Preprocessor, PragmaOnceAndPassThroughPragmas) {
  auto r = pp("#include \"o.fxh\"\n#include \"o.fxh\"\n#pragma pack_matrix(row_major)\n",
              {{"/src/o.fxh", "#pragma once\nonce"}});
  EXPECT_FALSE(r->diags.has_errors());
  EXPECT_EQ(r->text, "once #pragma pack_matrix(row_major)");
  EXPECT_EQ(r->tokens[1].kind, fx::TokenKind::Pragma);
}

struct BadCase {
  const char* source;
  const char* message;
  uint32_t line;
};

class PreprocessorErrors : public ::testing::TestWithParam<BadCase> {};

TEST_P(PreprocessorErrors, AreLocated) {
  auto r = pp(GetParam().source, {{"/src/self.fxh", "#include \"self.fxh\"\n"}});
  ASSERT_TRUE(r->diags.has_errors());
  const fx::Diagnostic& d = r->diags.list()[0];
  EXPECT_NE(d.message.find(GetParam().message), std::string::npos) << d.message;
  EXPECT_EQ(d.loc.line, GetParam().line);
}

INSTANTIATE_TEST_SUITE_P(
    All, PreprocessorErrors,
    ::testing::Values(BadCase{"a\n#if 1\nb", "unterminated conditional", 2},
                      BadCase{"#endif", "#endif without #if", 1},
                      BadCase{"#if 1\n#else\n#else\n#endif", "#else after #else", 3},
                      BadCase{"\n#error stop here", "#error stop here", 2},
                      BadCase{"#include \"missing.fxh\"", "cannot open include file 'missing.fxh'",
                              1},
                      BadCase{"#include \"self.fxh\"", "recursive #include", 1},
                      BadCase{"#if 1 / 0\n#endif", "division by zero", 1},
                      BadCase{"#define F(a, b) a\nF(1)", "takes 2 arguments, 1 given", 2},
                      BadCase{"#frobnicate", "unknown preprocessor directive", 1},
                      BadCase{"#if (1\n#endif", "expected ')'", 1}));

}  // namespace
