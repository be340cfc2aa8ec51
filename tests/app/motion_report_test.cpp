// The motion report and the body's invariants (issue: motion realism):
// anatomical bend directions, no full extension, separate leg planes,
// continuity and determinism on random scripts; the report's figures at the
// gaits' reference speeds against the real dog's ranges (docs/motion.md).
#include "dogwalk/app/motion_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/app/animation.h"
#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/motion/dog_model.h"
#include "motion/motion_fixture.h"
#include "test_util.h"

namespace dogwalk::testing {
namespace {

constexpr double kRad = 180.0 / std::numbers::pi;

Animation Load(const std::vector<SpeedKey>& keys, double duration_s) {
  Script script;
  script.path = "test.txt";
  script.keys = keys;
  script.duration_s.value = duration_s;
  script.duration_s.set = true;
  return Animation::Load(std::move(script));
}

double SegmentAngle(const Vec3& a, const Vec3& b) { return std::atan2(b.x - a.x, -(b.y - a.y)); }

TEST(MotionInvariants, RandomScriptsBendTheAnatomicalWayNeverStraightenAndKeepLegPlanesApart) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Animation a = Load(RandomKeys(seed, 14, 9.0), 14);
    const DogModel& body = a.body();
    const DogJoints& J = body.joints();
    const double max_elbow = body.body().max_elbow_deg, max_stifle = body.body().max_stifle_deg;
    MotionFrame f;
    double worst_elbow = 0, worst_stifle = 0, worst_planes = 1;
    for (int i = 0; i < 14 * 120; ++i) {
      a.Evaluate(i / 120.0, f);
      for (int leg = 0; leg < kLegCount; ++leg) {
        const auto& idx = J.leg[leg];
        const double a1 = SegmentAngle(f.world_m[idx[0]], f.world_m[idx[1]]);
        const double a2 = SegmentAngle(f.world_m[idx[1]], f.world_m[idx[2]]);
        if (IsFore(static_cast<Leg>(leg))) {
          // The elbow points back: the radius turns forward of the humerus.
          EXPECT_GT(a2 - a1, 0) << seed << " t " << i / 120.0;
          worst_elbow = std::max(worst_elbow, 180 - (a2 - a1) * kRad);
        } else {
          // The stifle points forward.
          EXPECT_LT(a2 - a1, 0) << seed << " t " << i / 120.0;
          worst_stifle = std::max(worst_stifle, 180 + (a2 - a1) * kRad);
        }
      }
      for (int side = 0; side < 2; ++side) {
        for (int k = 1; k < 4; ++k) {
          worst_planes = std::min(
              worst_planes, std::fabs(f.world_m[J.leg[side][k]].z - f.world_m[J.leg[2 + side][k]].z));
        }
      }
    }
    fmt::print("seed {}: largest elbow {:.1f} deg (limit {}), stifle {:.1f} (limit {}), same-side "
               "legs {:.1f} cm apart\n",
               seed, worst_elbow, max_elbow, worst_stifle, max_stifle, worst_planes * 100);
    EXPECT_LE(worst_elbow, max_elbow + 0.01);
    EXPECT_LE(worst_stifle, max_stifle + 0.01);
    EXPECT_GE(worst_planes, 0.02);
  }
}

// The demo's frames (30 fps): no trunk joint drops or rises more than 4 cm
// from one frame to the next, through every connecting state (the issue's
// starting point was 3.9-4.5 cm; docs/motion.md says what is still open).
TEST(MotionInvariants, TheDemosTrunkMovesAtMostFourCentimetresAFrame) {
  const Animation a = Animation::Load(DemoScript());
  const DogJoints& J = a.body().joints();
  MotionFrame f, prev;
  double worst = 0;
  for (long long k = 0; k < a.FrameCount(); ++k) {
    a.Evaluate(a.FrameTimeS(k), f);
    if (k > 0) {
      for (int j : {J.pelvis, J.lumbar, J.spine, J.thorax, J.withers}) {
        worst = std::max(worst, std::fabs(f.world_m[j].y - prev.world_m[j].y));
      }
    }
    prev = f;
  }
  fmt::print("demo: largest trunk joint move in one frame {:.1f} mm\n", worst * 1000);
  EXPECT_LT(worst, 0.04);
}

