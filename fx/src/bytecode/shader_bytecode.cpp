#include "shader_bytecode.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace fx::bytecode {

namespace {

// What each opcode is: its mnemonic, whether its first parameter is written, and how many
// source parameters it takes in shader model 1 (whose instruction tokens carry no length).
struct OpInfo {
  uint32_t opcode;
  const char* name;
  bool dst;
  int sm1_srcs;
};

// clang-format off
constexpr OpInfo kOps[] = {
    {0, "nop", false, 0},      {1, "mov", true, 1},        {2, "add", true, 2},
    {3, "sub", true, 2},       {4, "mad", true, 3},        {5, "mul", true, 2},
    {6, "rcp", true, 1},       {7, "rsq", true, 1},        {8, "dp3", true, 2},
    {9, "dp4", true, 2},       {10, "min", true, 2},       {11, "max", true, 2},
    {12, "slt", true, 2},      {13, "sge", true, 2},       {14, "exp", true, 1},
    {15, "log", true, 1},      {16, "lit", true, 1},       {17, "dst", true, 2},
    {18, "lrp", true, 3},      {19, "frc", true, 1},       {20, "m4x4", true, 2},
    {21, "m4x3", true, 2},     {22, "m3x4", true, 2},      {23, "m3x3", true, 2},
    {24, "m3x2", true, 2},     {25, "call", false, 1},     {26, "callnz", false, 2},
    {27, "loop", false, 2},    {28, "ret", false, 0},      {29, "endloop", false, 0},
    {30, "label", false, 1},   {31, "dcl", true, 0},       {32, "pow", true, 2},
    {33, "crs", true, 2},      {34, "sgn", true, 3},       {35, "abs", true, 1},
    {36, "nrm", true, 1},      {37, "sincos", true, 3},    {38, "rep", false, 1},
    {39, "endrep", false, 0},  {40, "if", false, 1},       {41, "ifc", false, 2},
    {42, "else", false, 0},    {43, "endif", false, 0},    {44, "break", false, 0},
    {45, "breakc", false, 2},  {46, "mova", true, 1},      {47, "defb", true, 0},
    {48, "defi", true, 0},     {64, "texcoord", true, 0},  {65, "texkill", true, 0},
    {66, "tex", true, 0},      {67, "texbem", true, 1},    {68, "texbeml", true, 1},
    {69, "texreg2ar", true, 1}, {70, "texreg2gb", true, 1}, {71, "texm3x2pad", true, 1},
    {72, "texm3x2tex", true, 1}, {73, "texm3x3pad", true, 1}, {74, "texm3x3tex", true, 1},
    {76, "texm3x3spec", true, 2}, {77, "texm3x3vspec", true, 1}, {78, "expp", true, 1},
    {79, "logp", true, 1},     {80, "cnd", true, 3},       {81, "def", true, 0},
    {82, "texreg2rgb", true, 1}, {83, "texdp3tex", true, 1}, {84, "texm3x2depth", true, 1},
    {85, "texdp3", true, 1},   {86, "texm3x3", true, 1},   {87, "texdepth", true, 0},
    {88, "cmp", true, 3},      {89, "bem", true, 2},       {90, "dp2add", true, 3},
    {91, "dsx", true, 1},      {92, "dsy", true, 1},       {93, "texldd", true, 4},
    {94, "setp", true, 2},     {95, "texldl", true, 2},    {96, "breakp", false, 1},
    {0xfffd, "phase", false, 0},
};
// clang-format on

const OpInfo* find_op(uint32_t opcode) {
  for (const OpInfo& op : kOps)
    if (op.opcode == opcode) return &op;
  return nullptr;
}

// One instruction as its tokens say it, before it becomes the model's (to_model below).
struct Operand {
  uint32_t type = 0;   // RegType
  uint32_t index = 0;  // register number (c2048+ folded in)
  // Destination: write mask (bits 0..3 = x..w). Source: swizzle, 2 bits per component.
  uint32_t mask = 0xf;
  uint32_t swizzle = 0xe4;
  uint32_t src_modifier = 0;  // D3DSHADER_PARAM_SRCMOD_TYPE >> 24
  uint32_t dst_modifier = 0;  // D3DSPDM_* >> 20: 1 saturate, 2 partial precision, 4 centroid
  int shift = 0;              // ps_1_x result shift: 1 = _x2 .. -1 = _d2
  bool relative = false;
  uint32_t rel_type = kAddrOrTexture;  // a0 or aL
  uint32_t rel_component = 0;          // 0..3
};

struct Instruction {
  size_t offset = 0;  // byte offset of the instruction token
  uint32_t opcode = 0;
  uint32_t control = 0;  // bits 16..23: comparison (ifc, breakc, setp), texld's project/bias
  bool coissue = false;
  bool predicated = false;
  Operand predicate;  // with predicated: p0, its swizzle, src_modifier 13 for '!'
  bool has_dst = false;
  std::vector<Operand> operands;  // destination first when has_dst
  // dcl: usage, usage index, sampler texture type (D3DSAMPLER_TEXTURE_TYPE >> 27)
  uint32_t usage = 0, usage_index = 0, sampler_type = 0;
  uint32_t literal[4] = {0, 0, 0, 0};  // def/defi/defb values as their bits
};

std::string hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

class Reader {
 public:
  Reader(const uint8_t* data, size_t size, size_t base, Error& error)
      : data_(data), size_(size), base_(base), error_(error) {}

