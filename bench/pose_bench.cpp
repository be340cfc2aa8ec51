// Full pose evaluation (gait lookup, curves, IK, trunk, FK) per frame.
//   build/pose_bench --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <string>

#include "demo_animation.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/dog_model.h"
#include "dogwalk/script/script.h"

namespace dogwalk {
namespace {

// Evaluates the animation's frames in turn, one a benchmark iteration.
void EvaluateFramesInTurn(benchmark::State& state, const Animation& a) {
  MotionFrame frame;
  long long k = 0;
  for (auto _ : state) {
    a.Evaluate(a.FrameTimeS(k++ % a.FrameCount()), frame);
    benchmark::DoNotOptimize(frame.world_m[0]);
  }
  state.SetItemsProcessed(state.iterations());
}

// The demo script's 480 frames in turn (stand, walk, trot, gallop, transitions).
void BM_PoseEvaluate(benchmark::State& state) { EvaluateFramesInTurn(state, DemoAnimation()); }
BENCHMARK(BM_PoseEvaluate);

// The same through PoseAt (one allocation for the returned Pose).
void BM_PoseAt(benchmark::State& state) {
  const Animation& a = DemoAnimation();
  long long k = 0;
  for (auto _ : state) {
    Pose p = a.PoseAt(k++ % a.FrameCount());
    benchmark::DoNotOptimize(p.world_m.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseAt);

// A turning script (scenes/figure-eight.txt, 390 frames): the same
// evaluation plus the map onto the path (motion/path.h).
void BM_PoseEvaluateTurning(benchmark::State& state) {
  static const Animation a = [] {
    const std::string path = DOGWALK_SOURCE_DIR "/scenes/figure-eight.txt";
    return Animation::Load(ParseScript(ReadTextFile(path), path));
  }();
  EvaluateFramesInTurn(state, a);
}
BENCHMARK(BM_PoseEvaluateTurning);

// The same frames posed in path coordinates only (DogModel::Evaluate, no map
// onto the path): BM_PoseEvaluateTurning less this is the map's cost.
void BM_PoseEvaluateTurningUnmapped(benchmark::State& state) {
  static const Animation a = [] {
    const std::string path = DOGWALK_SOURCE_DIR "/scenes/figure-eight.txt";
    return Animation::Load(ParseScript(ReadTextFile(path), path));
  }();
  MotionFrame frame;
  long long k = 0;
  for (auto _ : state) {
    a.body().Evaluate(a.timeline(), a.speed(), a.track(), a.FrameTimeS(k++ % a.FrameCount()), frame);
    benchmark::DoNotOptimize(frame.world_m[0]);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseEvaluateTurningUnmapped);

}  // namespace
}  // namespace dogwalk

BENCHMARK_MAIN();