TEST(MotionInvariants, TheBodyTrackIsTheSameWhateverIsAskedAndBuildsTheSameTwice) {
  const std::vector<SpeedKey> keys = RandomKeys(7, 12, 9.0);
  const Animation a = Load(keys, 12), b = Load(keys, 12);
  MotionFrame fa, fb;
  for (double t : {9.3, 0.5, 4.21, 11.9, 9.3}) {
    a.Evaluate(t, fa);
    b.Evaluate(t, fb);
    for (size_t j = 0; j < a.skeleton().joints.size(); ++j) EXPECT_EQ(fa.world_m[j], fb.world_m[j]);
  }
}

// Steady scripts at each gait's reference speed: the figures the model now
// reaches (docs/motion.md, "Motion report", lists every figure and which miss).
struct ReferenceCase {
  Gait gait;
  double speed_mps;
  std::vector<std::string> in_range;
};

TEST(MotionReport, AtTheReferenceSpeedsTheseFiguresSitInTheRealDogsRanges) {
  const std::vector<std::string> common = {
      "head / withers rise",     "skull nod range",       "tail swing against the pelvis",
      "largest share of the bend at one joint", "largest elbow angle", "largest stifle angle",
      "duty factor",             "same-side leg planes apart", "largest stance paw slide",
      "lowest paw",              "shoulder angle swing",  "fore paw lands ahead of the shoulder"};
  const std::vector<std::string> travel_clearance_flight = {
      "fore stance travel", "hind stance travel", "fore swing clearance", "hind swing clearance",
      "flight share of the stride"};
  const ReferenceCase cases[] = {
      {Gait::kWalk, 0.6, {"withers rise and fall", "pelvis rise and fall", "trunk pitch range"}},
      {Gait::kWalk, 0.9, {"withers rise and fall", "pelvis rise and fall", "trunk pitch range"}},
      {Gait::kTrot, 2.0, {"withers rise and fall", "pelvis rise and fall", "trunk pitch range"}},
      {Gait::kTrot, 2.4, {"withers rise and fall", "pelvis rise and fall", "trunk pitch range"}},
      {Gait::kGallop, 3.5, {"withers rise and fall", "trunk pitch range", "spine flexion range"}},
      {Gait::kGallop, 6.0, {"withers rise and fall", "trunk pitch range", "spine flexion range"}},
  };
  for (const ReferenceCase& c : cases) {
    const Animation a = Load({{0, 0, Segment::kLinear, {}},
                              {0.5, 0, Segment::kEase, {}},
                              {3, c.speed_mps, Segment::kLinear, {}},
                              {10, c.speed_mps, Segment::kLinear, {}}},
                             10);
    const std::vector<GaitMotionReport> reports = MeasureMotion(a);
    const GaitMotionReport* steady = nullptr;
    for (const GaitMotionReport& r : reports) {
      if (r.gait == c.gait && r.cycles >= 5) steady = &r;
    }
    ASSERT_NE(steady, nullptr) << GaitName(c.gait);
    fmt::print("{}", FormatMotionReport({*steady}));
    std::vector<std::string> names = common;
    names.insert(names.end(), travel_clearance_flight.begin(), travel_clearance_flight.end());
    names.insert(names.end(), c.in_range.begin(), c.in_range.end());
    for (const std::string& name : names) {
      const MotionFigure* f = steady->Find(name);
      ASSERT_NE(f, nullptr) << name;
      EXPECT_TRUE(f->InRange()) << GaitName(c.gait) << " " << c.speed_mps << " m/s: " << name
                                << " " << f->value << " not in "
                                << f->low << " - " << f->high;
    }
  }
}

