// Planted paws over randomized speed scripts (issue 4's targets): slide under
// 1 mm in every stance, no paw more than 1 mm below the ground, every swing clears.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "motion/motion_fixture.h"

namespace dogwalk::testing {
namespace {

TEST(PawContactTest, RandomScriptsKeepPawsPlantedAboveGroundAndSwingsClear) {
  static const DefaultDog dog;
  PawMeasures all;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const double duration_s = 10;
    const SpeedCurve speed(RandomKeys(seed, duration_s, dog.gait.top_speed_mps));
    const GaitTimeline timeline(dog.gait, speed, duration_s);
    PawMeasures m;
    MeasurePaws(dog.model, timeline, speed, duration_s, 32, m);
    fmt::print("seed {}: {} stances ({} slid 1 mm or more), {} swings, max slide {:.4f} mm, "
               "min paw y {:.4f} mm, lowest swing apex {:.1f} mm\n",
               seed, m.stances, m.slid_stances, m.swings, m.max_slide_m * 1e3,
               m.min_paw_y_m * 1e3, m.min_swing_peak_m * 1e3);
    all.slid_stances += m.slid_stances;
    all.max_slide_m = std::max(all.max_slide_m, m.max_slide_m);
    all.min_paw_y_m = std::min(all.min_paw_y_m, m.min_paw_y_m);
    all.min_swing_peak_m = std::min(all.min_swing_peak_m, m.min_swing_peak_m);
    all.stances += m.stances;
    all.swings += m.swings;
  }
  fmt::print("all: {} stances ({} slid 1 mm or more), {} swings, max slide {:.4f} mm, min paw y "
             "{:.4f} mm, lowest swing apex {:.1f} mm\n",
             all.stances, all.slid_stances, all.swings, all.max_slide_m * 1e3, all.min_paw_y_m * 1e3,
             all.min_swing_peak_m * 1e3);
  EXPECT_GT(all.stances, 200);
  // Every stance, none excepted: the gait engine keeps each one's travel
  // within the leg's reach, so no paw is dragged.
  EXPECT_EQ(all.slid_stances, 0);
  EXPECT_LT(all.max_slide_m, 1e-3);
  EXPECT_GT(all.min_paw_y_m, -1e-3);
  EXPECT_GT(all.min_swing_peak_m, 0.01);
}

}  // namespace
}  // namespace dogwalk::testing
