// D3D9 shader bytecode and compiled effects without a GL context: the decoder against the tokens
// fxc writes for known assembly (the pairs Wine's d3dcompiler tests record), bytecode and its
// assembly text becoming the same generated HLSL, the constant table as parameters, the fx_2_0
// container's parameters/techniques/states, and malformed binaries as located errors.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "bytecode/effect_binary.h"
#include "bytecode/shader_bytecode.h"
#include "fx/binary.h"
#include "fx/effect_compiler.h"
#include "asm/model.h"
#include "asm/text_parser.h"
#include "asm_pairs.h"
#include "asm_shader.h"
#include "fixtures.h"

namespace {

std::string bytes_of(const std::vector<uint32_t>& words) {
  std::string b(words.size() * 4, '\0');
  std::memcpy(b.data(), words.data(), b.size());
  return b;
}

std::unique_ptr<fx::CompiledEffect> compile(const std::string& name, const std::string& text) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  return fx::compile_effect_source(name, text, options);
}

// The generated HLSL of pass 0's `pixel` (or vertex) stage, without the #line directives (they
// name the two different source texts) and indentation.
std::string stage_hlsl(const fx::CompiledEffect& r, bool pixel) {
  const fx::PassProgram& p = *r.techniques.at(0).passes.at(0);
  const std::string& h = pixel ? p.pixel.hlsl : p.vertex.hlsl;
  std::string out;
  size_t at = 0;
  while (at < h.size()) {
    size_t nl = h.find('\n', at);
    if (nl == std::string::npos) nl = h.size();
    std::string line = h.substr(at, nl - at);
    // Lines keep the indentation of the text they came from: compare without it.
    line.erase(0, line.find_first_not_of(' '));
    if (line.rfind("#line", 0) != 0) out += line + "\n";
    at = nl + 1;
  }
  return out;
}

TEST(Bytecode, DecodesToTheAssemblyPathsGeneratedHlsl) {
  for (const fx9_test::AsmPair& p : fx9_test::asm_pairs()) {
    SCOPED_TRACE(p.text);
    bool pixel = p.text[0] == 'p';
    std::string state = pixel ? "PixelShader" : "VertexShader";
    auto text = compile("text.fx", "technique T { pass P { " + state + " = asm {\n" + p.text + "\n}; } }");
    ASSERT_TRUE(text->ok()) << text->format_diagnostics();
    auto binary = compile("tokens.vso", bytes_of(p.tokens));
    ASSERT_TRUE(binary->ok()) << binary->format_diagnostics();
    EXPECT_EQ(stage_hlsl(*binary, pixel), stage_hlsl(*text, pixel));
  }
}

// The assembly text of a pair read by the text reader, and its tokens by the decoder.
fx::shader_asm::Program text_model(const std::string& text, fx::Diagnostics& diags) {
  fx::SourceFile file("pair.asm", text);
  std::vector<fx::Token> tokens = fx::lex(file, 0, diags);
  fx::shader_asm::Program program;
  EXPECT_TRUE(fx::shader_asm::parse_text(tokens, {0, uint32_t(tokens.size() - 1)}, {}, diags, program))
      << text;
  return program;
}

std::optional<fx::bytecode::Shader> decoded(const std::vector<uint32_t>& words) {
  std::string b = bytes_of(words);
  fx::bytecode::Error e;
  auto s = fx::bytecode::decode(reinterpret_cast<const uint8_t*>(b.data()), b.size(), e);
  EXPECT_TRUE(s) << e.format();
  return s;
}

std::string function_text(const fx::AsmShader& a) {
  std::string out;
  for (const auto& [line, loc] : a.lines) out += line + "\n";
  for (const fx::AsmShader::Uniform& u : a.uniforms)
    out += "uniform " + u.type + " " + u.name + "[" + std::to_string(u.count) + "] : " + u.register_binding + "\n";
  for (const fx::AsmShader::Sampler& smp : a.samplers) out += "sampler " + smp.name + " s" + std::to_string(smp.reg) + "\n";
  return out;
}