  size_t pos() const { return pos_; }
  size_t left() const { return size_ - pos_; }
  bool fail(size_t at, const std::string& message) {
    error_.offset = base_ + at;
    error_.message = message;
    return false;
  }
  bool word(uint32_t& out, const char* what) {
    if (left() < 4)
      return fail(pos_, std::string("the shader ends (") + std::to_string(left()) +
                            " bytes left) where " + what + " was expected");
    std::memcpy(&out, data_ + pos_, 4);
    pos_ += 4;
    return true;
  }
  void skip(size_t n) { pos_ += n; }
  const uint8_t* at() const { return data_ + pos_; }

 private:
  const uint8_t* data_;
  size_t size_, base_;
  Error& error_;
  size_t pos_ = 0;
};

uint32_t reg_type(uint32_t tok) {
  return ((tok >> 28) & 7) | ((tok >> 8) & 0x18);
}

// Reads a bounded, NUL-terminated string at `offset` of a block.
bool read_string(const uint8_t* data, size_t size, uint32_t offset, std::string& out, Error& error,
                 size_t base, const char* what) {
  if (offset >= size) {
    error = {base + offset, std::string(what) + " at offset " + std::to_string(offset) +
                                " lies outside its " + std::to_string(size) + "-byte block"};
    return false;
  }
  const void* nul = std::memchr(data + offset, 0, size - offset);
  if (!nul) {
    error = {base + offset, std::string(what) + " runs past the end of its block (no terminating NUL)"};
    return false;
  }
  out.assign(reinterpret_cast<const char*>(data + offset),
             size_t(static_cast<const uint8_t*>(nul) - (data + offset)));
  return true;
}

uint32_t load32(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
uint16_t load16(const uint8_t* p) {
  uint16_t v;
  std::memcpy(&v, p, 2);
  return v;
}

bool read_type(const uint8_t* data, size_t size, uint32_t offset, TypeInfo& t, Error& error,
               size_t base, int depth) {
  if (depth > 8) {
    error = {base + offset, "constant-table struct types nest deeper than 8 levels (a cycle?)"};
    return false;
  }
  if (offset > size || size - offset < 16) {
    error = {base + offset, "a constant's type (16 bytes) at offset " + std::to_string(offset) +
                                " lies outside the " + std::to_string(size) + "-byte table"};
    return false;
  }
  const uint8_t* p = data + offset;
  t.klass = load16(p);
  t.type = load16(p + 2);
  t.rows = load16(p + 4);
  t.columns = load16(p + 6);
  t.elements = load16(p + 8);
  uint32_t members = load16(p + 10), member_info = load32(p + 12);
  if (t.klass > 5) {
    error = {base + offset, "unknown parameter class " + std::to_string(t.klass) +
                                " (expected 0..5: scalar, vector, matrix rows/columns, object, struct)"};
    return false;
  }
  if (members == 0) return true;
  if (t.klass != 5) {
    error = {base + offset, "a type that is not a struct lists " + std::to_string(members) + " members"};
    return false;
  }
  if (member_info > size || (size - member_info) / 8 < members) {
    error = {base + offset, std::to_string(members) + " struct members at offset " +
                                std::to_string(member_info) + " do not fit the " +
                                std::to_string(size) + "-byte table"};
    return false;
  }
  t.members.resize(members);
  for (uint32_t m = 0; m < members; ++m) {
    const uint8_t* mp = data + member_info + m * 8;
    if (!read_string(data, size, load32(mp), t.members[m].name, error, base, "a member name"))
      return false;
    if (!read_type(data, size, load32(mp + 4), t.members[m].type, error, base, depth + 1))
      return false;
  }
  return true;
}

std::string number(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  if (std::isnan(f)) return "0";  // no NaN literal in assembly
  if (std::isinf(f)) return f > 0 ? "3.40282347e+38" : "-3.40282347e+38";
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, f);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string Error::format() const {
  char buf[32];
  std::snprintf(buf, sizeof buf, "byte %zu (0x%zx): ", offset, offset);
  return buf + message;
}

std::optional<ConstantTable> decode_constant_table(const uint8_t* data, size_t size, Error& error,
                                                   size_t base) {
  if (size < 28) {
    error = {base, "the constant table (CTAB) is " + std::to_string(size) +
                       " bytes, shorter than its 28-byte header"};
    return std::nullopt;
  }
  ConstantTable t;
  uint32_t header = load32(data), creator = load32(data + 4), count = load32(data + 12),
           info = load32(data + 16), target = load32(data + 24);
  t.version = load32(data + 8);
  t.flags = load32(data + 20);
  if (header != 28) {
    error = {base, "the constant table's header size is " + std::to_string(header) + " (expected 28)"};
    return std::nullopt;
  }
  if (creator && !read_string(data, size, creator, t.creator, error, base, "the creator string"))
    return std::nullopt;
  if (target && !read_string(data, size, target, t.target, error, base, "the target string"))
    return std::nullopt;
  if (info > size || (size - info) / 20 < count) {
    error = {base + 12, std::to_string(count) + " constants at offset " + std::to_string(info) +
                            " do not fit the " + std::to_string(size) + "-byte constant table"};
    return std::nullopt;
  }
  t.constants.resize(count);
  for (uint32_t i = 0; i < count; ++i) {
    const uint8_t* p = data + info + i * 20;
    Constant& c = t.constants[i];
    if (!read_string(data, size, load32(p), c.name, error, base, "a constant's name"))
      return std::nullopt;
    c.register_set = load16(p + 4);
    c.register_index = load16(p + 6);
    c.register_count = load16(p + 8);
    if (c.register_set > 3) {
      error = {base + info + i * 20 + 4, "constant '" + c.name + "' has register set " +
                                             std::to_string(c.register_set) +
                                             " (expected 0 bool, 1 int4, 2 float4 or 3 sampler)"};
      return std::nullopt;
    }
    if (!read_type(data, size, load32(p + 12), c.type, error, base, 0)) return std::nullopt;
    if (uint32_t dv = load32(p + 16)) {
      size_t words = size_t(c.register_count) * 4;
      if (dv > size || (size - dv) / 4 < words) {
        error = {base + info + i * 20 + 16,
                 "the default value of '" + c.name + "' lies outside the constant table"};
        return std::nullopt;
      }
      c.default_value.resize(words);
      std::memcpy(c.default_value.data(), data + dv, words * 4);
    }
  }
  return t;
}

namespace {

const char* kComparisons[] = {"", "gt", "eq", "ge", "lt", "ne", "le", ""};
const char kComp[] = "xyzw";

// The register file as the model (and fxc's disassembler) names it; `index` is cleared for the
// files that have one register (oPos, oDepth, aL, vPos, ...).
std::string reg_file(const Shader& s, uint32_t type, uint32_t& index) {
  uint32_t n = index;
  index = 0;
  switch (type) {
    case kTemp: return index = n, "r";
    case kInput: return index = n, "v";
    case kConst: return index = n, "c";
    case kAddrOrTexture: return index = n, s.pixel ? "t" : "a";
    case kRastOut: return n == 0 ? "oPos" : n == 1 ? "oFog" : "oPts";
    case kAttrOut: return index = n, "oD";
    case kOutput: return index = n, s.major >= 3 ? "o" : "oT";
    case kConstInt: return index = n, "i";
    case kColorOut: return index = n, "oC";
    case kDepthOut: return "oDepth";
    case kSampler: return index = n, "s";
    case kConstBool: return index = n, "b";
    case kLoop: return "aL";
    case kTempFloat16: return index = n, "half";  // no assembly spelling: an error in the profile checks
    case kMiscType: return n == 0 ? "vPos" : "vFace";
    case kLabel: return index = n, "l";
    case kPredicate: return index = n, "p";
    default: return index = n, "?";
  }
}

shader_asm::Operand model_register(const Shader& s, const Operand& o) {
  shader_asm::Operand m;
  uint32_t index = o.index;
  m.type = reg_file(s, o.type, index);
  m.index = int(index);
  if (o.relative) {
    m.relative = true;
    if (s.major < 2 || o.rel_type == kAddrOrTexture) {
      m.rel_type = "a";
      m.rel_comp = kComp[s.major < 2 ? 0 : o.rel_component];
    } else {
      m.rel_type = "aL";
    }
  }
  return m;
}

shader_asm::Operand model_dst(const Shader& s, const Operand& o) {
  shader_asm::Operand m = model_register(s, o);
  if (o.mask != 0xf && o.mask != 0)
    for (int i = 0; i < 4; ++i)
      if (o.mask & (1u << i)) m.swizzle += kComp[i];
  return m;
}

shader_asm::Operand model_src(const Shader& s, const Operand& o) {
  shader_asm::Operand m = model_register(s, o);
  // fxc's spelling: nothing for .xyzw, one letter for a replicate, trailing repeats dropped.
  if (o.swizzle != 0xe4) {
    for (int i = 0; i < 4; ++i) m.swizzle += kComp[(o.swizzle >> (2 * i)) & 3];
    while (m.swizzle.size() > 1 && m.swizzle[m.swizzle.size() - 1] == m.swizzle[m.swizzle.size() - 2])
      m.swizzle.pop_back();
  }
  static const char* kMods[] = {"", "", "bias", "bias", "bx2", "bx2", "comp", "x2", "x2", "dz", "dw", "abs", "abs", ""};
  m.mod = o.src_modifier < 14 ? kMods[o.src_modifier] : "";
  m.negate = o.src_modifier == 1 || o.src_modifier == 3 || o.src_modifier == 5 || o.src_modifier == 8 ||
             o.src_modifier == 12 || o.src_modifier == 13;
  m.negate_not = o.src_modifier == 13;
  return m;
}

const char* usage_name(uint32_t u) {
  static const char* kUsages[] = {"position", "blendweight", "blendindices", "normal", "psize",
                                  "texcoord", "tangent",     "binormal",     "tessfactor",
                                  "positiont", "color",      "fog",          "depth",  "sample"};
  return u < 14 ? kUsages[u] : nullptr;
}

// The instruction in the model, as the assembly text reader makes it of fxc's disassembly.
shader_asm::Instruction to_model(const Shader& s, const Instruction& in, const OpInfo& op) {
  shader_asm::Instruction m;
  m.offset = in.offset;
  m.op = op.name;
  if (in.opcode == kTex) {
    if (!s.pixel || s.major >= 2) {
      m.op = in.control & 1 ? "texldp" : in.control & 2 ? "texldb" : "texld";
    } else {
      m.op = s.minor == 4 ? "texld" : "tex";
    }
  }
  if (in.opcode == kTexCoord && s.minor == 4 && s.major == 1) m.op = "texcrd";
  if (in.opcode == 41 || in.opcode == 45 || in.opcode == 94) m.comp = kComparisons[in.control & 7];
  if (in.opcode == kDcl && !in.operands.empty()) {
    const Operand& d = in.operands[0];
    if (d.type == kSampler) {
      static const char* kTypes[] = {"", "1d", "2d", "cube", "volume"};
      m.usage = in.sampler_type < 5 ? kTypes[in.sampler_type] : "";
    } else if (d.type == kMiscType || (s.pixel && s.major < 3)) {
      // ps_2_0's v#/t# and ps_3_0's vPos/vFace are declared without a usage.
    } else if (const char* u = usage_name(in.usage)) {
      m.usage = u;
      m.usage_index = int(in.usage_index);
    }
  }
  if (in.has_dst && !in.operands.empty()) {
    const Operand& d = in.operands[0];
    m.shift = d.shift > -4 && d.shift < 4 ? d.shift : 0;
    m.sat = d.dst_modifier & 1;
    m.pp = d.dst_modifier & 2;
    m.centroid = d.dst_modifier & 4;
  }
  m.coissue = in.coissue;
  if (in.predicated) {
    m.predicated = true;
    m.predicate = model_src(s, in.predicate);
    if (m.predicate.negate_not) m.pred_not = true, m.predicate.negate = m.predicate.negate_not = false;
    m.pred_swizzle = m.predicate.swizzle;
  }
  for (size_t k = 0; k < in.operands.size(); ++k)
    m.ops.push_back(k == 0 && in.has_dst ? model_dst(s, in.operands[k]) : model_src(s, in.operands[k]));
  auto literal = [&](std::string text) {
    shader_asm::Operand n;
    n.is_number = true;
    n.number = std::move(text);
    m.ops.push_back(std::move(n));
  };
  if (in.opcode == kDef)
    for (int k = 0; k < 4; ++k) literal(number(in.literal[k]));
  if (in.opcode == kDefI)
    for (int k = 0; k < 4; ++k) literal(std::to_string(int32_t(in.literal[k])));
  if (in.opcode == kDefB) literal(in.literal[0] ? "true" : "false");
  m.info = shader_asm::find_op(m.op);
  return m;
}

}  // namespace

std::optional<Shader> decode(const uint8_t* data, size_t size, Error& error, size_t base) {
  Reader r(data, size, base, error);
  Shader s;
  uint32_t v;
  if (!r.word(v, "a version token")) return std::nullopt;
  if ((v >> 16) != 0xfffe && (v >> 16) != 0xffff) {
    r.fail(0, "expected a shader version token (0xFFFE.... vertex or 0xFFFF.... pixel), found " + hex(v));
    return std::nullopt;
  }
  s.version_token = v;
  s.pixel = (v >> 16) == 0xffff;
  s.major = (v >> 8) & 0xff;
  s.minor = v & 0xff;
  bool known = s.pixel ? (s.major == 1 && s.minor >= 1 && s.minor <= 4) ||
                             (s.major == 2 && (s.minor <= 1 || s.minor == 0xff)) ||
                             (s.major == 3 && (s.minor == 0 || s.minor == 0xff))
                       : (s.major == 1 && s.minor <= 1) ||
                             (s.major == 2 && (s.minor <= 1 || s.minor == 0xff)) ||
                             (s.major == 3 && (s.minor == 0 || s.minor == 0xff));
  if (!known) {
    r.fail(0, "unknown shader version " + std::string(s.pixel ? "ps" : "vs") + " " +
                  std::to_string(s.major) + "." + std::to_string(s.minor) +
                  " (expected vs_1_1..vs_3_0 or ps_1_1..ps_3_0)");
    return std::nullopt;
  }
  s.program.version = *shader_asm::parse_version(version_name(s));
  s.program.version.spelling = version_name(s);
  const bool sm2 = s.major >= 2;
  // Every parameter token has bit 31 set; anything else is a wrong length or garbage.
  auto param = [&](uint32_t& tok, const char* what) {
    size_t at = r.pos();
    if (!r.word(tok, what)) return false;
    if (!(tok & 0x80000000u))
      return r.fail(at, std::string("expected ") + what + " (a parameter token, bit 31 set), found " + hex(tok));
    return true;
  };
  auto fold_const = [](Operand& o) {
    if (o.type == kConst2) o.index += 2048, o.type = kConst;
    if (o.type == kConst3) o.index += 4096, o.type = kConst;
    if (o.type == kConst4) o.index += 6144, o.type = kConst;
  };
  auto relative = [&](Operand& o, uint32_t tok, size_t& used) {
    if (!(tok & (1u << 13))) return true;
    o.relative = true;
    if (!sm2) return true;  // vs_1_1: a0.x, no extra token
    uint32_t rel;
    size_t at = r.pos();
    if (!param(rel, "the relative-address register")) return false;
    ++used;
    o.rel_type = reg_type(rel);
    o.rel_component = (rel >> 16) & 3;
    if (o.rel_type != kAddrOrTexture && o.rel_type != kLoop)
      return r.fail(at, "a relative address reads register type " + std::to_string(o.rel_type) +
                            " (expected a0 or aL)");
    return true;
  };
  auto dst = [&](Operand& o, size_t& used) {
    uint32_t tok;
    if (!param(tok, "a destination parameter")) return false;
    ++used;
    o.type = reg_type(tok);
    o.index = tok & 0x7ff;
    o.mask = (tok >> 16) & 0xf;
    o.dst_modifier = (tok >> 20) & 0xf;
    int sh = int((tok >> 24) & 0xf);
    o.shift = sh >= 8 ? sh - 16 : sh;
    fold_const(o);
    return relative(o, tok, used);
  };
  auto src = [&](Operand& o, size_t& used) {
    uint32_t tok;
    if (!param(tok, "a source parameter")) return false;
    ++used;
    o.type = reg_type(tok);
    o.index = tok & 0x7ff;
    o.swizzle = (tok >> 16) & 0xff;
    o.src_modifier = (tok >> 24) & 0xf;
    if (o.src_modifier > 13) return r.fail(r.pos() - 4, "unknown source modifier " + std::to_string(o.src_modifier));
    fold_const(o);
    return relative(o, tok, used);
  };

  for (;;) {
    size_t at = r.pos();
    uint32_t tok;
    if (!r.word(tok, "an instruction token (the shader has no end token 0x0000FFFF)")) return std::nullopt;
    uint32_t opcode = tok & 0xffff;
    if (opcode == kEnd) {
      if (tok != 0x0000ffff) {
        r.fail(at, "malformed end token " + hex(tok) + " (expected 0x0000FFFF)");
        return std::nullopt;
      }
      break;
    }
    if (opcode == kComment) {
      size_t words = (tok >> 16) & 0x7fff;
      if (words > r.left() / 4) {
        r.fail(at, "a comment of " + std::to_string(words) + " words runs past the end of the shader (" +
                       std::to_string(r.left()) + " bytes left)");
        return std::nullopt;
      }
      if (words >= 1 && std::memcmp(r.at(), "CTAB", 4) == 0 && !s.constants) {
        auto t = decode_constant_table(r.at() + 4, words * 4 - 4, error, base + r.pos() + 4);
        if (!t) return std::nullopt;
        s.constants = std::move(*t);
      }
      if (words >= 1 && std::memcmp(r.at(), "PRES", 4) == 0 && s.preshader.empty()) {
        s.preshader.resize(words - 1);
        std::memcpy(s.preshader.data(), r.at() + 4, (words - 1) * 4);
        s.preshader_offset = base + r.pos() + 4;
      }
      r.skip(words * 4);
      continue;
    }
    const OpInfo* op = find_op(opcode);
    if (!op) {
      r.fail(at, "unknown opcode " + std::to_string(opcode) + " in instruction token " + hex(tok));
      return std::nullopt;
    }
    if (tok & 0x80000000u) {
      r.fail(at, "expected an instruction token, found a parameter token " + hex(tok));
      return std::nullopt;
    }
    Instruction in;
    in.offset = base + at;
    in.opcode = opcode;
    in.control = (tok >> 16) & 0xff;
    in.predicated = (tok >> 28) & 1;
    in.coissue = (tok >> 30) & 1;
    in.has_dst = op->dst;
    // How many parameter tokens follow.
    size_t length = (tok >> 24) & 0xf;
    if (!sm2) {
      length = 0;
      switch (opcode) {
        case kDcl: length = 2; break;
        case kDef: length = 5; break;
        case kTexCoord: length = s.pixel && s.minor == 4 ? 2 : 1; break;
        case kTex: length = s.pixel && s.minor == 4 ? 2 : 1; break;
        default: length = (op->dst ? 1 : 0) + size_t(op->sm1_srcs); break;
      }
    }
    size_t used = 0;
    if (opcode == kDcl) {
      uint32_t d;
      if (!r.word(d, "a declaration token")) return std::nullopt;
      ++used;
      in.usage = d & 0x1f;
      in.usage_index = (d >> 16) & 0xf;
      in.sampler_type = (d >> 27) & 0xf;
      Operand o;
      if (!dst(o, used)) return std::nullopt;
      in.operands.push_back(o);
    } else if (opcode == kDef || opcode == kDefI || opcode == kDefB) {
      Operand o;
      if (!dst(o, used)) return std::nullopt;
      in.operands.push_back(o);
      int n = opcode == kDefB ? 1 : 4;
      for (int k = 0; k < n; ++k) {
        if (!r.word(in.literal[k], "a constant value")) return std::nullopt;
        ++used;
      }
    } else {
      while (used < length) {
        Operand o;
        if (in.operands.empty() && op->dst) {
          if (!dst(o, used)) return std::nullopt;
          in.operands.push_back(o);
          // The predicate register follows the destination.
          if (in.predicated) {
            if (!src(in.predicate, used)) return std::nullopt;
          }
          continue;
        }
        if (in.predicated && !op->dst && used == 0) {
          if (!src(in.predicate, used)) return std::nullopt;
          continue;
        }
        if (!src(o, used)) return std::nullopt;
        in.operands.push_back(o);
      }
    }
    if (sm2 && used != length) {
      r.fail(at, std::string("instruction '") + op->name + "' says it has " + std::to_string(length) +
                     " parameter tokens but its operands take " + std::to_string(used));
      return std::nullopt;
    }
    if (op->dst && in.operands.empty()) {
      r.fail(at, std::string("instruction '") + op->name + "' has no destination");
      return std::nullopt;
    }
    s.program.code.push_back(to_model(s, in, *op));
  }
  s.size_bytes = r.pos();
  return s;
}

std::string version_name(const Shader& s) {
  std::string v = s.pixel ? "ps_" : "vs_";
  v += std::to_string(s.major) + "_";
  if (s.minor == 0xff) return v + "sw";
  if (s.major == 2 && s.minor == 1) return v + "x";
  return v + std::to_string(s.minor);
}

std::string profile_name(const Shader& s) {
  std::string v = version_name(s);
  if (v == "vs_2_x" || v == "ps_2_x" || v == "vs_2_sw" || v == "ps_2_sw") return v.substr(0, 5) + "a";
  if (v == "vs_3_sw" || v == "ps_3_sw") return v.substr(0, 5) + "0";
  if (v == "vs_1_0") return "vs_1_1";
  return v;
}

bool check_profile(const Shader& shader, Error& error) {
  for (const shader_asm::Instruction& in : shader.program.code) {
    Diagnostics diags;
    std::string spelled = shader_asm::mnemonic(in);
    if (shader_asm::check_opcode(shader.program.version, in, spelled, {}, diags) &&
        shader_asm::check_operands(shader.program.version, in, diags))
      continue;
    error = {in.offset, spelled + ": " +
                            (diags.list().empty() ? std::string("not valid here")
                                                  : diags.list().front().message)};
    return false;
  }
  return true;
}

std::string hlsl_type(const TypeInfo& t) {
  static const char* kNames[] = {"void",      "bool",        "int",         "float",        "string",
                                 "texture",   "texture1D",   "texture2D",   "texture3D",    "textureCUBE",
                                 "sampler",   "sampler1D",   "sampler2D",   "sampler3D",    "samplerCUBE",
                                 "PixelShader", "VertexShader", "pixelfragment", "vertexfragment"};
  std::string base = t.type < 19 ? kNames[t.type] : "unsupported";
  switch (t.klass) {
    case 0: return base;
    case 1: return base + std::to_string(t.columns);
    case 2: return "row_major " + base + std::to_string(t.rows) + "x" + std::to_string(t.columns);
    case 3: return base + std::to_string(t.rows) + "x" + std::to_string(t.columns);
    case 5: {
      std::string out = "struct {";
      for (const TypeInfo::Member& m : t.members) {
        out += " " + hlsl_type(m.type) + " " + m.name;
        if (m.type.elements > 1) out += "[" + std::to_string(m.type.elements) + "]";
        out += ";";
      }
      return out + " }";
    }
    default: return base;
  }
}

std::string format_constant_table(const ConstantTable& t) {
  std::string out = "//\n// Generated by " + (t.creator.empty() ? std::string("an unnamed compiler") : t.creator) + "\n//\n";
  if (t.constants.empty()) return out;
  out += "// Parameters:\n//\n";
  for (const Constant& c : t.constants) {
    out += "//   " + hlsl_type(c.type) + " " + c.name;
    if (c.type.elements > 1) out += "[" + std::to_string(c.type.elements) + "]";
    out += ";\n";
  }
  out += "//\n//\n// Registers:\n//\n";
  size_t width = 12;
  for (const Constant& c : t.constants) width = std::max(width, c.name.size());
  auto pad = [](std::string s, size_t w) {
    while (s.size() < w) s += ' ';
    return s;
  };
  out += "//   " + pad("Name", width) + " Reg   Size\n";
  out += "//   " + std::string(width, '-') + " ----- ----\n";
  static const char* kSets[] = {"b", "i", "c", "s"};
  for (const Constant& c : t.constants) {
    std::string reg = kSets[c.register_set & 3] + std::to_string(c.register_index);
    std::string size = std::to_string(c.register_count);
    out += "//   " + pad(c.name, width) + " " + pad(reg, 5) + " " + std::string(size.size() < 4 ? 4 - size.size() : 0, ' ') + size + "\n";
  }
  return out + "//\n";
}

std::string to_assembly(const Shader& s, bool comments) {
  std::string out;
  if (comments && s.constants) out += format_constant_table(*s.constants) + "\n";
  out += shader_asm::to_text(s.program);
  int slots = 0;
  for (const shader_asm::Instruction& in : s.program.code)
    if (in.op != "dcl" && in.op != "def" && in.op != "defi" && in.op != "defb" && in.op != "phase") ++slots;
  if (comments) out += "\n// approximately " + std::to_string(slots) + " instruction slots used\n";
  return out;
}

}  // namespace fx::bytecode
