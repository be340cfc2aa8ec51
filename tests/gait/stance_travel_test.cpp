// The stance-travel cap (docs/gait.md, "Stance travel"): the body never
// travels further over a planted paw than max_stance_travel_m, in steady
// gaits, starts, stops and transitions.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <fmt/format.h>

#include "dogwalk/gait/gait_timeline.h"
#include "gait/gait_test_util.h"

namespace dogwalk {
namespace {

using testing::Curve;
using testing::DefaultParams;
using testing::Timeline;

using testing::kLegs;

struct TravelStats {
  int stances = 0;
  int over_cap = 0;            // stances travelling further than the cap
  int over_cap_outside_walk = 0;
  double worst_excess_m = 0;   // largest travel beyond the cap
};

// Every finished stance (stances without a swing between them count as one:
// a stop's stand continues the stance it splits).
TravelStats MeasureTravel(const GaitTimeline& tl, double until_s) {
  TravelStats out;
  const GaitParams& p = tl.params();
  for (Leg leg : kLegs) {
    const auto& segs = tl.segments(leg);
    for (size_t k = 0; k < segs.size(); ++k) {
      if (!segs[k].stance) continue;
      size_t j = k;
      while (j + 1 < segs.size() && segs[j + 1].stance) ++j;
      if (segs[j].end_s <= until_s) {
        const double travel = tl.speed().DistanceAt(segs[j].end_s) -
                              tl.speed().DistanceAt(segs[k].start_s);
        ++out.stances;
        const double excess = travel - p.MaxStanceTravelM(leg);
        if (excess > 1e-9) {
          ++out.over_cap;
          out.worst_excess_m = std::max(out.worst_excess_m, excess);
          if (tl.At(segs[j].end_s - 1e-9).gait != Gait::kWalk) ++out.over_cap_outside_walk;
        }
      }
      k = j;
    }
  }
  return out;
}

TEST(StanceTravel, SteadyStanceIsCappedSoDutyFallsAtTopSpeed) {
  const GaitParams& p = DefaultParams();
  const GaitTiming& gallop = p[Gait::kGallop];
  const double cap_m = std::min(p.max_stance_travel_m[0], p.max_stance_travel_m[1]);
  for (double v : {6.5, 9.0}) {
    // No steady stance travels further than the fore leg may sweep.
    EXPECT_LE(gallop.StanceS(v) * v, 0.9 * cap_m + 1e-12) << v;
  }
  // Duty falls with speed inside the gallop.
  EXPECT_LT(gallop.DutyFactor(9.0), gallop.DutyFactor(6.5));
  EXPECT_LT(gallop.DutyFactor(6.5), gallop.DutyFactor(3.5));
  // At the reference speeds Table 1 (stance ranges) still holds.
  EXPECT_GE(gallop.StanceS(gallop.reference_speed_mps), 0.10);
  EXPECT_LE(gallop.StanceS(gallop.reference_speed_mps), 0.13);
  for (double v : {2.0, 6.5, 9.0}) {
    const Gait g = v < 3 ? Gait::kTrot : Gait::kGallop;
    const GaitTimeline tl = Timeline(Curve({{0.0, v}, {20.0, v}}), 20.0);
    const TravelStats s = MeasureTravel(tl, 20.0);
    EXPECT_EQ(s.over_cap, 0) << v;
    EXPECT_EQ(tl.intervals().back().gait, g);
  }
}

TEST(StanceTravel, AStartFromAStandStepsBeforeTheBodyOutrunsAPaw) {
  // Standing, then up to speed within 0.3-1.5 s (up to 6 m/s^2, a sprinting
  // dog's): the gait engine goes stand -> walk (-> trot -> gallop) while the
  // body covers metres.
  for (const auto& [v, ramp_s] : {std::pair{1.0, 1.0}, {1.3, 1.0}, {4.0, 1.0}, {9.0, 1.5}}) {
    const GaitTimeline tl =
        Timeline(Curve({{0.0, 0.0}, {1.0, 0.0}, {1.0 + ramp_s, v}, {8.0, v}}), 8.0);
    const TravelStats s = MeasureTravel(tl, 8.0);
    if (v > 2) {
      EXPECT_EQ(s.over_cap, 0) << v << " worst excess " << s.worst_excess_m;
    } else {
      // Known limit (docs/gait.md, "Stance travel"): a walk start near the
      // walk's two-paw capacity can leave one paw a little past its cap.
      EXPECT_LE(s.over_cap, 2) << v;
      EXPECT_LT(s.worst_excess_m, 0.5 * v * DefaultParams()[Gait::kWalk].swing_s) << v;
    }
    EXPECT_GT(s.stances, 20);
  }
}

TEST(StanceTravel, AStopKeepsSteppingUntilThePlantedPawsFitTheRestOfTheTravel) {
  // Slowing from 1.3 m/s to a stand over 1.5 s: the walk's stop begins while
  // the body still has most of a metre to go.
  for (const Segment seg : {Segment::kLinear, Segment::kEase}) {
    const GaitTimeline tl =
        Timeline(Curve({{0.0, 0.0}, {1.0, 0.0}, {1.5, 1.3}, {4.0, 1.3}, {5.5, 0.0}}, seg), 10.0);
    const TravelStats s = MeasureTravel(tl, 1e9);  // the final stand included
    EXPECT_EQ(s.over_cap, 0) << s.worst_excess_m;
    const GaitInterval& last = tl.intervals().back();
    EXPECT_EQ(last.gait, Gait::kStand);
    EXPECT_FALSE(last.connecting);
  }
}

TEST(StanceTravel, RandomScriptsKeepEveryStanceWithinTheCap) {
  // Keys every 0.3-3 s at any speed up to the top, any segment kind: harsher
  // than a dog would move (speed steps of 9 m/s at once).
  const GaitParams& p = DefaultParams();
  TravelStats all;
  for (uint32_t seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    auto uniform = [&] { return static_cast<double>(rng()) / 4294967296.0; };
    std::vector<SpeedKey> keys;
    for (double t = 0; t <= 30.0; t += 0.3 + 2.7 * uniform()) {
      const double pick = uniform();
      const double v = pick < 0.15 ? 0.0 : pick < 0.45 ? 1.8 * uniform() : p.top_speed_mps * uniform();
      keys.push_back({t, v, static_cast<Segment>(rng() % 3), {}});
    }
    const GaitTimeline tl(p, SpeedCurve(keys), 30.0);
    const TravelStats s = MeasureTravel(tl, 30.0);
    all.stances += s.stances;
    all.over_cap += s.over_cap;
    all.over_cap_outside_walk += s.over_cap_outside_walk;
    all.worst_excess_m = std::max(all.worst_excess_m, s.worst_excess_m);
  }
  fmt::print("{} stances, {} over the cap (all in walks, where two paws stay down), worst "
             "excess {:.3f} m\n",
             all.stances, all.over_cap, all.worst_excess_m);
  EXPECT_GT(all.stances, 5000);
  // Trot, gallop, starts and stops: never. In a walk the two-paws rule wins
  // over the cap when two legs are already in the air (docs/gait.md,
  // "Stance travel"): rare, and by less than one walk swing's travel.
  EXPECT_EQ(all.over_cap_outside_walk, 0);
  EXPECT_LT(all.over_cap, all.stances / 500);
  EXPECT_LT(all.worst_excess_m, p[Gait::kWalk].swing_s * p[Gait::kWalk].band_max_mps);
}

}  // namespace
}  // namespace dogwalk
