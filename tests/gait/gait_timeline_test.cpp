#include "dogwalk/gait/gait_timeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "gait/gait_test_util.h"

namespace dogwalk {
namespace {

using testing::Curve;
using testing::DefaultParams;
using testing::Timeline;

using testing::kLegs;

// Lift-off times of a leg (swing starts) in [from_s, to_s); with
// `on_clock`, only the gait's own, not the extra steps the travel cap forces.
std::vector<double> LiftOffs(const GaitTimeline& tl, Leg leg, double from_s, double to_s,
                             bool on_clock = false) {
  std::vector<double> out;
  for (const LegSegment& s : tl.segments(leg)) {
    if (on_clock && s.extra) continue;
    if (!s.stance && s.start_s >= from_s && s.start_s < to_s) out.push_back(s.start_s);
  }
  return out;
}

int PawsDown(const GaitSample& s) {
  int n = 0;
  for (const LegState& l : s.legs) n += l.stance ? 1 : 0;
  return n;
}

// --- Steady gaits -----------------------------------------------------------

struct SteadyCase {
  Gait gait;
  // Footfall (touch-down) order starting from LF, as dog-locomotion.md gives it.
  std::array<Leg, kLegCount> order_from_lf;
};

class SteadyGait : public ::testing::TestWithParam<SteadyCase> {};

TEST_P(SteadyGait, TimingOffsetsAndFootfallOrderAtTheReferenceSpeed) {
  const GaitParams& p = DefaultParams();
  const GaitTiming& t = p[GetParam().gait];
  const double v = t.reference_speed_mps;
  const GaitTimeline tl = Timeline(Curve({{0.0, v}}), 30.0);
  ASSERT_EQ(tl.intervals().back().gait, GetParam().gait);
  ASSERT_FALSE(tl.intervals().back().connecting);
  ASSERT_LT(tl.intervals().back().start_s, 10.0);
  const double period_s = t.PeriodS(v);

  // Swing and stance of every leg after settling are the model's.
  for (Leg leg : kLegs) {
    for (const LegSegment& s : tl.segments(leg)) {
      if (s.start_s < 10.0 || s.end_s > 29.0) continue;
      EXPECT_NEAR(s.end_s - s.start_s, s.stance ? t.StanceS(v) : t.swing_s, 1e-3);
    }
  }
  // Lift-off offsets relative to LF, as fractions of the period.
  const double lf = LiftOffs(tl, Leg::kLF, 20.0, 30.0).front();
  for (Leg leg : kLegs) {
    const double lift = LiftOffs(tl, leg, lf, 30.0).front();
    const double offset = (lift - lf) / period_s;
    EXPECT_NEAR(offset, t.lift_off_phase[static_cast<int>(leg)], 2e-3) << LegName(leg);
  }
  // Footfall order: touch-downs after LF's, sorted by time.
  std::vector<std::pair<double, Leg>> downs;
  const double lf_down = lf + t.swing_s;
  for (Leg leg : kLegs) {
    for (const LegSegment& s : tl.segments(leg)) {
      if (s.stance && s.start_s >= lf_down - 1e-9) {
        downs.push_back({s.start_s, leg});
        break;
      }
    }
  }
  std::sort(downs.begin(), downs.end());
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_EQ(LegName(downs[i].second), LegName(GetParam().order_from_lf[i])) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Gaits, SteadyGait,
    ::testing::Values(
        // Lateral sequence LH -> LF -> RH -> RF.
        SteadyCase{Gait::kWalk, {Leg::kLF, Leg::kRH, Leg::kRF, Leg::kLH}},
        // Diagonal pairs: LF then RH nearly together, then RF then LH.
        SteadyCase{Gait::kTrot, {Leg::kLF, Leg::kRH, Leg::kRF, Leg::kLH}},
        // Rotary: RH -> LH -> LF -> RF.
        SteadyCase{Gait::kGallop, {Leg::kLF, Leg::kRF, Leg::kRH, Leg::kLH}}),
    [](const auto& info) { return std::string(GaitName(info.param.gait)); });

TEST(GaitTimeline, SwingIsTheSameAtEverySpeedOfAGait) {
  const GaitParams& p = DefaultParams();
  // A slow ramp through the whole trot band.
  const GaitTimeline tl = Timeline(Curve({{0.0, 1.5}, {20.0, 2.9}}), 20.0);
  int swings = 0;
  for (Leg leg : kLegs) {
    for (const LegSegment& s : tl.segments(leg)) {
      if (s.stance || s.curve_gait != Gait::kTrot) continue;
      EXPECT_NEAR(s.end_s - s.start_s, p[Gait::kTrot].swing_s, 1e-12);
      ++swings;
    }
  }
  EXPECT_GT(swings, 100);
}

TEST(GaitTimeline, StanceFollowsSpeedInsideAGait) {
  const GaitParams& p = DefaultParams();
  const GaitTimeline slow = Timeline(Curve({{0.0, 1.5}}), 10.0);
  const GaitTimeline fast = Timeline(Curve({{0.0, 2.8}}), 10.0);
  auto last_stance = [](const GaitTimeline& tl) {
    const auto& segs = tl.segments(Leg::kLF);
    for (size_t i = segs.size(); i-- > 0;) {
      const LegSegment s = segs[i];
      if (s.stance && !std::isinf(s.end_s) && s.start_s < 9.0) return s.end_s - s.start_s;
    }
    return 0.0;
  };
  EXPECT_NEAR(last_stance(slow), p[Gait::kTrot].StanceS(1.5), 1e-3);
  EXPECT_NEAR(last_stance(fast), p[Gait::kTrot].StanceS(2.8), 1e-3);
}

TEST(GaitTimeline, PhaseIsIntegratedNotTimeModPeriod) {
  // Speed ramps inside the walk; t mod T(v) would jump, the phase must not.
  const GaitTimeline tl = Timeline(Curve({{0.0, 0.5}, {10.0, 1.3}}), 10.0);
  double previous = tl.At(3.0).legs[0].phase;
  for (double t = 3.0005; t < 9.0; t += 0.0005) {
    const GaitSample s = tl.At(t);
    const double phase = s.legs[0].phase;
    const bool lifted = s.legs[0].segment_start_s > t - 0.0005 && !s.legs[0].stance;
    if (!lifted) {
      EXPECT_NEAR(phase, previous, 0.02) << t;
    }
    previous = phase;
  }
}

// --- Starting, stopping, hysteresis, change of mind --------------------------

TEST(GaitTimeline, StartingFromAStandLiftsLeftForeFirst) {
  const GaitTimeline tl = Timeline(Curve({{0.0, 0.0}, {1.0, 0.0}, {3.0, 0.9}}), 8.0);
  ASSERT_GE(tl.intervals().size(), 3u);
  EXPECT_EQ(tl.intervals()[0].gait, Gait::kStand);
  const GaitInterval& start = tl.intervals()[1];
  EXPECT_TRUE(start.connecting);
  EXPECT_EQ(start.from_gait, Gait::kStand);
  EXPECT_EQ(start.gait, Gait::kWalk);
  const double first = LiftOffs(tl, Leg::kLF, 0, 8).front();
  EXPECT_NEAR(first, start.start_s, GaitTimeline::kStepS);
  for (Leg leg : {Leg::kRF, Leg::kLH, Leg::kRH}) {
    EXPECT_GT(LiftOffs(tl, leg, 0, 8).front(), first);
  }
}

TEST(GaitTimeline, StoppingFinishesEverySwingAndStandsOnFourPaws) {
  const GaitParams& p = DefaultParams();
  for (double speed : {0.9, 2.4, 6.5}) {
    SCOPED_TRACE(speed);
    // Hold the speed, then drop to zero at once at t = 6.
    const GaitTimeline tl = Timeline(Curve({{0.0, speed}, {6.0, 0.0}}, Segment::kHold), 9.0);
    const GaitInterval& last = tl.intervals().back();
    EXPECT_EQ(last.gait, Gait::kStand);
    EXPECT_FALSE(last.connecting);
    EXPECT_LE(last.start_s - 6.0, p.StopBoundS(tl.speed(), 6.0) + 1e-9);
    for (double t = last.start_s; t < 9.0; t += 0.01) {
      const GaitSample s = tl.At(t);
      EXPECT_EQ(PawsDown(s), 4) << t;
      for (const LegState& l : s.legs) {
        EXPECT_EQ(l.curve_gait, Gait::kStand);
      }
    }
    // Every swing in progress at t = 6 ran its full length.
    for (Leg leg : kLegs) {
      for (const LegSegment& s : tl.segments(leg)) {
        if (!s.stance) {
          EXPECT_NEAR(s.end_s - s.start_s, p[s.curve_gait].swing_s, 1e-12);
        }
      }
    }
  }
}

TEST(GaitTimeline, ASpeedHoveringAtABoundaryDoesNotChatter) {
  const GaitParams& p = DefaultParams();
  const double up = p.UpSpeedMps(Gait::kWalk);
  // 0.05 m/s either side of walk -> trot, flipping every 0.1 s for 20 s.
  std::vector<SpeedKey> keys{{0.0, 1.0, Segment::kLinear, {}}, {2.0, up - 0.05, Segment::kLinear, {}}};
  for (int i = 1; i <= 200; ++i) {
    keys.push_back({2.0 + 0.1 * i, up + (i % 2 == 1 ? 0.05 : -0.05), Segment::kLinear, {}});
  }
  const GaitTimeline tl(p, SpeedCurve(keys), 22.0);
  int changes = 0;
  for (const GaitInterval& g : tl.intervals()) changes += g.connecting ? 1 : 0;
  EXPECT_EQ(changes, 2);  // stand -> walk, then walk -> trot once
  EXPECT_EQ(tl.intervals().back().gait, Gait::kTrot);
}

TEST(GaitTimeline, AChangeOfMindMidTransitionHeadsBack) {
  // Walk, a sudden step up to trot speed, and straight back 0.1 s later.
  const GaitTimeline tl =
      Timeline(Curve({{0.0, 0.9}, {5.0, 1.6}, {5.1, 0.9}}, Segment::kHold), 10.0);
  bool found = false;
  const auto& in = tl.intervals();
  for (size_t i = 1; i < in.size(); ++i) {
    if (in[i - 1].connecting && in[i - 1].gait == Gait::kTrot && in[i].connecting &&
        in[i].gait == Gait::kWalk && in[i].from_gait == Gait::kTrot) {
      found = true;
      EXPECT_NEAR(in[i].start_s, 5.1, GaitTimeline::kStepS);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(in.back().gait, Gait::kWalk);
  EXPECT_FALSE(in.back().connecting);
}

// --- Invariants over randomized speed scripts --------------------------------

// A random script: keys every 0.3-3 s, speeds over the whole range with
// stops, every segment kind.
SpeedCurve RandomCurve(uint32_t seed, double duration_s, double top_mps) {
  std::mt19937 rng(seed);
  auto uniform = [&] { return static_cast<double>(rng()) / 4294967296.0; };
  std::vector<SpeedKey> keys;
  double t = 0;
  while (t <= duration_s) {
    double v = 0;
    const double pick = uniform();
    if (pick < 0.15) {
      v = 0;
    } else if (pick < 0.45) {
      v = 1.8 * uniform();
    } else {
      v = top_mps * uniform();
    }
    const Segment seg = static_cast<Segment>(rng() % 3);
    keys.push_back({t, v, seg, {}});
    t += 0.3 + 2.7 * uniform();
  }
  return SpeedCurve(keys);
}

struct Checker {
  const GaitParams& p;
  const GaitTimeline& tl;

  void SegmentsAreContiguousAndSwingsExact() const {
    for (Leg leg : kLegs) {
      const auto& segs = tl.segments(leg);
      for (size_t k = 0; k < segs.size(); ++k) {
        const LegSegment& s = segs[k];
        if (k + 1 < segs.size()) {
          ASSERT_EQ(s.end_s, segs[k + 1].start_s) << LegName(leg) << " " << k;
          // A swing is always followed by a stance: it is never cut or joined.
          if (!s.stance) {
            ASSERT_TRUE(segs[k + 1].stance);
          }
        }
        if (!s.stance) {
          ASSERT_NE(s.curve_gait, Gait::kStand);
          ASSERT_NEAR(s.end_s - s.start_s, p[s.curve_gait].swing_s, 1e-12) << s.start_s;
        } else if (k + 1 < segs.size() && !segs[k + 1].stance) {
          // A paw that landed stays down at least min_stance_s (a stop's stand
          // continues the stance it splits; the stand at t = 0 never landed).
          size_t first = k;
          while (first > 0 && segs[first - 1].stance) --first;
          if (segs[first].start_s > 0) {
            ASSERT_GE(s.end_s - segs[first].start_s, p.min_stance_s - 1e-12)
                << LegName(leg) << s.start_s;
          }
        }
      }
    }
  }

  void EveryLegEntersANewGaitAtSwingStart() const {
    const auto& in = tl.intervals();
    for (size_t i = 0; i < in.size(); ++i) {
      const GaitInterval& g = in[i];
      if (g.end_s > tl.duration_s()) break;
      for (Leg leg : kLegs) {
        for (const LegSegment& s : tl.segments(leg)) {
          if (s.stance || s.start_s < g.start_s || s.start_s >= g.end_s) continue;
          // Inside an interval, swings only start in the gait being moved in;
          // while stopping, only extra steps, in the gait last moved in.
          if (g.gait == Gait::kStand) {
            ASSERT_TRUE(g.connecting && s.extra) << g.start_s << " " << LegName(leg);
          } else {
            ASSERT_EQ(s.curve_gait, g.gait) << g.start_s << " " << LegName(leg);
          }
        }
      }
      // The length bound holds for every connecting state, finished or not.
      if (g.connecting) {
        const double bound_s = g.gait == Gait::kStand ? p.StopBoundS(tl.speed(), g.start_s)
                                                      : p.TransitionBoundS(g.gait);
        ASSERT_LE(g.end_s - g.start_s, bound_s)
            << g.start_s << " " << GaitName(g.from_gait) << " -> " << GaitName(g.gait);
      }
      const bool finished =
          i + 1 < in.size() && !in[i + 1].connecting && in[i + 1].gait == g.gait;
      if (!g.connecting || g.gait == Gait::kStand || !finished) continue;
      // A finished connecting state ends at the last leg's first swing in the
      // new gait (on its clock: extra steps come before), and every leg has
      // started one by then.
      double last_entry = -1;
      for (Leg leg : kLegs) {
        const auto lifts = LiftOffs(tl, leg, g.start_s, g.end_s + 1e-12, /*on_clock=*/true);
        ASSERT_FALSE(lifts.empty()) << g.start_s << " " << LegName(leg);
        last_entry = std::max(last_entry, lifts.front());
      }
      ASSERT_EQ(last_entry, g.end_s);
    }
  }

  void PawsPhasesAndStands() const {
    const double dt = 0.001;
    GaitSample prev = tl.At(0);
    int stretch_down = 2;  // paws-down floor reached in the current interval
    double interval_start = 0;
    for (double t = dt; t < tl.duration_s(); t += dt) {
      const GaitSample s = tl.At(t);
      const int down = PawsDown(s);
      const auto& in = tl.intervals();
      const auto it = std::prev(std::upper_bound(
          in.begin(), in.end(), t, [](double x, const GaitInterval& v) { return x < v.start_s; }));
      const GaitInterval& g = *it;
      auto steady_slow = [](const GaitInterval& v) {
        return !v.connecting && (v.gait == Gait::kWalk || v.gait == Gait::kStand);
      };
      if (g.start_s != interval_start) {
        interval_start = g.start_s;
        stretch_down = 0;
      }
      if (down >= 2) stretch_down = 2;
      const bool slow = g.gait == Gait::kWalk || g.gait == Gait::kStand;
      // Steady walk or stand, or leaving one for the other.
      const bool from_slow = it != in.begin() && steady_slow(*std::prev(it));
      if (slow && (!g.connecting || from_slow)) {
        ASSERT_GE(down, 2) << t;
      }
      // Connecting into a walk or stand from a fast gait: once two paws are
      // down, no lift-off takes the dog below two again.
      if (slow && stretch_down == 2) {
        ASSERT_GE(down, 2) << t;
      }
      if (g.gait == Gait::kStand && !g.connecting) {
        ASSERT_EQ(down, 4) << t;
      }
      for (int i = 0; i < kLegCount; ++i) {
        const LegState& a = prev.legs[i];
        const LegState& b = s.legs[i];
        ASSERT_GE(b.phase, 0.0);
        ASSERT_LE(b.phase, 1.0);
        const bool lifted = !b.stance && b.segment_start_s > t - dt;
        if (!lifted) {
          // Continuous and never backwards between lift-offs.
          ASSERT_GE(b.phase, a.phase - 1e-9) << t << " leg " << i;
          ASSERT_LE(b.phase - a.phase, 0.05) << t << " leg " << i;
        }
        ASSERT_GE(b.u, 0.0);
        ASSERT_LE(b.u, 1.0);
      }
      prev = s;
    }
  }
};

TEST(GaitTimeline, InvariantsHoldOverRandomizedScripts) {
  const GaitParams& p = DefaultParams();
  int connecting = 0;
  std::array<std::array<int, kGaitCount>, kGaitCount> seen{};
  for (uint32_t seed = 1; seed <= 40; ++seed) {
    SCOPED_TRACE(seed);
    const double duration_s = 30.0;
    const GaitTimeline tl(p, RandomCurve(seed, duration_s, p.top_speed_mps), duration_s);
    const Checker check{p, tl};
    check.SegmentsAreContiguousAndSwingsExact();
    check.EveryLegEntersANewGaitAtSwingStart();
    check.PawsPhasesAndStands();
    if (HasFatalFailure()) return;
    for (const GaitInterval& g : tl.intervals()) {
      if (!g.connecting) continue;
      ++connecting;
      ++seen[static_cast<int>(g.from_gait)][static_cast<int>(g.gait)];
    }
  }
  // The scripts exercised every kind of transition, both ways.
  for (int a = 0; a < kGaitCount; ++a) {
    for (int b = 0; b < kGaitCount; ++b) {
      if (a != b) {
        EXPECT_GT(seen[a][b], 0) << a << "->" << b;
      }
    }
  }
  EXPECT_GT(connecting, 200);
}

TEST(GaitTimeline, StaysSmallForAnHourLongScript) {
  const GaitParams& p = DefaultParams();
  const GaitTimeline tl(p, RandomCurve(7, 3600.0, p.top_speed_mps), 3600.0);
  // A segment is its start, one phase and one byte (17 bytes), and vectors
  // grow to at most twice what they hold.
  size_t segments = 0;
  for (int i = 0; i < kLegCount; ++i) segments += tl.segments(static_cast<Leg>(i)).size();
  EXPECT_GT(segments, 40000u);  // an hour of steps
  EXPECT_LE(tl.MemoryBytes(), 2 * (17 * segments + tl.intervals().size() * sizeof(GaitInterval)));
  EXPECT_LT(tl.MemoryBytes(), 4u << 20);
}

TEST(GaitTimeline, FormatListsEveryInterval) {
  const GaitTimeline tl = Timeline(Curve({{0.0, 0.0}, {1.0, 0.0}, {3.0, 0.9}}), 8.0);
  const std::string text = FormatGaitTimeline(tl);
  EXPECT_EQ(text.substr(0, 30), "   0.000 -    1.222 s  stand\n ");
  EXPECT_NE(text.find("stand -> walk (connecting)"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 14), "8.000 s  walk\n");
}

}  // namespace
}  // namespace dogwalk
