// Tokens of the effect language (HLSL's lexical grammar plus effect keywords, which are plain
// identifiers here and recognised by the parser).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fx/diagnostics.h"

namespace fx {

enum class TokenKind {
  Identifier,
  IntLiteral,     // 12, 0x1F, 3u
  FloatLiteral,   // 1.0, .5f, 2e3, 1.0h
  StringLiteral,  // "text" (spelling keeps the quotes)
  Punct,          // operators and punctuation, spelling says which
  Hash,           // '#' at the start of a line (directives; consumed by the preprocessor)
  Pragma,         // a whole '#pragma ...' line, passed through to HLSL (spelling is the full line)
  Invalid,        // a lexical error held back (lex with defer_errors): the spelling is the message
  End,
};

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;
  SourceLoc loc;              // where the user wrote it (a macro's tokens: the invocation)
  bool line_start = false;    // first token on its source line
  bool space_before = false;  // whitespace precedes it (keeps "a -b" apart from "a-b")

  bool is(std::string_view s) const {
    return (kind == TokenKind::Punct || kind == TokenKind::Identifier) && text == s;
  }
  bool is_ident() const { return kind == TokenKind::Identifier; }
};

// Splits one file into tokens. Comments vanish; malformed input (an unterminated string or
// comment, a stray character) is reported and skipped, so lexing always finishes. With
// `defer_errors`, a stray character or an unterminated string becomes an Invalid token instead,
// so the preprocessor reports it only outside skipped #if blocks (which may hold any text, as
// in C: "#if 0 / it's a note / #endif").
std::vector<Token> lex(const SourceFile& file, uint32_t file_id, Diagnostics& diags,
                       bool defer_errors = false);

// C's binary operators from the loosest to the tightest binding, one level per entry; shared
// by the #if evaluator and the effect expression parser.
const std::vector<std::vector<std::string>>& binary_operator_levels();

// A decimal (or, with base 0, C-prefixed) unsigned number no larger than `max`, the whole of
// `text`; nullopt otherwise. Never throws (std::stoul would on user input like "9999999999999").
std::optional<uint32_t> parse_bounded_uint(std::string_view text, uint32_t max, int base = 10);

// Case-insensitive ASCII comparison, as effect state and enum names are matched.
bool iequals(std::string_view a, std::string_view b);

// The version a stand-alone D3D9 assembly text starts with (vs_1_1, ps.1.4, ...; comments
// skipped), or "" when it starts with something else (HLSL, an effect).
std::string assembly_version(std::string_view text);

}  // namespace fx
