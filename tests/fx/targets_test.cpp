// The other translation targets (fx/targets.h) without GL: every compat fixture (effects written
// from the patterns real D3D9 effects use) cross-compiles for every target, GLSL-family output
// having passed glslang inside cross_compile; ES 1.00 and HLSL's cbuffer packing may refuse a
// stage, but only with an error that says so (measured: 1 HLSL refusal, vtf_structs.fx's light
// array). The CLI test runs the reference validators over the bundled effects.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "fx/effect_compiler.h"
#include "fx/targets.h"

namespace {

constexpr fx::Target kTargets[] = {fx::Target::Glsl450, fx::Target::Glsl330, fx::Target::Es300,
                                   fx::Target::Es100,   fx::Target::Spirv,   fx::Target::Msl,
                                   fx::Target::Hlsl};

class TargetsOf : public ::testing::TestWithParam<std::string> {};

TEST_P(TargetsOf, EveryPassCrossCompilesForEveryTarget) {
  fx::CompileOptions options;
  options.translate.use_cache = false;  // stages from the cache carry no SPIR-V
  auto result = fx::compile_effect_file(GetParam(), options);
  ASSERT_TRUE(result->ok()) << result->format_diagnostics();
  int stages = 0;
  for (const fx::TechniqueResult& t : result->techniques)
    for (const auto& pass : t.passes) {
      if (!pass) continue;
      for (const fx::StageProgram* stage : {&pass->vertex, &pass->pixel})
        for (fx::Target target : kTargets) {
          std::string error;
          auto out = fx::cross_compile(*stage, target, error);
          ++stages;
          if (!out) {
            // What a target cannot express, said as such: ES 1.00's missing integer types and
            // functions, and SM 5 cbuffers that cannot hold std140's struct-array layout.
            bool es100 = target == fx::Target::Es100 && error.find("es100") != std::string::npos;
            bool packing = target == fx::Target::Hlsl &&
                           error.find("HLSL packing layout") != std::string::npos;
            EXPECT_TRUE(es100 || packing) << t.name << ", " << fx::target_name(target) << ": "
                                          << error;
            continue;
          }
          EXPECT_FALSE(out->host_conventions.empty());
          if (target == fx::Target::Spirv) {
            ASSERT_GE(out->binary.size(), 5u);
            EXPECT_EQ(out->binary[0], 0x07230203u);  // the SPIR-V magic number
          } else {
            EXPECT_FALSE(out->text.empty()) << fx::target_name(target);
          }
        }
    }
  EXPECT_GT(stages, 0);
}

INSTANTIATE_TEST_SUITE_P(All, TargetsOf,
                         ::testing::ValuesIn(fx9_test::list_files(
                             fx9_test::source_path("tests/fx/compat"), ".fx")),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return fx9_test::file_test_name(param_info.param);
                         });

TEST(Targets, NamesRoundTrip) {
  for (fx::Target target : kTargets) {
    fx::Target back;
    ASSERT_TRUE(fx::parse_target(fx::target_name(target), back));
    EXPECT_EQ(back, target);
  }
  fx::Target t;
  EXPECT_FALSE(fx::parse_target("glsl120", t));
}

TEST(Targets, AStageFromTheCacheHasNoSpirvToCrossCompile) {
  fx::StageProgram cached;  // what the cache hands back: GLSL, reflection, no SPIR-V
  cached.glsl = "#version 450\nvoid main() {}\n";
  std::string error;
  EXPECT_FALSE(fx::cross_compile(cached, fx::Target::Msl, error));
  EXPECT_NE(error.find("cache"), std::string::npos) << error;
  EXPECT_TRUE(fx::cross_compile(cached, fx::Target::Glsl450, error));
}

}  // namespace
