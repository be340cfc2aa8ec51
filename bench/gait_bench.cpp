// Gait evaluation speed: GaitTimeline::At over consecutive frames (what
// render and trace do), and building the timeline. Run:
//   build/gait_bench --benchmark_counters_tabular=true
// frames/s is the `items_per_second` counter of BM_GaitAt.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "dogwalk/app/animation.h"
#include "dogwalk/gait/gait_params.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/dog.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk {
namespace {

const GaitParams& Params() {
  static const GaitParams params = LoadDog(DefaultDogPath()).gait;
  return params;
}

// A script of `duration_s` seconds whose speed changes every 1-5 s over the
// whole range: many connecting states, long per-leg tables.
SpeedCurve BusyCurve(double duration_s) {
  std::mt19937 rng(42);
  std::vector<SpeedKey> keys;
  for (double t = 0; t <= duration_s; t += 1.0 + 4.0 * (rng() / 4294967296.0)) {
    keys.push_back({t, 8.0 * (rng() / 4294967296.0), Segment::kEase, {}});
  }
  return SpeedCurve(keys);
}

void BM_GaitAt(benchmark::State& state) {
  const double duration_s = static_cast<double>(state.range(0));
  const GaitTimeline timeline(Params(), BusyCurve(duration_s), duration_s);
  const long long frames = static_cast<long long>(duration_s * 30);
  long long frame = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(timeline.At(static_cast<double>(frame) / 30.0));
    if (++frame == frames) frame = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["table_kib"] = static_cast<double>(timeline.MemoryBytes()) / 1024.0;
}
BENCHMARK(BM_GaitAt)->Arg(60)->Arg(3600);

void BM_BuildTimeline(benchmark::State& state) {
  const double duration_s = static_cast<double>(state.range(0));
  const SpeedCurve curve = BusyCurve(duration_s);
  for (auto _ : state) {
    const GaitTimeline timeline(Params(), curve, duration_s);
    benchmark::DoNotOptimize(timeline.intervals().data());
  }
  // Script seconds simulated per second.
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetLabel("items = script seconds");
}
BENCHMARK(BM_BuildTimeline)->Arg(60)->Arg(3600)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dogwalk

BENCHMARK_MAIN();
