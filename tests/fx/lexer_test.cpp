#include <gtest/gtest.h>

#include "fx/token.h"

namespace {

std::vector<fx::Token> lex(const std::string& text, fx::Diagnostics& d) {
  static fx::SourceManager sm;
  uint32_t id = sm.add("t.fx", text);
  return fx::lex(sm.file(id), id, d);
}

TEST(Lexer, NumbersIdentifiersAndPunctuation) {
  fx::Diagnostics d;
  auto t = lex("float4 x = .5f + 1e-3 * 0x1F >>= 3u;", d);
  ASSERT_FALSE(d.has_errors());
  ASSERT_EQ(t.size(), 12u);
  EXPECT_EQ(t[0].kind, fx::TokenKind::Identifier);
  EXPECT_EQ(t[3].kind, fx::TokenKind::FloatLiteral);
  EXPECT_EQ(t[3].text, ".5f");
  EXPECT_EQ(t[5].text, "1e-3");
  EXPECT_EQ(t[5].kind, fx::TokenKind::FloatLiteral);
  EXPECT_EQ(t[7].text, "0x1F");
  EXPECT_EQ(t[7].kind, fx::TokenKind::IntLiteral);
  EXPECT_EQ(t[8].text, ">>=");
  EXPECT_EQ(t[9].text, "3u");
  EXPECT_EQ(t[11].kind, fx::TokenKind::End);
}

TEST(Lexer, LocationsAreOneBasedLineAndColumn) {
  fx::Diagnostics d;
  auto t = lex("a\n  /* c\n */ b // x\n\tc", d);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[1].text, "b");
  EXPECT_EQ(t[1].loc.line, 3u);
  EXPECT_EQ(t[1].loc.col, 5u);
  EXPECT_TRUE(t[1].line_start);
  EXPECT_EQ(t[2].loc.line, 4u);
  EXPECT_EQ(t[2].loc.col, 2u);
}

TEST(Lexer, StringsKeepQuotesAndEscapes) {
  fx::Diagnostics d;
  auto t = lex(R"(string s = "a \"b\"";)", d);
  ASSERT_FALSE(d.has_errors());
  EXPECT_EQ(t[3].kind, fx::TokenKind::StringLiteral);
  EXPECT_EQ(t[3].text, R"("a \"b\"")");
}

TEST(Lexer, MalformedInputIsReportedAndLexingFinishes) {
  fx::Diagnostics d;
  auto t = lex("a \"open\nb $ /* never closed", d);
  EXPECT_EQ(d.error_count(), 3u);
  EXPECT_EQ(t.back().kind, fx::TokenKind::End);
  EXPECT_NE(d.list()[0].message.find("unterminated string"), std::string::npos);
  EXPECT_NE(d.list()[1].message.find("unexpected character '$'"), std::string::npos);
  EXPECT_NE(d.list()[2].message.find("unterminated /*"), std::string::npos);
}

TEST(Lexer, IequalsIgnoresAsciiCase) {
  EXPECT_TRUE(fx::iequals("CullMode", "CULLMODE"));
  EXPECT_FALSE(fx::iequals("CullMode", "CullMod"));
}

}  // namespace

namespace {

TEST(Lexer, ShiftJisTrailBackslashInAStringIsNoEscape) {
  // "\x95\x5c" is one Shift-JIS character whose second byte is '\': the quote after it closes
  // the string (MikuMikuDance effects have Japanese UI names).
  fx::Diagnostics d;
  auto t = lex("string UIName = \"\x95\x5c\"; float x;", d);
  ASSERT_FALSE(d.has_errors()) << d.format(nullptr, false);
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t[3].kind, fx::TokenKind::StringLiteral);
  EXPECT_EQ(t[3].text, "\"\x95\x5c\"");
  // An ASCII escape still escapes.
  auto e = lex("string s = \"a\\\"b\";", d);
  ASSERT_FALSE(d.has_errors());
  EXPECT_EQ(e[3].text, "\"a\\\"b\"");
}

TEST(Lexer, EncodingsAreDecodedBeforeLexing) {
  EXPECT_EQ(fx::decode_source_text("\xEF\xBB\xBF" "float x;"), "float x;");
  EXPECT_EQ(fx::decode_source_text(std::string("\xFF\xFE" "f\0;\0", 6)), "f;");
  EXPECT_EQ(fx::decode_source_text(std::string("\xFE\xFF\0f\0;", 6)), "f;");
  EXPECT_EQ(fx::decode_source_text(std::string("f\0l\0o\0a\0t\0", 10)), "float");  // no BOM
  EXPECT_EQ(fx::decode_source_text("a\rb\r\nc"), "a\nb\r\nc");                     // classic Mac CR
  // U+00E9 and U+1F600 (a surrogate pair) become UTF-8.
  EXPECT_EQ(fx::decode_source_text(std::string("\xFF\xFE\xE9\0\x3D\xD8\x00\xDE", 8)),
            "\xC3\xA9\xF0\x9F\x98\x80");
}

}  // namespace