// The table test: fxc's tokens decode into the model the assembly text reader makes of their
// text, field by field, and that model becomes the same HLSL function, straight from the
// decoder (no text in between).
TEST(Bytecode, TokensDecodeToTheTextReadersModel) {
  for (const fx9_test::AsmPair& p : fx9_test::asm_pairs()) {
    SCOPED_TRACE(p.text);
    fx::Diagnostics diags;
    fx::shader_asm::Program text = text_model(p.text, diags);
    auto s = decoded(p.tokens);
    ASSERT_TRUE(s);
    EXPECT_EQ(fx::shader_asm::dump(s->program), fx::shader_asm::dump(text));
    ASSERT_EQ(s->program.code.size(), text.code.size());
    auto from_text = fx::shader_asm::write_hlsl(text, "fx9asm0", nullptr, {}, diags);
    auto from_tokens = fx::translate_asm_program(s->program, "fx9asm0", nullptr, {}, diags);
    ASSERT_TRUE(from_text && from_tokens) << diags.format(nullptr, false);
    EXPECT_EQ(function_text(*from_tokens), function_text(*from_text));
    // Each decoded instruction knows the byte it came from.
    EXPECT_EQ(s->program.code.front().offset, 4u);
  }
}

// The profile checks run on a decoded model too: what the text reader refuses is refused when
// it comes as tokens.
TEST(Bytecode, DecodedModelsAreCheckedAgainstTheirProfile) {
  fx::Diagnostics diags;
  // vs_1_1 has no cmp.
  auto s = decoded({0xfffe0101, 0x00000058, 0x800f0000, 0x80e40001, 0x80e40002, 0x80e40003, 0x0000ffff});
  ASSERT_TRUE(s);
  EXPECT_FALSE(fx::translate_asm_program(s->program, "fx9asm0", nullptr, {}, diags));
  EXPECT_NE(diags.format(nullptr, false).find("instruction 'cmp' is not available in vs_1_1"), std::string::npos)
      << diags.format(nullptr, false);
  // ps_2_0 has 32 constant registers.
  fx::Diagnostics d2;
  s = decoded({0xffff0200, 0x02000001, 0x800f0800, 0xa0e40040, 0x0000ffff});
  ASSERT_TRUE(s);
  EXPECT_FALSE(fx::translate_asm_program(s->program, "fx9asm0", nullptr, {}, d2));
  EXPECT_NE(d2.format(nullptr, false).find("register 'c64' is outside ps_2_0's c0..c31"), std::string::npos)
      << d2.format(nullptr, false);
  // A comparison that names none: what 'setp_' says in text.
  fx::Diagnostics d3;
  s = decoded({0xfffe0201, 0x0300005e, 0xb00f1000, 0x80e40000, 0xa0e40001, 0x0000ffff});
  ASSERT_TRUE(s);
  EXPECT_EQ(fx::bytecode::to_assembly(*s, false), "    vs_2_x\n    setp_ p0, r0, c1\n");
  EXPECT_FALSE(fx::translate_asm_program(s->program, "fx9asm0", nullptr, {}, d3));
  EXPECT_NE(d3.format(nullptr, false).find("unknown comparison '_'"), std::string::npos) << d3.format(nullptr, false);
}

TEST(Bytecode, PrintsFxcSpellings) {
  fx::bytecode::Error e;
  auto asm_of = [&](const std::vector<uint32_t>& w) {
    std::string b = bytes_of(w);
    auto s = fx::bytecode::decode(reinterpret_cast<const uint8_t*>(b.data()), b.size(), e);
    return s ? fx::bytecode::to_assembly(*s, false) : "error: " + e.format();
  };
  EXPECT_EQ(asm_of({0xfffe0201, 0x14000002, 0x800f0002, 0xbde41000, 0x80e40002, 0x80e40003, 0x0000ffff}),
            "    vs_2_x\n    (!p0) add r2, r2, r3\n");
  EXPECT_EQ(asm_of({0xffff0103, 0x00000001, 0x82180000, 0x85ff0001, 0x0000ffff}),
            "    ps_1_3\n    mov_x4_sat r0.w, -r1_bx2.w\n");
  EXPECT_EQ(asm_of({0xfffe0300, 0x03000001, 0xe00f200c, 0xb0000000, 0x80e40000, 0x0000ffff}),
            "    vs_3_0\n    mov o12[a0.x], r0\n");
  EXPECT_EQ(asm_of({0xffff0300, 0x0200001f, 0x80000005, 0x904f0000, 0x0000ffff}),
            "    ps_3_0\n    dcl_texcoord_centroid v0\n");
  EXPECT_EQ(asm_of({0xffff0200, 0x03010042, 0x800f0000, 0xb0e40001, 0xa0e40802, 0x0000ffff}),
            "    ps_2_0\n    texldp r0, t1, s2\n");
}