// The landing and shoulder figures at the six speeds of the motion-realism
// issue: the fore paw lands in the real dog's range ahead of the shoulder,
// and the shoulder angle swings by the fitted curve's own swing for the gait
// (the blade keeps the filmed angle against whatever humerus the IK poses;
// docs/motion.md, "Scapula"), inside the real dog's range. The same dog with
// its blades turning a third of the way down (scapula_pivot 0.38) keeps the
// same shoulder swing but carries the joint less far, so its paws land
// further ahead (by 1.5-2.1 cm at walk and trot, 0.5-0.6 cm in the gallop).
TEST(MotionReport, TheTurningScapulaKeepsTheShoulderAngleAndBringsThePawsLandingNearTheShoulder) {
  TempDir dir;
  std::string pivot = ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/default.dog");
  const size_t at = pivot.find("\nscapula_pivot ");
  ASSERT_NE(at, std::string::npos);
  pivot.replace(at, pivot.find('\n', at + 1) - at, "\nscapula_pivot 0.38");
  dir.Write("pivot.dog", pivot);
  dir.Write("leg-cycles.txt", ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/leg-cycles.txt"));
  auto steady = [&](double v, bool lower_pivot) {
    Script script;
    script.path = "test.txt";
    script.keys = {{0, 0, Segment::kLinear, {}}, {0.5, 0, Segment::kEase, {}},
                   {3, v, Segment::kLinear, {}}, {10, v, Segment::kLinear, {}}};
    script.duration_s.value = 10;
    script.duration_s.set = true;
    if (lower_pivot) {
      script.dog_path.value = (dir.path() / "pivot.dog").string();
      script.dog_path.set = true;
    }
    const std::vector<GaitMotionReport> reports = MeasureMotion(Animation::Load(std::move(script)));
    EXPECT_FALSE(reports.empty());
    return reports.empty() ? GaitMotionReport{} : reports.back();
  };
  // The fitted shoulder curves' swing (max - min over the cycle), per gait.
  const RawLegCycles raw = LoadRawDog(DOGWALK_SOURCE_DIR "/scenes/dogs/default.dog").cycles;
  auto filmed_swing = [&](Gait g) {
    const RawLegCycle& c = raw.cycles[static_cast<int>(g) - 1][0];
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < kCycleSamples; ++i) {
      for (double d : {c.swing_shoulder_deg[i], c.stance_shoulder_deg[i]}) lo = std::min(lo, d), hi = std::max(hi, d);
    }
    return hi - lo;
  };
  for (double v : {0.6, 0.9, 2.0, 2.4, 3.5, 6.0}) {
    const GaitMotionReport top = steady(v, false), third = steady(v, true);
    const MotionFigure* land = top.Find("fore paw lands ahead of the shoulder");
    const MotionFigure* land_third = third.Find("fore paw lands ahead of the shoulder");
    const MotionFigure* swing = top.Find("shoulder angle swing");
    const MotionFigure* swing_third = third.Find("shoulder angle swing");
    ASSERT_TRUE(land && land_third && swing && swing_third) << v;
    const double filmed = filmed_swing(top.gait);
    fmt::print("{} m/s: lands {:.3f} m ahead (pivot a third down {:.3f}; real {:g} - {:g}), shoulder "
               "swings {:.1f} deg (pivot a third down {:.1f}; filmed {:.1f}; real {:g} - {:g})\n",
               v, land->value, land_third->value, land->low, land->high, swing->value,
               swing_third->value, filmed, swing->low, swing->high);
    EXPECT_TRUE(land->InRange()) << v << ": " << land->value;
    EXPECT_TRUE(swing->InRange()) << v << ": " << swing->value;
    EXPECT_NEAR(swing->value, filmed, 1.0) << v;
    EXPECT_NEAR(swing_third->value, swing->value, 0.1) << v;
    EXPECT_GT(land_third->value, land->value + 0.004) << v;
  }
}

