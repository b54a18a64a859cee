// The assembly text reader: the tokens of an `asm { ... }` block (or a .vsh/.psh file) into the
// instruction model, with errors located at the offending instruction or operand. Both version
// spellings (ps_1_4, ps.1.4), any case, rgba swizzles, `;` comments, co-issue, predication,
// relative addressing (c[a0.x + n], c[aL]). After an error the reader goes on at the next line,
// so one block reports each of its mistakes.
#pragma once

#include <vector>

#include "fx/ast.h"
#include "fx/diagnostics.h"
#include "model.h"

namespace fx::shader_asm {

// Reads tokens[range] into `out`; false when there was an error (reported to diags).
bool parse_text(const std::vector<Token>& tokens, TokenRange range, SourceLoc block_loc,
                Diagnostics& diags, Program& out);

}  // namespace fx::shader_asm
