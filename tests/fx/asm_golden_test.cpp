// Goldens of the HLSL fx9 generates for D3D9 assembly and bytecode, so that changes to the
// assembly model, its text parser, the bytecode decoder or the HLSL writer (fx/src/asm/) are
// byte-for-byte visible: every effect fixture with an asm block, every .vsh/.psh, every compiled
// shader and effect in tests/fx/binary/ (with its disassembly), and the assembly/token pairs of
// the bytecode tests. Only stages compiled from assembly are recorded (the function names
// fx9asm*), so edits elsewhere in the emitter do not show here. Regenerate with
// scripts/regenerate-goldens (FX9_REGENERATE=1 fx_tests --gtest_filter='*AsmGolden*').
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <cstring>
#include <regex>

#include "asm_pairs.h"
#include "fixtures.h"
#include "fx/binary.h"
#include "fx/effect_compiler.h"

namespace {

namespace fs = std::filesystem;

std::string relative(std::string text) {
  std::string root = std::string(FX9_SOURCE_DIR) + "/";
  for (size_t at; (at = text.find(root)) != std::string::npos;) text.erase(at, root.size());
  return text;
}

fx::CompileOptions options() {
  fx::CompileOptions o;
  o.preprocess.include_dirs = {fx9_test::source_path("effects")};
  o.translate.use_cache = false;
  o.translate.hlsl_only = true;  // the HLSL is the subject; glslang has its own tests
  return o;
}

// The assembly stages of every pass, then the diagnostics.
std::string asm_listing(const fx::CompiledEffect& r) {
  std::string out;
  for (const fx::TechniqueResult& t : r.techniques)
    for (const auto& p : t.passes) {
      if (!p) continue;
      for (const fx::StageProgram* s : {&p->vertex, &p->pixel}) {
        if (s->function.rfind("fx9asm", 0) != 0) continue;
        out += "// ==== technique " + t.name + ", pass " + p->pass + ": " +
               (s->stage == fx::Stage::Vertex ? "vertex" : "pixel") + " (" + s->profile + " " +
               s->function + ")\n" + s->hlsl;
      }
    }
  std::string d = relative(r.format_diagnostics(false));
  if (!d.empty()) out += "// ==== diagnostics\n" + d;
  return out;
}

void compare_or_write(const std::string& path, const std::string& actual) {
  if (fx9_test::regenerate_goldens()) {
    fx9_test::write_file(path, actual);
    return;
  }
  EXPECT_EQ(fx9_test::read_file(path), actual)
      << "assembly HLSL golden mismatch for " << path
      << " (run scripts/regenerate-goldens and review the diff)";
}

std::string golden_dir() { return fx9_test::source_path("tests/fx/asm_golden"); }

// Effects with an asm block, stand-alone assembly shaders and compiled binaries, anywhere in
// tests/ and effects/.
std::vector<std::string> fixtures() {
  static const std::regex kAsmBlock(R"(\basm\s*(\{|$))", std::regex::icase | std::regex::multiline);
  static const std::regex kVersionLine(R"(^\s*[vp]s[._][0-9])", std::regex::icase | std::regex::multiline);
  std::vector<std::string> out;
  for (const char* root : {"tests", "effects"})
    for (const auto& e : fs::recursive_directory_iterator(fx9_test::source_path(root))) {
      if (!e.is_regular_file()) continue;
      std::string ext = e.path().extension().string();
      bool take = ext == ".pso" || ext == ".vso" || ext == ".fxo";
      if (ext == ".vsh" || ext == ".psh")  // assembly, not HLSL compiled with --profile
        take = std::regex_search(fx9_test::read_file(e.path().string()), kVersionLine);
      if (ext == ".fx") take = std::regex_search(fx9_test::read_file(e.path().string()), kAsmBlock);
      if (take) out.push_back(e.path().string());
    }
  std::sort(out.begin(), out.end());
  return out;
}

std::string golden_name(const std::string& path) {
  fs::path p(path);
  std::string name = p.parent_path().filename().string() + "_" + p.filename().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

class AsmGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(AsmGolden, GeneratedHlslIsUnchanged) {
  const std::string& path = GetParam();
  auto r = fx::compile_effect_file(path, options());
  std::string text = asm_listing(*r);
  std::string bytes = fx9_test::read_file(path);
  if (fx::detect_binary(bytes) != fx::BinaryFormat::None) {
    std::string disasm, error;
    ASSERT_TRUE(fx::disassemble_binary(bytes, disasm, error)) << error;
    text = "// ==== fx9 disasm\n" + disasm + text;
  }
  EXPECT_FALSE(text.empty()) << "no assembly stage and no diagnostics for " << path;
  compare_or_write((fs::path(golden_dir()) / (golden_name(path) + ".hlsl")).string(), text);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, AsmGolden, ::testing::ValuesIn(fixtures()),
                         [](const ::testing::TestParamInfo<std::string>& i) { return golden_name(i.param); });

// The bytecode tests' pairs: each text's HLSL and its tokens' disassembly, in one file.
TEST(AsmGoldenPairs, GeneratedHlslIsUnchanged) {
  std::string all;
  for (const fx9_test::AsmPair& p : fx9_test::asm_pairs()) {
    std::string state = p.text[0] == 'p' ? "PixelShader" : "VertexShader";
    auto r = fx::compile_effect_source(
        "pair.fx", "technique T { pass P { " + state + " = asm {\n" + p.text + "\n}; } }", options());
    std::string bytes(p.tokens.size() * 4, '\0');
    std::memcpy(bytes.data(), p.tokens.data(), bytes.size());
    std::string disasm, error;
    EXPECT_TRUE(fx::disassemble_binary(bytes, disasm, error)) << error;
    all += "// ======== " + std::string(p.text).substr(0, std::string(p.text).find('\n')) + "\n" +
           "// ==== fx9 disasm\n" + disasm + asm_listing(*r);
  }
  compare_or_write((fs::path(golden_dir()) / "bytecode_pairs.hlsl").string(), all);
}

}  // namespace