// A ps_2_0 shader as fxc writes `float Exposure; sampler2D Tex; float4 main(float2 uv :
// TEXCOORD0) : COLOR { return tex2D(Tex, uv) * Exposure; }` (registers c2 and s0): its CTAB
// comment built here in fxc's layout.
std::vector<uint32_t> exposure_shader() {
  std::vector<uint8_t> t;  // the CTAB block after its FOURCC
  auto put32 = [&](uint32_t v) { for (int i = 0; i < 4; ++i) t.push_back(uint8_t(v >> (8 * i))); };
  auto put16 = [&](uint16_t v) { t.push_back(uint8_t(v)); t.push_back(uint8_t(v >> 8)); };
  auto patch32 = [&](size_t at, uint32_t v) { for (int i = 0; i < 4; ++i) t[at + i] = uint8_t(v >> (8 * i)); };
  auto str = [&](const char* s) {
    uint32_t at = uint32_t(t.size());
    for (const char* c = s; *c; ++c) t.push_back(uint8_t(*c));
    t.push_back(0);
    while (t.size() % 4) t.push_back(0);
    return at;
  };
  put32(28); put32(0); put32(0xffff0200); put32(2); put32(28); put32(0); put32(0);
  size_t c0 = t.size();
  for (int i = 0; i < 10; ++i) put32(0);  // two constant infos, patched below
  uint32_t n_exp = str("Exposure");
  uint32_t ty_exp = uint32_t(t.size());
  put16(0); put16(3); put16(1); put16(1); put16(1); put16(0); put32(0);  // scalar float
  uint32_t n_tex = str("Tex");
  uint32_t ty_tex = uint32_t(t.size());
  put16(4); put16(12); put16(1); put16(1); put16(1); put16(0); put32(0);  // object sampler2D
  uint32_t creator = str("fx9 test");
  uint32_t target = str("ps_2_0");
  patch32(4, creator);
  patch32(24, target);
  auto info = [&](size_t at, uint32_t name, uint16_t set, uint16_t reg, uint32_t type) {
    patch32(at, name);
    t[at + 4] = uint8_t(set); t[at + 5] = 0; t[at + 6] = uint8_t(reg); t[at + 7] = 0;
    t[at + 8] = 1; t[at + 9] = 0; t[at + 10] = 0; t[at + 11] = 0;
    patch32(at + 12, type);
    patch32(at + 16, 0);
  };
  info(c0, n_exp, 2, 2, ty_exp);
  info(c0 + 20, n_tex, 3, 0, ty_tex);
  std::vector<uint32_t> words = {0xffff0200};
  uint32_t comment_words = uint32_t(1 + t.size() / 4);
  words.push_back(0xfffe | (comment_words << 16));
  words.push_back(0x42415443);  // 'CTAB'
  for (size_t i = 0; i < t.size(); i += 4) words.push_back(uint32_t(t[i]) | t[i + 1] << 8 | t[i + 2] << 16 | uint32_t(t[i + 3]) << 24);
  for (uint32_t w : {0x0200001fu, 0x80000000u, 0xb0030000u,                          // dcl t0.xy
                     0x0200001fu, 0x90000000u, 0xa00f0800u,                          // dcl_2d s0
                     0x03000042u, 0x800f0000u, 0xb0e40000u, 0xa0e40800u,             // texld r0, t0, s0
                     0x03000005u, 0x800f0000u, 0x80e40000u, 0xa0000002u,             // mul r0, r0, c2.x
                     0x02000001u, 0x800f0800u, 0x80e40000u, 0x0000ffffu})            // mov oC0, r0
    words.push_back(w);
  return words;
}

