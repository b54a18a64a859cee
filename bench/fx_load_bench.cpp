// Cold and cached load times of every effect in effects/: preprocess, parse, validate and
// translate every pass. "cold" clears the stage cache before each load (glslang and
// SPIRV-Cross run for every stage); "cached" loads an effect whose stages are already cached.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

#include "fx/effect_compiler.h"

namespace {

void load(benchmark::State& state, const std::string& path, bool cached) {
  fx::CompileOptions options;
  options.preprocess.include_dirs = {std::string(FX9_SOURCE_DIR) + "/effects"};
  if (cached) fx::compile_effect_file(path, options);
  size_t passes = 0;
  for (auto _ : state) {
    if (!cached) {
      state.PauseTiming();
      fx::clear_translation_cache();
      state.ResumeTiming();
    }
    auto result = fx::compile_effect_file(path, options);
    if (!result->ok()) {
      state.SkipWithError(result->format_diagnostics().c_str());
      return;
    }
    passes = 0;
    for (const auto& t : result->techniques) passes += t.passes.size();
    benchmark::DoNotOptimize(result);
  }
  state.counters["passes"] = double(passes);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(FX9_SOURCE_DIR) + "/effects"))
    if (e.path().extension() == ".fx") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (const std::string& f : files) {
    std::string name = std::filesystem::path(f).filename().string();
    benchmark::RegisterBenchmark(("load_cold/" + name).c_str(), [f](benchmark::State& s) {
      load(s, f, false);
    })->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("load_cached/" + name).c_str(), [f](benchmark::State& s) {
      load(s, f, true);
    })->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
