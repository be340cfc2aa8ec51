// Parsing cost of big scripts and frame selections. Run:
//   build/script_parse_bench
#include <benchmark/benchmark.h>

#include <string>

#include "dogwalk/script/frame_selection.h"
#include "dogwalk/script/script.h"

namespace {

std::string Keyframes(int count) {
  std::string text = "fps 30\n";
  for (int i = 0; i < count; ++i) {
    text += std::to_string(i) + "ms " + std::to_string(i % 7) + (i % 3 == 0 ? " ease\n" : "\n");
  }
  return text;
}

void BM_ParseScript(benchmark::State& state) {
  const std::string text = Keyframes(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    dogwalk::Script script = dogwalk::ParseScript(text, "bench.txt");
    benchmark::DoNotOptimize(script.keys.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_ParseScript)->RangeMultiplier(100)->Range(100, 1'000'000)->Unit(benchmark::kMillisecond);

void BM_FrameSelection(benchmark::State& state) {
  const long long frames = state.range(0);
  for (auto _ : state) {
    auto selected = dogwalk::ParseFrameSelection("0-99999999x2, 1-99999999x2, 5", frames);
    benchmark::DoNotOptimize(selected.data());
  }
  state.SetItemsProcessed(state.iterations() * frames);
}
BENCHMARK(BM_FrameSelection)->Arg(480)->Arg(1'000'000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
