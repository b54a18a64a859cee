// Golden tests: each .fx beside its expected AST dump (.ast) and GLSL listing (.glsl), and the
// bundled effects/ beside theirs in golden/effects/. Every generated program must also compile
// and link as GLSL 4.50. Regenerate with scripts/regenerate-goldens.
#include <gtest/gtest.h>

#include <filesystem>

#include "fixtures.h"
#include "fx/effect_compiler.h"
#include "glsl_check.h"

namespace {

struct GoldenCase {
  std::string effect;        // path of the .fx
  std::string expected_dir;  // where its .ast/.glsl live
};

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.effect; }

std::vector<GoldenCase> golden_cases() {
  std::vector<GoldenCase> out;
  for (const std::string& f : fx9_test::list_files(fx9_test::source_path("tests/fx/golden"), ".fx"))
    out.push_back({f, fx9_test::source_path("tests/fx/golden")});
  for (const std::string& f : fx9_test::list_files(fx9_test::source_path("effects"), ".fx"))
    out.push_back({f, fx9_test::source_path("tests/fx/golden/effects")});
  return out;
}

std::string relative(std::string text) {
  std::string root = std::string(FX9_SOURCE_DIR) + "/";
  for (size_t at; (at = text.find(root)) != std::string::npos;) text.erase(at, root.size());
  return text;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

void compare_or_write(const std::string& path, const std::string& actual) {
  if (fx9_test::regenerate_goldens()) {
    if (actual.empty())
      std::filesystem::remove(path);
    else
      fx9_test::write_file(path, actual);
    return;
  }
  std::string expected = fx9_test::read_file(path);
  EXPECT_EQ(expected, actual) << "golden mismatch for " << path
                              << " (run scripts/regenerate-goldens and review the diff)";
}

TEST_P(Golden, MatchesExpectedAstAndGlsl) {
  const GoldenCase& c = GetParam();
  fx::CompileOptions options;
  options.preprocess.include_dirs = {fx9_test::source_path("effects")};
  options.translate.use_cache = false;
  auto result = fx::compile_effect_file(c.effect, options);
  ASSERT_TRUE(result->ok()) << result->format_diagnostics();
  std::string stem = std::filesystem::path(c.effect).stem().string();
  std::string base = (std::filesystem::path(c.expected_dir) / stem).string();
  compare_or_write(base + ".ast", fx::dump_ast(*result->effect));
  compare_or_write(base + ".glsl", fx::format_listing(*result));
  compare_or_write(base + ".diagnostics", relative(result->format_diagnostics(false)));
  size_t programs = 0;
  for (const auto& t : result->techniques) {
    EXPECT_TRUE(t.valid) << t.name;
    for (const auto& p : t.passes) {
      if (!p) continue;
      ++programs;
      EXPECT_EQ(fx9_test::check_glsl_program(p->vertex.glsl, p->pixel.glsl), "")
          << t.name << "\n"
          << p->vertex.glsl << p->pixel.glsl;
    }
  }
  EXPECT_GT(programs, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    All, Golden, ::testing::ValuesIn(golden_cases()),
    [](const ::testing::TestParamInfo<GoldenCase>& param_info) {
      std::string dir =
          std::filesystem::path(param_info.param.effect).parent_path().filename().string();
      std::string name = dir + "_" + std::filesystem::path(param_info.param.effect).stem().string();
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

}  // namespace
