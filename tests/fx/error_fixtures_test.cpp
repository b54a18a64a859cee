#include <algorithm>
// Malformed-input fixtures: each tests/fx/errors/*.fx carries its expected diagnostics on the
// offending lines, as `// expected-error {{text}}` (this line) or `// expected-error@+N {{text}}`
// / `@-N` (N lines below / above); `expected-warning` likewise; and in included files too.
// Every error must be expected and every expectation met: file, line and message text.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "fixtures.h"
#include "fx/effect_compiler.h"

namespace {

struct Expectation {
  std::string file;
  uint32_t line;
  fx::Severity severity;
  std::string text;
  bool met = false;
};

std::vector<Expectation> expectations_in(const std::string& path, const std::string& text) {
  static const std::regex kExpect(R"(expected-(error|warning)(@([+-]?)(\d+))?\s*\{\{(.*?)\}\})");
  std::vector<Expectation> out;
  std::istringstream in(text);
  std::string line;
  for (uint32_t n = 1; std::getline(in, line); ++n) {
    for (std::sregex_iterator it(line.begin(), line.end(), kExpect), end; it != end; ++it) {
      const std::smatch& m = *it;
      uint32_t target = n;
      if (m[2].matched) {
        uint32_t k = uint32_t(std::stoul(m[4]));
        target = m[3] == "+" ? n + k : m[3] == "-" ? n - k : k;
      }
      out.push_back({path, target, m[1] == "error" ? fx::Severity::Error : fx::Severity::Warning,
                     m[5], false});
    }
  }
  return out;
}

class ErrorFixture : public ::testing::TestWithParam<std::string> {};

TEST_P(ErrorFixture, ReportsExactlyTheExpectedDiagnostics) {
  fx::CompileOptions options;
  options.translate.use_cache = false;
  auto result = fx::compile_effect_file(GetParam(), options);
  std::vector<Expectation> expected;
  for (size_t i = 0; i < result->sources.size(); ++i) {
    const fx::SourceFile& f = result->sources.file(uint32_t(i));
    auto e = expectations_in(f.path, f.text);
    expected.insert(expected.end(), e.begin(), e.end());
  }
  ASSERT_FALSE(expected.empty()) << "fixture has no expected-error comments";
  // A fixture that expects only warnings is one fxc accepts: it must compile.
  bool expects_error = std::any_of(expected.begin(), expected.end(), [](const Expectation& e) {
    return e.severity == fx::Severity::Error;
  });
  if (expects_error)
    ASSERT_FALSE(result->ok()) << "a malformed fixture compiled cleanly";
  else
    ASSERT_TRUE(result->ok()) << result->format_diagnostics();
  std::string all = result->format_diagnostics();
  for (const fx::Diagnostic& d : result->diagnostics.list()) {
    if (d.severity == fx::Severity::Note) continue;
    std::string file = d.loc.valid() ? result->sources.file(d.loc.file).path : "";
    EXPECT_TRUE(d.loc.valid()) << "diagnostic without a location: " << d.message;
    EXPECT_GE(d.loc.col, 1u) << d.message;
    bool matched = false;
    for (Expectation& e : expected) {
      if (e.met || e.severity != d.severity || e.file != file || e.line != d.loc.line) continue;
      if (d.message.find(e.text) == std::string::npos) continue;
      e.met = matched = true;
      break;
    }
    EXPECT_TRUE(matched) << "unexpected diagnostic:\n"
                         << fx::Diagnostics::format_one(d, &result->sources, true);
  }
  for (const Expectation& e : expected)
    EXPECT_TRUE(e.met) << "expected at " << e.file << ":" << e.line << ": {{" << e.text
                       << "}}\nactual:\n"
                       << all;
}

std::vector<std::string> fixtures() {
  return fx9_test::list_files(fx9_test::source_path("tests/fx/errors"), ".fx");
}

INSTANTIATE_TEST_SUITE_P(All, ErrorFixture, ::testing::ValuesIn(fixtures()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           std::string name =
                               std::filesystem::path(param_info.param).stem().string();
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(ErrorFixtures, ThereAreAtLeastThirty) {
  EXPECT_GE(fixtures().size(), 30u);
}

}  // namespace