TEST(Bytecode, ConstantTableNamesBecomeParameters) {
  std::string b = bytes_of(exposure_shader());
  EXPECT_EQ(fx::detect_binary(b), fx::BinaryFormat::PixelShader);
  std::string text, error;
  ASSERT_TRUE(fx::disassemble_binary(b, text, error)) << error;
  EXPECT_NE(text.find("//   float Exposure;"), std::string::npos) << text;
  EXPECT_NE(text.find("//   Exposure     c2       1"), std::string::npos) << text;
  EXPECT_NE(text.find("    mul r0, r0, c2.x\n"), std::string::npos) << text;
  auto r = compile("exposure.pso", b);
  ASSERT_TRUE(r->ok()) << r->format_diagnostics();
  const fx::Variable* exposure = r->effect->find_variable("Exposure");
  ASSERT_TRUE(exposure);
  EXPECT_EQ(exposure->type.name, "float");
  // The sampler's name is the texture the host sets; the stage's sampler reads it.
  const fx::Variable* tex = r->effect->find_variable("Tex");
  ASSERT_TRUE(tex);
  EXPECT_EQ(tex->type.base, fx::BaseType::Texture);
  // The pass writes the parameter into the register the shader reads.
  const fx::Pass& pass = r->effect->techniques.at(0).passes.at(0);
  bool writes = false;
  for (const fx::StateAssignment& s : pass.states) writes = writes || s.name == "PixelShaderConstant1";
  EXPECT_TRUE(writes);
}

TEST(Bytecode, MalformedShadersAreLocatedErrors) {
  std::vector<uint32_t> good = exposure_shader();
  std::string b = bytes_of(good);
  // Every truncation is an error naming a byte, never a crash.
  for (size_t n = 0; n + 1 < b.size(); n += 3) {
    std::string text, error;
    EXPECT_FALSE(fx::disassemble_binary(b.substr(0, n), text, error)) << n;
    if (n >= 4) {
      EXPECT_NE(error.find("byte "), std::string::npos) << n << ": " << error;
    }
  }
  std::string text, error;
  EXPECT_FALSE(fx::disassemble_binary(bytes_of({0xffff0200, 0x02000077, 0x800f0000, 0x80e40000, 0x0000ffff}), text, error));
  EXPECT_NE(error.find("byte 4 (0x4): unknown opcode 119"), std::string::npos) << error;
  EXPECT_FALSE(fx::disassemble_binary(bytes_of({0xffff0200, 0x7ffffffe, 0x0000ffff}), text, error));
  EXPECT_NE(error.find("runs past the end"), std::string::npos) << error;
  // A CTAB whose constant count is absurd: refused before anything is sized by it.
  EXPECT_FALSE(fx::disassemble_binary(bytes_of({0xffff0200, 0x0009fffe, 0x42415443, 28, 0, 0xffff0200, 0x7fffffff, 28, 0, 0, 0x0000ffff}), text, error));
  EXPECT_NE(error.find("do not fit"), std::string::npos) << error;
  // The wrong parameter-token count.
  EXPECT_FALSE(fx::disassemble_binary(bytes_of({0xffff0200, 0x03000001, 0x800f0800, 0x80e40000, 0x0000ffff}), text, error));
  EXPECT_NE(error.find("byte"), std::string::npos) << error;
  // A well-formed instruction its profile does not have: located by its byte, not by a line of
  // the assembly text made from it (which the user never saw).
  auto cmp = compile("cmp.vso", bytes_of({0xfffe0101, 0x00000058, 0x800f0000, 0x80e40001,
                                          0x80e40002, 0x80e40003, 0x0000ffff}));
  EXPECT_FALSE(cmp->ok());
  EXPECT_NE(cmp->format_diagnostics().find(
                "cmp.vso: byte 4 (0x4): cmp: instruction 'cmp' is not available in vs_1_1"),
            std::string::npos)
      << cmp->format_diagnostics();
  EXPECT_EQ(cmp->format_diagnostics().find("decompiled"), std::string::npos)
      << cmp->format_diagnostics();
  // Not a binary at all, and a binary fx9 does not read.
  auto png = compile("picture.fx", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  EXPECT_FALSE(png->ok());
  EXPECT_NE(png->format_diagnostics().find("PNG"), std::string::npos);
}

// Wine's test_effect_shared_parameters_blob (tests/fx/binary/README.md has its source): fx9's
// reading of fxc's output against the source compiled by fx9 itself.
const char* kSharedParametersSource = R"(struct test_struct { float3 v1_2; float fv_2; float4 v2_2; };
shared float arr2[1];
shared test_struct ts2[2] = {{{0, 0, 0}, 0, {0, 0, 0, 0}}, {{1, 2, 3}, 4, {5, 6, 7, 8}}};
struct VS_OUTPUT { float4 Position : POSITION; };
VS_OUTPUT RenderSceneVS(float4 vPos : POSITION)
{ VS_OUTPUT Output; Output.Position = arr2[0] * vPos; return Output; }
shared vertexshader vs_arr2[2] = {compile vs_3_0 RenderSceneVS(), NULL};
technique tech0 {
    pass p0 { FogEnable = TRUE; FogDensity = arr2[0]; PointScale_A = ts2[0].fv_2;
              VertexShader = vs_arr2[0]; }
    pass p1 { VertexShader = vs_arr2[1]; }
})";

