// The D3D9 shader instruction model (vs_1_1..vs_3_0, ps_1_1..ps_3_0) that fx9's two readers
// produce and its HLSL writer consumes:
//
//   assembly text (asm { } blocks, .vsh/.psh)  --text_parser.h-->  Program  --hlsl_writer.h-->  HLSL
//   D3D9 bytecode tokens (bytecode/shader_bytecode.h) ----------->  Program  --to_text()------>  fxc's disassembly
//
// A Program is what the shader says, in D3D9's own vocabulary: instructions by their base
// mnemonic (`ifc` for `if_gt`, with the comparison apart), register files by their assembly
// names (r v c a aL b i p s t oPos oD oT oC oDepth oFog oPts o vPos vFace l), swizzles and write
// masks as xyzw letters, source and result modifiers as fields. Both readers fill it the same way
// (a test decodes bytecode and compares the model with its assembly text's, field by field), and
// the checks of what each profile allows (instructions, registers, modifiers: the tables in
// model.cpp) run on the model, so they hold whichever reader made it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fx/ast.h"
#include "fx/diagnostics.h"
#include "fx/validate.h"

namespace fx::shader_asm {

// Shader model versions as major * 10 + minor; 2_x, 2_a, 2_b and 2_sw count as 21.
constexpr int kNo = 99;

enum class OpKind { Arith, Texture, Flow, Decl, Phase };

// One instruction of the profile table: its operands and the versions that have it.
struct OpInfo {
  const char* name;
  bool dst;  // the first operand is written
  int min_srcs, max_srcs;
  int vs_min, vs_max;  // kNo: not in vertex shaders
  int ps_min, ps_max;
  OpKind kind;
};

// The instruction named `name` (a base mnemonic: mov, ifc, setp, dcl, ...), or null.
const OpInfo* find_op(const std::string& name);

// m4x4, m4x3, m3x4, m3x3, m3x2: how many rows (constant registers, instruction slots) the
// matrix spans; 0 for any other instruction.
int matrix_rows(const std::string& op);

struct Operand {
  std::string type;  // register file: r v c a aL b i p s t oPos oD oT oC oDepth oFog oPts o vPos vFace l
  int index = 0;
  bool has_index = true;
  // c[a0.x + 4] / c4[a0.x] / v[aL]: index is the offset added to the address register.
  bool relative = false;
  std::string rel_type;  // a or aL
  char rel_comp = 'x';
  std::string swizzle;  // source swizzle or destination mask, xyzw letters; empty: none
  std::string mod;      // bias bx2 x2 comp dz db dw da abs, or two joined by '+' (with abs)
  bool negate = false;
  bool negate_not = false;  // the negation was spelled '!' (booleans and predicates)
  bool is_number = false;   // def values
  std::string number;       // as written: -0.5, 1.0f, 3, true
  SourceLoc loc;
};

struct Instruction {
  std::string op;  // base name: mov, setp, ifc, breakc, dcl, texldp, ...
  const OpInfo* info = nullptr;
  std::string comp;  // gt lt ge le eq ne (setp, ifc, breakc)
  bool sat = false, pp = false, centroid = false;
  int shift = 0;  // _x2 = 1, _x4 = 2, _x8 = 3, _d2 = -1, _d4 = -2, _d8 = -3
  bool coissue = false;
  bool predicated = false, pred_not = false;
  std::string pred_swizzle;
  Operand predicate;  // the predicate register as written (p0)
  std::string usage;  // dcl_texcoord3 -> texcoord, dcl_2d -> 2d
  int usage_index = 0;
  std::vector<Operand> ops;  // the destination (when there is one) first
  SourceLoc loc;
  size_t offset = 0;  // from bytecode: the instruction token's byte offset
};

struct Version {
  Stage stage = Stage::Vertex;
  int v = 0;              // 11 .. 30
  std::string profile;    // what compile expressions name
  std::string spelling;   // as written
  bool software = false;  // vs_2_sw / vs_3_sw / ps_*_sw: the reference device's limits
};

struct Program {
  Version version;
  std::vector<Instruction> code;
};

inline bool is_pixel(const Version& v) { return v.stage == Stage::Pixel; }

// "vs_2_x", "ps.1.4", "VS_3_0" -> the version; nullopt when it is none of D3D9's.
std::optional<Version> parse_version(std::string text);

// How many registers of file `type` the profile has; 0: not available.
int register_count(const Version& ver, const std::string& type);

// Whether source modifier `mod` (one of Operand::mod's spellings, without abs) is available.
bool modifier_allowed(const Version& ver, const std::string& mod);

// Profile checks of one instruction, with located errors; `spelled` is the mnemonic as written
// (for the messages). check_opcode: the instruction and its result modifiers exist in the
// profile; check_operands: operand counts, registers and their ranges, source modifiers.
bool check_opcode(const Version& ver, const Instruction& in, const std::string& spelled,
                  SourceLoc at, Diagnostics& diags);
bool check_operands(const Version& ver, const Instruction& in, Diagnostics& diags);
// Both, over a whole program (what a reader that has no syntax errors of its own runs).
bool check_program(const Program& p, Diagnostics& diags);

// The mnemonic as fxc's disassembler writes it: "setp_gt", "dcl_texcoord1", "mov_x2_sat".
std::string mnemonic(const Instruction& in);
// One instruction as fxc's disassembler writes it ("(!p0) add r2, r2, r3"), and the program:
// the version line, then an instruction a line, each indented by four spaces.
std::string instruction_text(const Instruction& in);
std::string to_text(const Program& p);

// Every field of the model but source locations and spellings (a source swizzle padded to four
// components, numbers by value), one instruction a line: for tests comparing what two readers
// made.
std::string dump(const Program& p);

}  // namespace fx::shader_asm
