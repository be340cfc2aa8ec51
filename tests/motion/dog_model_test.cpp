// The body in motion over the gait engine's timeline: smooth through
// connecting states, natural stand/start/stop, trunk/head/tail behaviour.
#include "dogwalk/motion/dog_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/motion/dog.h"

#include "motion/motion_fixture.h"
#include "motion/steady_gait.h"
#include "test_util.h"

namespace dogwalk::testing {
namespace {

// scenes/demo.txt: stand, walk, trot, gallop, walk, stop over 16 s.
std::vector<SpeedKey> DemoKeys() { return DemoScript().keys; }

struct MotionRun {
  const DefaultDog& dog;
  SpeedCurve speed;
  GaitTimeline timeline;
  BodyTrack track;
  MotionRun(const DefaultDog& d, std::vector<SpeedKey> keys, double duration_s)
      : dog(d),
        speed(std::move(keys)),
        timeline(d.gait, speed, duration_s),
        track(d.model.Simulate(timeline, speed, duration_s + 1)) {}
  MotionFrame At(double t) const {
    MotionFrame f;
    dog.model.Evaluate(timeline, speed, track, t, f);
    return f;
  }
};

const DefaultDog& Dog() {
  static const DefaultDog dog;
  return dog;
}

TEST(DogModelTest, TimelineSamplerLegAtAgreesWithTheTimeline) {
  const MotionRun run(Dog(), DemoKeys(), 16);
  const TimelineSampler sampler(run.timeline);
  for (double t = 0; t < 16; t += 0.0137) {
    const GaitSample s = run.timeline.At(t);
    for (int leg = 0; leg < kLegCount; ++leg) {
      const LegState a = sampler.LegAt(leg, t), b = s.legs[leg];
      EXPECT_EQ(a.stance, b.stance);
      EXPECT_EQ(a.u, b.u);
      EXPECT_EQ(a.segment_start_s, b.segment_start_s);
      EXPECT_EQ(a.segment_end_s, b.segment_end_s);
      EXPECT_EQ(a.curve_gait, b.curve_gait);
    }
  }
}

// Simulate looks up each stance leg's joint height and thrust in UnitTables:
// within 1e-9 of the functions themselves everywhere, so the trunk moves as
// with the exact values to round-off.
TEST(DogModelTest, UnitTableFollowsTheStanceHeightAndThrust) {
  const DefaultDog dog;
  const LegCurves& curves = dog.model.curves();
  for (int side = 0; side < 2; ++side) {
    const bool fore = side == 0;
    const auto& len = dog.model.proportions().leg_m[side];
    for (Gait gait : {Gait::kWalk, Gait::kTrot, Gait::kGallop}) {
      const double f = curves.SwingFraction(gait, fore);
      auto height = [&](double u, double& h, double& dh) {
        const auto a = curves.AnglesRad(gait, fore, true, u);
        h = dh = 0;
        for (int k = 0; k < kLegSegments; ++k) {
          h += len[k] * std::cos(a[k]);
          dh -= len[k] * std::sin(a[k]) * curves.Curve(gait, fore, k).Slope(f + (1 - f) * u) * (1 - f);
        }
      };
      const UnitTable table = UnitTable::Of(height);
      double worst = 0;
      for (int i = 0; i <= 100000; ++i) {
        double h = 0, dh = 0;
        height(i / 100000.0, h, dh);
        worst = std::max(worst, std::fabs(table.At(i / 100000.0) - h));
      }
      EXPECT_LT(worst, 1e-9) << GaitName(gait) << (fore ? " fore" : " hind");
    }
  }
  const UnitTable thrust = UnitTable::Of([](double u, double& s, double& ds) {
    s = 2 * std::sin(std::numbers::pi * u) * std::sin(std::numbers::pi * u);
    ds = 2 * std::numbers::pi * std::sin(2 * std::numbers::pi * u);
  });
  for (int i = 0; i <= 100000; ++i) {
    const double u = i / 100000.0, sn = std::sin(std::numbers::pi * u);
    EXPECT_NEAR(thrust.At(u), 2 * sn * sn, 1e-12);
  }
}

TEST(DogModelTest, StandingDogHasFourPawsDownAndDoesNotMove) {
  const MotionRun run(Dog(), DemoKeys(), 16);
  const DogJoints& J = Dog().model.joints();
  const MotionFrame a = run.At(0), b = run.At(0.8);
  for (int leg = 0; leg < kLegCount; ++leg) {
    EXPECT_NEAR(a.world_m[J.leg[leg][3]].y, 0, 1e-9);
    EXPECT_TRUE(a.paw_planted[leg]);
  }
  // The body settled on its legs before t = 0: at rest to a micrometre.
  for (size_t j = 0; j < Dog().model.skeleton().joints.size(); ++j) {
    EXPECT_LT(Length(a.world_m[j] - b.world_m[j]), 1e-6) << Dog().model.skeleton().joints[j].name;
  }
  // After the stop at the end: four paws down again and the trunk settling on
  // its legs (the head and tail may still swing out): under 2 mm in 0.09 s.
  const MotionFrame c = run.At(15.9), d = run.At(15.99);
  for (int leg = 0; leg < kLegCount; ++leg) EXPECT_NEAR(c.world_m[J.leg[leg][3]].y, 0, 1e-9);
  for (int j : {J.pelvis, J.lumbar, J.spine, J.thorax, J.withers}) {
    EXPECT_LT(Length(c.world_m[j] - d.world_m[j]), 2e-3) << Dog().model.skeleton().joints[j].name;
  }
}

// Largest frame-to-frame move of any joint relative to the pelvis's travel, at
// 30 fps, over [t0, t1), and the largest change of that move (a jump shows as
// a spike in the second difference).
struct Motion {
  double step_m = 0, jerk_m = 0;
};
Motion MeasureMotion(const MotionRun& run, double t0, double t1) {
  Motion m;
  const double dt = 1.0 / 30;
  const size_t n = Dog().model.skeleton().joints.size();
  MotionFrame prev2 = run.At(t0 - 2 * dt), prev = run.At(t0 - dt);
  for (double t = t0; t < t1; t += dt) {
    const MotionFrame f = run.At(t);
    for (size_t j = 0; j < n; ++j) {
      auto rel = [&](const MotionFrame& g) { return g.world_m[j] - Vec3{g.root_m.x, 0, 0}; };
      const Vec3 v1 = rel(f) - rel(prev), v0 = rel(prev) - rel(prev2);
      m.step_m = std::max(m.step_m, Length(v1));
      m.jerk_m = std::max(m.jerk_m, Length(v1 - v0));
    }
    prev2 = prev;
    prev = f;
  }
  return m;
}

TEST(DogModelTest, ConnectingStatesMoveNoFasterThanTheSteadyGaitsAround) {
  const MotionRun run(Dog(), DemoKeys(), 16);
  const std::vector<GaitInterval>& in = run.timeline.intervals();
  int checked = 0;
  for (size_t i = 1; i + 1 < in.size(); ++i) {
    if (!in[i].connecting || in[i].end_s > 16) continue;
    // The nearest steady gaits on either side.
    size_t b = i - 1, a = i + 1;
    while (b > 0 && in[b].connecting) --b;
    while (a + 1 < in.size() && in[a].connecting) ++a;
    const GaitInterval& before = in[b];
    const GaitInterval& after = in[a];
    const Motion m_before = MeasureMotion(run, before.start_s + 0.1, before.end_s);
    const Motion m_after = MeasureMotion(run, after.start_s, std::min(after.end_s, 16.0));
    const Motion m = MeasureMotion(run, in[i].start_s, in[i].end_s);
    const double step_bound = std::max(m_before.step_m, m_after.step_m);
    const double jerk_bound = std::max(m_before.jerk_m, m_after.jerk_m);
    fmt::print("{} -> {} at {:.2f}-{:.2f} s: step {:.1f} mm (steady {:.1f}), jerk {:.1f} mm (steady {:.1f})\n",
               GaitName(in[i].from_gait), GaitName(in[i].gait), in[i].start_s, in[i].end_s,
               m.step_m * 1e3, step_bound * 1e3, m.jerk_m * 1e3, jerk_bound * 1e3);
    EXPECT_LE(m.step_m, 1.1 * step_bound);
    // 1.3: since the blade keeps the filmed shoulder angle (docs/motion.md,
    // "Scapula") the trot -> gallop transition's largest jerk, the right hind
    // stifle's at 8.84 s, is 235 mm against the steady gallop's 183 (1.29x;
    // every other transition stays under 1.0x).
    EXPECT_LE(m.jerk_m, 1.3 * jerk_bound);
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

// Largest move of any joint between samples dt apart over [0, duration).
double LargestStep(const MotionRun& run, double duration_s, double dt) {
  const size_t n = Dog().model.skeleton().joints.size();
  double worst = 0;
  MotionFrame prev = run.At(0);
  for (long long k = 1; k * dt < duration_s; ++k) {
    const MotionFrame f = run.At(k * dt);
    for (size_t j = 0; j < n; ++j) {
      const double d = Length(f.world_m[j] - prev.world_m[j]);
      worst = std::max(worst, d);
    }
    prev = f;
  }
  return worst;
}

TEST(DogModelTest, RandomScriptsHaveNoJointJumps) {
  // Continuous motion: halving the time step about halves the largest step (a
  // leg whipping straight makes it a little less). A jump would keep its size
  // at any sampling rate.
  for (unsigned seed = 11; seed <= 13; ++seed) {
    const MotionRun run(Dog(), RandomKeys(seed, 8, Dog().gait.top_speed_mps), 8);
    const double coarse = LargestStep(run, 8, 1.0 / 500), fine = LargestStep(run, 8, 1.0 / 1000);
    fmt::print("seed {}: largest joint step {:.2f} mm at 500 Hz, {:.2f} mm at 1000 Hz\n", seed,
               coarse * 1e3, fine * 1e3);
    EXPECT_LT(fine, 0.75 * coarse);
    EXPECT_LT(coarse, 0.04);  // 20 m/s
  }
}

// Samples a steady stretch of one gait at 240 Hz.
struct Series {
  // tail_angle: the last tail segment's bend against the pelvis.
  std::vector<double> t, pelvis_y, pelvis_angle, withers_y, head_y, tail_angle, pitch;
};
Series Sample(const MotionRun& run, double t0, double t1) {
  Series s;
  const DogJoints& J = Dog().model.joints();
  for (double t = t0; t < t1; t += 1.0 / 240) {
    const MotionFrame f = run.At(t);
    s.t.push_back(t);
    s.pelvis_y.push_back(f.world_m[J.pelvis].y);
    s.withers_y.push_back(f.world_m[J.withers].y);
    s.head_y.push_back(f.world_m[J.head].y);
    s.tail_angle.push_back(f.world_angle_rad[J.tail[kTailSegments - 1]] - f.world_angle_rad[J.pelvis]);
    s.pelvis_angle.push_back(f.world_angle_rad[J.pelvis]);
    s.pitch.push_back(f.world_angle_rad[J.withers]);
  }
  return s;
}
double Range(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
}
double StdDev(const std::vector<double>& v) {
  double m = 0, q = 0;
  for (double x : v) m += x;
  m /= v.size();
  for (double x : v) q += (x - m) * (x - m);
  return std::sqrt(q / v.size());
}

std::vector<SpeedKey> Constant(double v) {
  return {{0, 0, Segment::kLinear, {}}, {0.5, 0, Segment::kLinear, {}}, {1.5, v, Segment::kLinear, {}}};
}

// The swing's highest point is the dog file's clearance for the gait, and the
// leg reaches it by folding (the gallop's hind legs tuck), not by lifting a
// straight leg: a dog asking for a higher hind swing flexes its stifle more.
TEST(DogModelTest, SwingClearanceIsTheDogFilesAndTheHindLegsTuckToReachIt) {
  RawDog raw = LoadRawDog(DefaultDogPath());
  struct Measured {
    double hind_peak_m = 0, fore_peak_m = 0;
    double tightest_stifle_deg = 180;  // smallest included stifle angle in swing
    double shortest_hind_span = 1;     // hip-to-paw distance over the leg's length, in swing
  };
  auto measure = [&](double hind_gallop_m) {
    raw.body.hind_clearance_m[2] = hind_gallop_m;
    const dogwalk::Dog dog = BuildDog(raw);
    const SpeedCurve speed(Constant(6.0));
    const GaitTimeline timeline(dog.gait, speed, 10);
    const BodyTrack track = dog.body.Simulate(timeline, speed, 11);
    const DogJoints& J = dog.body.joints();
    const auto& hind_len = raw.skeleton.leg_m[1];
    const double hind_leg = hind_len[0] + hind_len[1] + hind_len[2];
    Measured m;
    MotionFrame f;
    for (double t = 6; t < 9; t += 1.0 / 600) {
      if (timeline.At(t).gait != Gait::kGallop) continue;
      dog.body.Evaluate(timeline, speed, track, t, f);
      for (int leg = 0; leg < kLegCount; ++leg) {
        if (f.paw_planted[leg]) continue;
        const auto& idx = J.leg[leg];
        const Vec3& paw = f.world_m[idx[3]];
        if (leg < 2) {
          m.fore_peak_m = std::max(m.fore_peak_m, paw.y);
          continue;
        }
        m.hind_peak_m = std::max(m.hind_peak_m, paw.y);
        const Vec3& hip = f.world_m[idx[0]];
        const Vec3& stifle = f.world_m[idx[1]];
        const Vec3& hock = f.world_m[idx[2]];
        const double a1 = std::atan2(stifle.x - hip.x, hip.y - stifle.y);
        const double a2 = std::atan2(hock.x - stifle.x, stifle.y - hock.y);
        m.tightest_stifle_deg = std::min(m.tightest_stifle_deg, 180 + (a2 - a1) * 180 / std::numbers::pi);
        m.shortest_hind_span = std::min(m.shortest_hind_span, std::hypot(paw.x - hip.x, paw.y - hip.y) / hind_leg);
      }
    }
    return m;
  };
  const Measured low = measure(0.10), high = measure(0.17);
  fmt::print("gallop 6 m/s, hind clearance 0.10 / 0.17 m: peak {:.3f} / {:.3f} m, tightest stifle "
             "{:.0f} / {:.0f} deg, shortest hip-paw span {:.2f} / {:.2f} of the leg\n",
             low.hind_peak_m, high.hind_peak_m, low.tightest_stifle_deg, high.tightest_stifle_deg,
             low.shortest_hind_span, high.shortest_hind_span);
  EXPECT_NEAR(low.hind_peak_m, 0.10, 0.003);
  EXPECT_NEAR(high.hind_peak_m, 0.17, 0.003);
  EXPECT_NEAR(high.fore_peak_m, raw.body.fore_clearance_m[2], 0.003);  // the fore legs unchanged
  EXPECT_NEAR(low.fore_peak_m, high.fore_peak_m, 1e-9);
  // The higher swing folds the leg: a tighter stifle, the paw closer to the hip.
  EXPECT_LT(high.tightest_stifle_deg, low.tightest_stifle_deg - 5);
  EXPECT_LT(high.shortest_hind_span, low.shortest_hind_span - 0.05);
}

TEST(DogModelTest, TrotTrunkRisesAndFallsTwicePerCycleAndTheHeadIsSteadier) {
  const double v = 2.2;
  const MotionRun run(Dog(), Constant(v), 12);
  const double period = Dog().gait.timing[static_cast<int>(Gait::kTrot)].PeriodS(v);
  ASSERT_EQ(run.timeline.At(6).gait, Gait::kTrot);
  ASSERT_FALSE(run.timeline.At(6).connecting);
  const Series s = Sample(run, 6, 6 + 4 * period);
  // Dips: downward crossings of the mean height.
  double mean = 0;
  for (double y : s.withers_y) mean += y / s.withers_y.size();
  int minima = 0;
  for (size_t i = 1; i < s.withers_y.size(); ++i) {
    if (s.withers_y[i - 1] >= mean && s.withers_y[i] < mean) ++minima;
  }
  fmt::print("trot {:.2f} m/s: {} withers minima in 4 cycles; withers range {:.1f} mm, head range {:.1f} mm\n",
             v, minima, Range(s.withers_y) * 1e3, Range(s.head_y) * 1e3);
  EXPECT_EQ(minima, 8);
  EXPECT_GT(Range(s.withers_y), 0.005);
  EXPECT_LT(StdDev(s.head_y), 0.6 * StdDev(s.withers_y));
}

TEST(DogModelTest, GallopPitchesTheTrunkMoreThanTrotAndTheTailLagsThePelvis) {
  const MotionRun trot(Dog(), Constant(2.2), 10), gallop(Dog(), Constant(5.0), 10);
  ASSERT_EQ(gallop.timeline.At(7).gait, Gait::kGallop);
  const Series st = Sample(trot, 7, 9), sg = Sample(gallop, 7, 9);
  fmt::print("trunk pitch range: trot {:.1f} deg, gallop {:.1f} deg\n", Range(st.pitch) * 57.3,
             Range(sg.pitch) * 57.3);
  EXPECT_GT(Range(sg.pitch), 2 * Range(st.pitch));
  // The last tail segment swings as the pelvis pitched some time earlier
  // (two segment lags), not in step with it.
  auto corr = [](const std::vector<double>& a, const std::vector<double>& b, int lag) {
    double ma = 0, mb = 0;
    const size_t n = a.size() - lag;
    for (size_t i = 0; i < n; ++i) {
      ma += a[i];
      mb += b[i + lag];
    }
    ma /= n;
    mb /= n;
    double ab = 0, aa = 0, bb = 0;
    for (size_t i = 0; i < n; ++i) {
      ab += (a[i] - ma) * (b[i + lag] - mb);
      aa += (a[i] - ma) * (a[i] - ma);
      bb += (b[i + lag] - mb) * (b[i + lag] - mb);
    }
    return ab / std::sqrt(aa * bb);
  };
  const double period = Dog().gait.timing[static_cast<int>(Gait::kGallop)].PeriodS(5.0);
  // The tail's bend is driven by the pelvis's motion through damped hinges, so
  // it answers the pelvis's pitch late: the strongest (anti)correlation over a
  // cycle of lags lies well after the pitch, and beats the in-step one.
  int best = 0;
  for (int lag = 0; lag < period * 240; ++lag) {
    if (std::fabs(corr(sg.pelvis_angle, sg.tail_angle, lag)) >
        std::fabs(corr(sg.pelvis_angle, sg.tail_angle, best))) {
      best = lag;
    }
  }
  fmt::print("the last tail segment's bend answers the pelvis pitch {:.3f} s later (correlation "
             "{:.2f}; {:.2f} in step; cycle {:.3f} s)\n",
             best / 240.0, corr(sg.pelvis_angle, sg.tail_angle, best),
             corr(sg.pelvis_angle, sg.tail_angle, 0), period);
  EXPECT_GT(best / 240.0, 0.02);
  EXPECT_GT(std::fabs(corr(sg.pelvis_angle, sg.tail_angle, best)), 0.5);
  EXPECT_GT(std::fabs(corr(sg.pelvis_angle, sg.tail_angle, best)),
            std::fabs(corr(sg.pelvis_angle, sg.tail_angle, 0)) + 0.2);
}

TEST(DogModelTest, AtTheFilmedSpeedsTheIkChangesTheCurvesLittle) {
  // The mocap's speeds, cycles and duty factors (fore legs), steady.
  // Bound: the measured figure (docs/motion.md: 6.7, 7.6, 11.6 deg; the trunk
  // rides the legs instead of the filmed heights, the fore legs hang from
  // turning scapulae, the swing paws reach the real clearance, the girdles
  // sink with the filmed legs' compression on top of the rigid trunk's own
  // dip) plus 0.2-1.2 deg. The fore legs' shoulder angle is a curve as the
  // segments are (docs/motion.md, "Scapula"): held to it, opened toward the
  // gait's largest near the reach; it counts with them (the segments alone:
  // 6.9, 8.0, 11.7 deg, the humerus taking what the blade took before).
  struct Filmed {
    SteadyGait gait;
    double speed_mps;
    double bound_deg;
  };
  const Filmed filmed[] = {{SteadyGait(Gait::kWalk, 0.896, 0.619, {0, 0.5, 0.82, 0.33}), 0.62, 7.0},
                           {SteadyGait(Gait::kTrot, 0.489, 0.318, {0, 0.5, 0.5, 0}), 1.96, 7.9},
                           {SteadyGait(Gait::kGallop, 0.444, 0.177, {0, 0.21, 0.82, 0.68}), 2.96, 12.8}};
  for (const Filmed& f : filmed) {
    const SpeedCurve speed({{0, f.speed_mps, Segment::kLinear, {}}});
    const BodyTrack track = Dog().model.Simulate(f.gait, speed, 5.5);
    MotionFrame frame;
    double sum_sq = 0, segments_sq = 0;
    int n = 0, segments = 0;
    const DogJoints& J = Dog().model.joints();
    for (double t = 3; t < 5; t += 0.005) {
      Dog().model.Evaluate(f.gait, speed, track, t, frame);
      const GaitSample s = f.gait.At(t);
      for (int leg = 0; leg < kLegCount; ++leg) {
        const bool fore = IsFore(static_cast<Leg>(leg));
        const auto curve = Dog().model.curves().AnglesRad(s.gait, fore, s.legs[leg].stance, s.legs[leg].u);
        for (int k = 0; k < 3; ++k) {
          const double d = frame.world_angle_rad[J.leg[leg][k]] - curve[k];
          sum_sq += d * d, segments_sq += d * d;
          ++n, ++segments;
        }
        if (fore) {
          const Vec3 j0 = frame.world_m[J.leg[leg][0]], blade = frame.world_m[J.scapula[leg]] - j0,
                     humerus = frame.world_m[J.leg[leg][1]] - j0;
          const double d = std::acos(Dot(blade, humerus) / (Length(blade) * Length(humerus))) -
                           Dog().model.curves().ShoulderRad(s.gait, s.legs[leg].stance, s.legs[leg].u);
          sum_sq += d * d;
          ++n;
        }
      }
    }
    const double rms_deg = std::sqrt(sum_sq / n) * 180 / std::numbers::pi;
    fmt::print("{} at {} m/s: IK departs from the curve angles by {:.2f} deg rms (bound {:.1f}; the "
               "segments alone {:.2f})\n",
               GaitName(f.gait.At(0).gait), f.speed_mps, rms_deg, f.bound_deg,
               std::sqrt(segments_sq / segments) * 180 / std::numbers::pi);
    EXPECT_LT(rms_deg, f.bound_deg);
  }
}

// docs/motion.md, "Scapula": in every frame of a steady trot, stance and
// swing, the shoulder angle (blade against humerus, included) is the fitted
// curve's for the leg's phase, however far the IK moves the humerus from its
// curve, or, where the paw nears the reach, opened toward (never past) the
// gait's largest filmed angle; the shoulder joint stays on the blade's end,
// the blade turns more than 20 deg, and in each stance the joint moves back
// against the thorax as the paw passes under it.
TEST(DogModelTest, TheScapulaKeepsTheFilmedShoulderAngleAndCarriesTheShoulderJointBackInStance) {
  const double v = 2.0;
  const MotionRun run(Dog(), {{0, 0, Segment::kLinear, {}}, {0.5, 0, Segment::kEase, {}},
                              {3, v, Segment::kLinear, {}}, {10, v, Segment::kLinear, {}}},
                      10);
  const DogModel& m = Dog().model;
  const DogJoints& J = m.joints();
  const double deg = std::numbers::pi / 180;
  const SkeletonProportions& p = m.proportions();
  for (int side = 0; side < 2; ++side) {
    double worst_blade = 0, worst_below = 0, most_above = 0, lo = 1e9, hi = -1e9, humerus_off = 0;
    double most = 0;  // the trot's largest fitted shoulder angle
    for (int i = 0; i <= 1000; ++i) {
      for (bool stance : {false, true}) most = std::max(most, m.curves().ShoulderRad(Gait::kTrot, stance, i / 1000.0));
    }
    int frames = 0, on_curve = 0;
    for (double t = 4; t < 8; t += 1.0 / 240) {
      const MotionFrame f = run.At(t);
      const auto& idx = J.leg[side];
      const LegState s = run.timeline.At(t).legs[side];
      const double turn = f.local_angle_rad[J.scapula[side]];
      lo = std::min(lo, turn), hi = std::max(hi, turn);
      const Vec3 j0 = f.world_m[idx[0]], blade = f.world_m[J.scapula[side]] - j0,
                 humerus = f.world_m[idx[1]] - j0;
      worst_blade = std::max(worst_blade, std::fabs(Length(blade) - (1 - p.scapula_pivot) * p.scapula_m));
      const double angle = std::acos(Dot(blade, humerus) / (Length(blade) * Length(humerus)));
      const double curve = m.curves().ShoulderRad(s.curve_gait, s.stance, s.u);
      worst_below = std::max(worst_below, curve - angle);
      most_above = std::max(most_above, angle - most);
      on_curve += std::fabs(angle - curve) < 1e-8 ? 1 : 0;
      humerus_off = std::max(humerus_off, std::fabs(f.world_angle_rad[idx[0]] -
                                                    m.curves().AnglesRad(s.curve_gait, true, s.stance, s.u)[0]));
      ++frames;
    }
    fmt::print("{}: in {} of {} frames the shoulder angle is its curve's (never below it, never "
               "above {:.1f} deg) while the humerus is up to {:.1f} deg off its own curve; the blade "
               "swings {:.1f} deg\n",
               side == 0 ? "LF" : "RF", on_curve, frames, most / deg, humerus_off / deg, (hi - lo) / deg);
    EXPECT_LT(worst_below, 1e-8);
    EXPECT_LT(most_above, 1e-8);
    EXPECT_GT(on_curve, frames / 2);
    EXPECT_GT(humerus_off / deg, 5);  // the IK does move the humerus, and the blade follows it
    EXPECT_GT((hi - lo) / deg, 20);
    EXPECT_LT(worst_blade, 1e-9);
  }
  // Each LF stance: the shoulder joint's place ahead of the withers at
  // touch-down less at lift-off.
  int stances = 0;
  for (const LegSegment& s : run.timeline.segments(Leg::kLF)) {
    if (!s.stance || s.start_s < 4 || s.end_s > 8) continue;
    const MotionFrame td = run.At(s.start_s + 1e-6), lo = run.At(s.end_s - 1e-6);
    const double ahead_td = td.world_m[J.leg[0][0]].x - td.world_m[J.withers].x;
    const double ahead_lo = lo.world_m[J.leg[0][0]].x - lo.world_m[J.withers].x;
    EXPECT_GT(ahead_td - ahead_lo, 0.04) << s.start_s;
    ++stances;
  }
  EXPECT_GE(stances, 5);
}

TEST(DogModelTest, PosesAreAPureFunctionOfTime) {
  const MotionRun run(Dog(), DemoKeys(), 16);
  const Pose a = Dog().model.PoseAt(run.timeline, run.speed, run.track, 9.8);
  for (double t : {3.0, 12.1, 0.0}) (void)Dog().model.PoseAt(run.timeline, run.speed, run.track, t);
  const Pose b = Dog().model.PoseAt(run.timeline, run.speed, run.track, 9.8);
  EXPECT_EQ(a.world_m, b.world_m);
}

TEST(DogModelTest, AFrameIsTheSameWhicheverWindowsWereIntegratedBeforeAndOnAnyThread) {
  // 40 s: more windows of the body track (5 s each) than a thread caches (8),
  // so reading it back and forth re-integrates windows from their checkpoints.
  const MotionRun run(Dog(),
                      {{0, 0, Segment::kLinear, {}}, {0.5, 0, Segment::kEase, {}},
                       {3, 2.4, Segment::kLinear, {}}, {20, 2.4, Segment::kEase, {}},
                       {25, 5, Segment::kLinear, {}}, {40, 5, Segment::kLinear, {}}},
                      40);
  const std::vector<double> times = {39.9, 0.37, 33.3, 4.999, 5.0, 18.4, 24.99, 12.01};
  auto world = [&](double t) {
    const MotionFrame f = run.At(t);
    return std::vector<Vec3>(f.world_m.begin(), f.world_m.end());
  };
  std::vector<std::vector<Vec3>> cold;
  for (double t : times) cold.push_back(world(t));  // in this order, windows cold or evicted
  // The whole script in order at 30 fps: every window integrated in turn.
  for (int k = 0; k <= 1200; ++k) (void)run.At(k / 30.0);
  for (size_t i = 0; i < times.size(); ++i) EXPECT_EQ(world(times[i]), cold[i]) << times[i];
  // On a new thread, whose cache is empty, backwards.
  std::vector<std::vector<Vec3>> other(times.size());
  std::thread([&] {
    for (size_t i = times.size(); i-- > 0;) other[i] = world(times[i]);
  }).join();
  for (size_t i = 0; i < times.size(); ++i) EXPECT_EQ(other[i], cold[i]) << times[i];
  // Across each window's start the body does not jump: the window integrated
  // from its checkpoint takes up where the one before left off (joints move
  // under 10 m/s, so 2 us apart they are within 0.02 mm).
  for (double b = 5; b < 40; b += 5) {
    const std::vector<Vec3> before = world(b - 1e-6), after = world(b + 1e-6);
    for (size_t j = 0; j < before.size(); ++j) {
      EXPECT_LT(Length(after[j] - before[j]), 2e-5) << "window start " << b << " s, joint " << j;
    }
  }
}

TEST(DogModelTest, TheBodyTrackKeepsCheckpointsSoItHardlyGrowsWithTheScript) {
  auto track_bytes = [](double minutes) {
    const MotionRun run(Dog(),
                        {{0, 0, Segment::kLinear, {}}, {0.5, 0, Segment::kEase, {}},
                         {3, 2.4, Segment::kLinear, {}}, {60 * minutes, 2.4, Segment::kLinear, {}}},
                        60 * minutes);
    return static_cast<double>(run.track.MemoryBytes());
  };
  const double one = track_bytes(1), ten = track_bytes(10);
  fmt::print("body track: {:.0f} B for a 1-minute script, {:.0f} B for 10 minutes\n", one, ten);
  // Samples of every 1/100 s would be 8 KB a second (4.8 MB for 10 minutes);
  // one checkpoint per 5 s is under 1 KB.
  EXPECT_LT((ten - one) / 9, 12 * 1024);  // bytes per script minute
  EXPECT_LT(ten, 128 * 1024);
}

}  // namespace
}  // namespace dogwalk::testing