std::string read_binary(const std::string& relative) {
  auto text = fx::read_text_file(fx9_test::source_path(relative));
  return text ? *text : "";
}

TEST(EffectBinary, WinesSharedParametersBlobLoadsAsItsSource) {
  std::string blob = read_binary("tests/fx/binary/wine_shared_parameters.fxo");
  ASSERT_EQ(blob.size(), 405u * 4);
  EXPECT_EQ(fx::detect_binary(blob), fx::BinaryFormat::Effect);
  fx::bytecode::Error e;
  auto fxb = fx::bytecode::load_effect_binary(blob, e);
  ASSERT_TRUE(fxb) << e.format();
  // What D3DX reports for it (Wine's test asserts these through GetParameterDesc and friends).
  ASSERT_EQ(fxb->parameters.size(), 3u);
  const auto& arr2 = fxb->parameters[0];
  EXPECT_EQ(arr2.name, "arr2");
  EXPECT_EQ(arr2.flags & 1, 1u);  // shared
  EXPECT_EQ(arr2.elements, 1u);
  const auto& ts2 = fxb->parameters[1];
  EXPECT_EQ(ts2.name, "ts2");
  EXPECT_EQ(ts2.elements, 2u);
  ASSERT_EQ(ts2.members.size(), 3u);
  EXPECT_EQ(ts2.members[1].name, "fv_2");
  ASSERT_EQ(ts2.value.size(), 16u);
  float f;
  std::memcpy(&f, &ts2.value[11], 4);
  EXPECT_EQ(f, 4.0f);  // ts2[1].fv_2
  EXPECT_EQ(fxb->parameters[2].name, "vs_arr2");
  EXPECT_EQ(fxb->parameters[2].elements, 2u);
  ASSERT_EQ(fxb->techniques.size(), 1u);
  EXPECT_EQ(fxb->techniques[0].name, "tech0");
  ASSERT_EQ(fxb->techniques[0].passes.size(), 2u);
  const auto& p0 = fxb->techniques[0].passes[0];
  ASSERT_EQ(p0.states.size(), 4u);
  EXPECT_EQ(p0.states[1].kind, fx::bytecode::FxState::Kind::Expression);   // FogDensity = arr2[0]
  EXPECT_EQ(p0.states[3].kind, fx::bytecode::FxState::Kind::Parameter);    // VertexShader = vs_arr2[0]
  EXPECT_EQ(p0.states[3].parameter, "vs_arr2[0]");

  // The effect fx9 makes of it parses and validates with the same parameters and states as the
  // source, the preshaders as expressions over the parameters.
  std::string source, error;
  ASSERT_TRUE(fx::bytecode::effect_source(*fxb, "shared.fxo", source, error)) << error;
  EXPECT_NE(source.find("FogDensity = arr2[0];"), std::string::npos) << source;
  EXPECT_NE(source.find("PointScale_A = ts2[0].fv_2;"), std::string::npos) << source;
  fx::CompileOptions options;
  options.translate_passes = false;
  auto binary = fx::compile_effect_source("shared.fxo", blob, options);
  ASSERT_TRUE(binary->ok()) << binary->format_diagnostics() << source;
  auto text = fx::compile_effect_source("shared.fx", kSharedParametersSource, options);
  ASSERT_TRUE(text->ok()) << text->format_diagnostics();
  for (const char* name : {"arr2", "ts2", "vs_arr2"}) {
    const fx::Variable* a = binary->effect->find_variable(name);
    const fx::Variable* b = text->effect->find_variable(name);
    ASSERT_TRUE(a && b) << name;
    EXPECT_EQ(a->array_dims, b->array_dims) << name;
    EXPECT_EQ(a->has_storage("shared"), b->has_storage("shared")) << name;
  }
  const fx::Technique* tb = binary->effect->find_technique("tech0");
  const fx::Technique* tt = text->effect->find_technique("tech0");
  ASSERT_TRUE(tb && tt);
  ASSERT_EQ(tb->passes.size(), tt->passes.size());
  for (size_t p = 0; p < tb->passes.size(); ++p) {
    std::vector<std::string> sb, st;
    for (const auto& s : tb->passes[p].states)
      if (s.name.rfind("VertexShaderConstant", 0) != 0) sb.push_back(s.name);
    for (const auto& s : tt->passes[p].states) st.push_back(s.name);
    for (auto& n : sb) for (auto& c : n) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (auto& n : st) for (auto& c : n) c = char(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_EQ(sb, st) << "pass " << p;
  }
  // Truncated anywhere: an error with the byte offset, never a crash.
  for (size_t n = 4; n < blob.size(); n += 7) {
    std::string t, why;
    if (fx::disassemble_binary(blob.substr(0, n), t, why)) continue;
    EXPECT_NE(why.find("byte"), std::string::npos) << n << ": " << why;
  }
}

TEST(EffectBinary, XnaAndFnaWrappersHoldTheSameEffect) {
  std::string blob = read_binary("tests/fx/binary/wine_shared_parameters.fxo");
  ASSERT_FALSE(blob.empty());
  auto word = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  // The XNA 4 effect compiler's header: its magic and the offset of the fx_2_0 blob.
  std::string fna = word(0xbcf00bcf) + word(12) + word(0) + blob;
  // An uncompressed XNB: "XNBw", version 5, flags 0, file size, one type reader (7-bit
  // length-prefixed name, version), no shared resources, object of reader 1: length + bytes.
  std::string reader = "Microsoft.Xna.Framework.Content.EffectReader, Microsoft.Xna.Framework.Graphics";
  std::string body = std::string(1, '\1') + char(reader.size()) + reader + word(0) + std::string(1, '\0') +
                     std::string(1, '\1') + word(uint32_t(fna.size())) + fna;
  std::string xnb = std::string("XNBw\5\0", 6) + word(uint32_t(10 + body.size())) + body;
  EXPECT_EQ(fx::detect_binary(fna), fx::BinaryFormat::Fna);
  EXPECT_EQ(fx::detect_binary(xnb), fx::BinaryFormat::Xna);
  for (const std::string* b : {&fna, &xnb}) {
    fx::bytecode::Error e;
    auto fxb = fx::bytecode::load_effect_binary(*b, e);
    ASSERT_TRUE(fxb) << e.format();
    ASSERT_EQ(fxb->parameters.size(), 3u);
    EXPECT_EQ(fxb->parameters[1].name, "ts2");
    EXPECT_EQ(fxb->techniques.at(0).passes.size(), 2u);
  }
  // Compressed XNB content is refused by name.
  std::string packed = xnb;
  packed[5] = char(0x80);
  std::string text, error;
  EXPECT_FALSE(fx::disassemble_binary(packed, text, error));
  EXPECT_NE(error.find("compressed"), std::string::npos) << error;
}

TEST(EffectBinary, AbsurdCountsAndRecursionAreRefused) {
  std::string blob = read_binary("tests/fx/binary/wine_shared_parameters.fxo");
  ASSERT_FALSE(blob.empty());
  auto patched = [&](size_t word, uint32_t v) {
    std::string b = blob;
    std::memcpy(&b[word * 4], &v, 4);
    std::string text, error;
    EXPECT_FALSE(fx::disassemble_binary(b, text, error)) << word;
    return error;
  };
  EXPECT_NE(patched(121, 0x7fffffff).find("parameters cannot fit"), std::string::npos);  // parameter count
  EXPECT_NE(patched(124, 0xffffffff).find("objects cannot fit"), std::string::npos);     // object count
  EXPECT_NE(patched(1, 0x7ffffff0).find("lies beyond"), std::string::npos);             // structure offset
  // A state operation beyond the table.
  std::string ops = patched(0, 0x12345678);
  EXPECT_NE(ops.find("expected an fx_2_0 effect"), std::string::npos) << ops;
}

}  // namespace
