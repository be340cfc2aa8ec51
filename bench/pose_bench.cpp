// Full pose evaluation (gait lookup, curves, IK, trunk, FK) per frame.
//   build/pose_bench --benchmark_min_time=1
#include <benchmark/benchmark.h>

#include <vector>

#include "dogwalk/app/animation.h"
#include "dogwalk/gait/gait_params.h"
#include "dogwalk/gait/gait_timeline.h"
#include "dogwalk/motion/dog.h"
#include "dogwalk/motion/dog_model.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk {
namespace {

struct Setup {
  GaitParams gait;
  DogModel model;
  SpeedCurve speed{{{0, 0, Segment::kLinear, {}},
                    {1, 0, Segment::kLinear, {}},
                    {2.5, 0.9, Segment::kLinear, {}},
                    {5, 0.9, Segment::kLinear, {}},
                    {6.5, 2.4, Segment::kLinear, {}},
                    {8.5, 2.4, Segment::kLinear, {}},
                    {9.5, 6.5, Segment::kLinear, {}},
                    {11.5, 6.5, Segment::kLinear, {}},
                    {12.5, 0.9, Segment::kLinear, {}},
                    {14, 0.9, Segment::kLinear, {}},
                    {15, 0, Segment::kLinear, {}}}};
  GaitTimeline* timeline = nullptr;
  Setup() {
    const Dog dog = LoadDog(DefaultDogPath());
    gait = dog.gait;
    model = dog.body;
    timeline = new GaitTimeline(gait, speed, 16.0);
  }
};

const Setup& Get() {
  static const Setup s;
  return s;
}

// The demo script's 480 frames in turn (stand, walk, trot, gallop, transitions).
void BM_PoseEvaluate(benchmark::State& state) {
  const Setup& s = Get();
  MotionFrame frame;
  long long k = 0;
  for (auto _ : state) {
    s.model.Evaluate(*s.timeline, s.speed, (k++ % 480) / 30.0, frame);
    benchmark::DoNotOptimize(frame.world_m[0]);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseEvaluate);

// The same through PoseAt (one allocation for the returned Pose).
void BM_PoseAt(benchmark::State& state) {
  const Setup& s = Get();
  long long k = 0;
  for (auto _ : state) {
    Pose p = s.model.PoseAt(*s.timeline, s.speed, (k++ % 480) / 30.0);
    benchmark::DoNotOptimize(p.world_m.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseAt);

}  // namespace
}  // namespace dogwalk

BENCHMARK_MAIN();