// docs/motion.md, "Girdles": against the same dog with rigid girdles
// (fore_girdle_ride and hind_girdle_ride 0), the trot's hips and shoulder
// joints sink further at each mid-stance, while the mid-back stays where the
// rigid trunk puts it and the back's bend stays shared as the arch is.
TEST(MotionReport, TheGirdlesRideTheirStanceLegsAndTheMidBackStays) {
  TempDir dir;
  std::string rigid = ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/default.dog");
  for (const char* key : {"\nfore_girdle_ride ", "\nhind_girdle_ride "}) {
    const size_t at = rigid.find(key);
    ASSERT_NE(at, std::string::npos) << key;
    rigid.replace(at, rigid.find('\n', at + 1) - at, std::string(key) + "0 0 0");
  }
  dir.Write("rigid.dog", rigid);
  dir.Write("leg-cycles.txt", ReadAll(DOGWALK_SOURCE_DIR "/scenes/dogs/leg-cycles.txt"));
  auto load = [&](bool rigid_girdles) {
    Script script;
    script.path = "test.txt";
    script.keys = {{0, 0, Segment::kLinear, {}}, {0.5, 0, Segment::kEase, {}},
                   {3, 2.0, Segment::kLinear, {}}, {10, 2.0, Segment::kLinear, {}}};
    script.duration_s.value = 10;
    script.duration_s.set = true;
    if (rigid_girdles) {
      script.dog_path.value = (dir.path() / "rigid.dog").string();
      script.dog_path.set = true;
    }
    return Animation::Load(std::move(script));
  };
  const Animation riding = load(false), held = load(true);
  const GaitMotionReport a = MeasureMotion(riding).back(), b = MeasureMotion(held).back();
  const double pelvis = a.Find("pelvis rise and fall")->value, pelvis_held = b.Find("pelvis rise and fall")->value;
  const double withers = a.Find("withers rise and fall")->value, withers_held = b.Find("withers rise and fall")->value;
  const double pitch = a.Find("trunk pitch range")->value, pitch_held = b.Find("trunk pitch range")->value;
  fmt::print("trot 2.0 m/s: pelvis {:.2f} cm (rigid girdles {:.2f}), withers {:.2f} ({:.2f}), pitch "
             "{:.2f} deg ({:.2f})\n", pelvis, pelvis_held, withers, withers_held, pitch, pitch_held);
  EXPECT_GT(pelvis, pelvis_held + 1.5);
  EXPECT_GT(withers, withers_held + 1.0);
  EXPECT_GT(pitch, pitch_held + 2.0);
  EXPECT_LE(a.Find("largest share of the bend at one joint")->value, 0.45 + 1e-6);
  const DogJoints& J = riding.body().joints();
  MotionFrame f, g;
  double mid_back = 0, hips = 0;
  for (double t = 6; t < 8; t += 1 / 240.0) {
    riding.Evaluate(t, f);
    held.Evaluate(t, g);
    mid_back = std::max(mid_back, std::fabs(f.world_m[J.spine].y - g.world_m[J.spine].y));
    hips = std::max(hips, std::fabs(f.world_m[J.pelvis].y - g.world_m[J.pelvis].y));
  }
  fmt::print("the mid-back moves at most {:.1f} mm from the rigid girdles' (the hips {:.1f} mm)\n",
             mid_back * 1000, hips * 1000);
  EXPECT_LT(mid_back, 0.001);
  EXPECT_GT(hips, 0.01);
}

TEST(MotionReport, FormatsEachStretchWithItsReferenceAndVerdict) {
  const Animation a = Load({{0, 0, Segment::kLinear, {}},
                            {0.5, 0, Segment::kEase, {}},
                            {2, 0.9, Segment::kLinear, {}},
                            {8, 0.9, Segment::kLinear, {}}},
                           8);
  const std::string text = FormatMotionReport(MeasureMotion(a));
  EXPECT_EQ(text.rfind("walk at 0.90 m/s, ", 0), 0u) << text;
  EXPECT_NE(text.find("  largest elbow angle "), std::string::npos);
  EXPECT_NE(text.find("real dog 110 - 150"), std::string::npos);
  EXPECT_EQ(FormatMotionReport({}),
            "no steady walk, trot or gallop of three cycles or more to measure\n");
}

}  // namespace
}  // namespace dogwalk::testing
