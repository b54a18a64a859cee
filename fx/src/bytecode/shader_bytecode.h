// D3D9 shader bytecode (the token stream of d3d9types.h: a version token, instruction tokens
// with D3DSIO_* opcodes, D3DSPR_* register parameter tokens, comments, the end token), as fxc
// writes it for vs_1_1..vs_3_0 and ps_1_1..ps_3_0, with the CTAB comment that names the
// constant registers. Decoded straight into fx9's assembly instruction model (asm/model.h), the
// one the assembly text reader makes, so bytecode and its assembly become the same generated
// HLSL (asm/hlsl_writer.h); `to_assembly` prints the model as fxc's disassembler writes it.
//
// Every read is bounds-checked against the buffer; counts from the data are checked against
// what is left before anything is sized by them. Errors name the byte offset.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asm/model.h"

namespace fx::bytecode {

// D3DSHADER_PARAM_REGISTER_TYPE values.
enum RegType : uint32_t {
  kTemp = 0,
  kInput = 1,
  kConst = 2,
  kAddrOrTexture = 3,  // a0 in vertex shaders, t# in pixel shaders
  kRastOut = 4,        // oPos, oFog, oPts
  kAttrOut = 5,        // oD#
  kOutput = 6,         // oT# (vs_1_1..vs_2_x), o# (vs_3_0)
  kConstInt = 7,
  kColorOut = 8,
  kDepthOut = 9,
  kSampler = 10,
  kConst2 = 11,
  kConst3 = 12,
  kConst4 = 13,
  kConstBool = 14,
  kLoop = 15,
  kTempFloat16 = 16,
  kMiscType = 17,  // vPos, vFace
  kLabel = 18,
  kPredicate = 19,
};

// D3DSHADER_INSTRUCTION_OPCODE_TYPE values the decoder names specially.
enum Opcode : uint32_t {
  kNop = 0,
  kDcl = 31,
  kDefB = 47,
  kDefI = 48,
  kTexCoord = 64,
  kTex = 66,
  kDef = 81,
  kPhase = 0xfffd,
  kComment = 0xfffe,
  kEnd = 0xffff,
};

// A D3DXSHADER_TYPEINFO: class (D3DXPARAMETER_CLASS), type (D3DXPARAMETER_TYPE).
struct TypeInfo {
  uint32_t klass = 0, type = 0, rows = 0, columns = 0, elements = 0;
  struct Member;
  std::vector<Member> members;
};
struct TypeInfo::Member {
  std::string name;
  TypeInfo type;
};

struct Constant {
  std::string name;
  uint32_t register_set = 0;  // D3DXREGISTER_SET: 0 bool, 1 int4, 2 float4, 3 sampler
  uint32_t register_index = 0, register_count = 0;
  TypeInfo type;
  std::vector<uint32_t> default_value;  // register_count * 4 words, when the table has one
};

struct ConstantTable {
  std::string creator, target;
  uint32_t version = 0, flags = 0;
  std::vector<Constant> constants;
};

struct Shader {
  uint32_t version_token = 0;
  bool pixel = false;
  uint32_t major = 0, minor = 0;  // minor 1 for 2_x, 0xff for *_sw
  // The instructions (without comments and the end token) in fx9's assembly model: each with
  // its byte offset, profile checks not yet run (translate_asm_program runs them).
  shader_asm::Program program;
  std::optional<ConstantTable> constants;
  // The preshader (a PRES comment: FXLVM code computing constant registers from parameters on
  // the CPU), its words after the FOURCC, and where they start.
  std::vector<uint32_t> preshader;
  size_t preshader_offset = 0;
  size_t size_bytes = 0;  // through the end token
};

struct Error {
  size_t offset = 0;
  std::string message;
  std::string format() const;  // "byte N (0xN): message"
};

// Decodes the shader at data[0, size). `base` is added to reported offsets (the shader's place
// in a container). Stops at the end token; bytes after it are not read.
std::optional<Shader> decode(const uint8_t* data, size_t size, Error& error, size_t base = 0);

// The profile checks the assembly path runs (shader_asm::check_program), on a decoded shader:
// the first failure as an error at its instruction's byte offset, which the assembly text made
// from the shader could not say ("byte 8 (0x8): cmp: instruction 'cmp' is not available in
// vs_1_1").
bool check_profile(const Shader& shader, Error& error);

// Reads a CTAB block (the bytes after the 'CTAB' FOURCC); offsets in errors from `base`.
std::optional<ConstantTable> decode_constant_table(const uint8_t* data, size_t size, Error& error,
                                                   size_t base = 0);

// "vs_2_0", "ps_1_4", "ps_2_x", "vs_3_sw".
std::string version_name(const Shader& s);
// The profile fx9's compile expressions take for it: ps_2_x -> ps_2_a, *_sw -> ..._0 etc.
std::string profile_name(const Shader& s);

// The shader as fxc's disassembler writes it: the constant table as comments (with
// `comments`), the version line, one instruction a line (shader_asm::to_text). fx9's assembly
// path reads it back into the same model.
std::string to_assembly(const Shader& s, bool comments = true);

// The HLSL spelling of a constant-table type: float4, float4x4, row_major float3x4, sampler2D,
// bool, int2, struct { float a; float4 b; }.
std::string hlsl_type(const TypeInfo& t);

// The "// Parameters:" and "// Registers:" comment block fxc prints before the code.
std::string format_constant_table(const ConstantTable& t);

}  // namespace fx::bytecode
