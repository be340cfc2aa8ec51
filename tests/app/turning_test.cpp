// Turning (issue 14, docs/motion.md "Turning"): the root follows its path
// exactly, the trunk banks with the centripetal acceleration, inner and outer
// strides scale with their distance from the turn's centre, planted paws stay
// planted, a turn too tight is refused at its key, and a script without turns
// is posed exactly as before.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <sstream>

#include "dogwalk/app/animation.h"
#include "dogwalk/app/camera_track.h"
#include "dogwalk/app/trace.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/motion/dog_model.h"
#include "dogwalk/script/script.h"
#include "motion/motion_fixture.h"

namespace dogwalk::testing {
namespace {

Animation LoadSpotSceneForLookups() {
  const std::string path = DOGWALK_SOURCE_DIR "/scenes/turn-on-spot.txt";
  return Animation::Load(ParseScript(ReadTextFile(path), path));
}

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

Animation LoadText(const std::string& text, const std::string& path = "turn.txt") {
  return Animation::Load(ParseScript(text, path));
}

// The message a script is refused with (a failure, and "", if it loads).
std::string Refusal(const std::string& text, const std::string& path) {
  try {
    LoadText(text, path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << path << ": expected an InputError";
  return "";
}

// A steady circle: easing in from a stand with the turn in proportion, so the
// radius is speed / rate from the first step, then held.
std::string Circle(double speed_mps, double radius_m, double ease_s, double duration_s) {
  const double rate = speed_mps / radius_m;
  return fmt::format("duration {}\n0 0\n{} {} turn {} rad/s ease\n{} {} turn {} rad/s\n",
                     duration_s, ease_s, speed_mps, rate, duration_s, speed_mps, rate);
}

double Dist(const Vec3& a, const Vec3& b) { return Length(a - b); }

TEST(Turning, ACircleLapEndsWhereItStartedAndStaysOnItsRadius) {
  const double v = 2.4, r = 2.0, w = v / r;
  const Animation a = LoadText(Circle(v, r, 2, 12));
  ASSERT_TRUE(a.Turns());
  const GroundPath& path = a.path();
  const double t0 = 3.0, lap_s = 2 * kPi / w;
  const PathPlace p0 = path.PlaceAt(t0), p1 = path.PlaceAt(t0 + lap_s);
  const double miss_m = std::hypot(p1.x_m - p0.x_m, p1.z_m - p0.z_m);
  const double heading_err_deg = std::abs((p1.heading_rad - p0.heading_rad) - 2 * kPi) * 180 / kPi;
  // The centre is r to the left of the root; every point of the lap is r from it.
  const double cx = p0.x_m - r * std::sin(p0.heading_rad), cz = p0.z_m + r * std::cos(p0.heading_rad);
  double radius_err_m = 0, heading_track_err_deg = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double t = t0 + lap_s * i / 1000;
    const PathPlace p = path.PlaceAt(t);
    radius_err_m = std::max(radius_err_m, std::abs(std::hypot(p.x_m - cx, p.z_m - cz) - r));
    heading_track_err_deg = std::max(
        heading_track_err_deg, std::abs(p.heading_rad - p0.heading_rad - w * (t - t0)) * 180 / kPi);
  }
  fmt::print("circle r = {} m at {} m/s: lap miss {:.3g} mm, heading error {:.3g} deg, "
             "radius error {:.3g} mm, heading vs omega t {:.3g} deg\n",
             r, v, miss_m * 1e3, heading_err_deg, radius_err_m * 1e3, heading_track_err_deg);
  EXPECT_LT(miss_m, 1e-3);
  EXPECT_LT(heading_err_deg, 0.1);
  EXPECT_LT(radius_err_m, 1e-3);
  EXPECT_LT(heading_track_err_deg, 0.1);
}

// Roll of the line between the hip joints (the trunk's) into a left turn
// (the outer, right hip above the inner, left one), averaged over [t0, t1].
double MeanHipRollRad(const Animation& a, double t0, double t1) {
  const DogJoints& j = a.body().joints();
  MotionFrame f;
  double sum = 0;
  const int n = 300;
  for (int i = 0; i <= n; ++i) {
    a.Evaluate(t0 + (t1 - t0) * i / n, f);
    const Vec3 l = f.world_m[j.leg[static_cast<int>(Leg::kLH)][0]];
    const Vec3 rr = f.world_m[j.leg[static_cast<int>(Leg::kRH)][0]];
    sum += std::atan2(rr.y - l.y, std::hypot(l.x - rr.x, l.z - rr.z));
  }
  return sum / (n + 1);
}

TEST(Turning, TheTrunkBanksWithTheCentripetalAccelerationAtTrotAndGallop) {
  struct Case {
    const char* gait;
    double v, r;
  };
  for (const Case c : {Case{"trot", 2.4, 2.0}, Case{"gallop", 6.0, 8.0}}) {
    const Animation a = LoadText(Circle(c.v, c.r, 3, 12));
    const double expected = std::atan(c.v * c.v / (kG * c.r));
    const double measured = MeanHipRollRad(a, 6, 11);
    fmt::print("{} {} m/s round r = {} m: bank {:.2f} deg, atan(v^2 / (g r)) = {:.2f} deg "
               "({:+.1f} %)\n",
               c.gait, c.v, c.r, measured * 180 / kPi, expected * 180 / kPi,
               (measured / expected - 1) * 100);
    EXPECT_EQ(GaitName(a.timeline().At(8).gait), c.gait);
    EXPECT_NEAR(measured / expected, 1.0, 0.2) << c.gait;
  }
}

// Each plant of a leg: its paw's place at its stance's middle, for stances
// inside [t0, t1].
std::vector<Vec3> Plants(const Animation& a, int leg, double t0, double t1) {
  const int paw = a.body().joints().leg[leg][3];
  std::vector<Vec3> plants;
  MotionFrame f;
  const double dt = 1.0 / 1000;
  double start = -1;
  for (double t = t0; t <= t1; t += dt) {
    const bool stance = a.timeline().At(t).legs[leg].stance;
    if (stance && start < 0) start = t;
    if (!stance && start >= 0) {
      if (start > t0) {
        a.Evaluate(0.5 * (start + t), f);
        plants.push_back(f.world_m[paw]);
      }
      start = -1;
    }
  }
  return plants;
}

double MeanStrideM(const std::vector<Vec3>& plants) {
  double sum = 0;
  for (size_t i = 1; i < plants.size(); ++i) sum += Dist(plants[i], plants[i - 1]);
  return sum / static_cast<double>(plants.size() - 1);
}

TEST(Turning, InnerLegsTakeShorterStridesThanOuterInProportionToTheirRadius) {
  const double v = 2.4, r = 2.0;
  const Animation a = LoadText(Circle(v, r, 2, 12));
  const SkeletonProportions& p = a.body().proportions();
  struct Pair {
    const char* name;
    Leg inner, outer;
    double half_width_m;
  };
  for (const Pair pair : {Pair{"hind", Leg::kLH, Leg::kRH, p.hip_half_width_m},
                          Pair{"fore", Leg::kLF, Leg::kRF, p.shoulder_half_width_m}}) {
    const double inner = MeanStrideM(Plants(a, static_cast<int>(pair.inner), 4, 11));
    const double outer = MeanStrideM(Plants(a, static_cast<int>(pair.outer), 4, 11));
    const double w = 2 * pair.half_width_m;
    const double expected = (r - w / 2) / (r + w / 2);
    fmt::print("{} strides round r = {} m: inner {:.4f} m, outer {:.4f} m, ratio {:.4f}, "
               "(r - w/2) / (r + w/2) = {:.4f} (w = {} m)\n",
               pair.name, r, inner, outer, inner / outer, expected, w);
    EXPECT_NEAR(inner / outer, expected, 0.1 * expected);
  }
}

// Largest horizontal travel of a planted paw within one stance, and the
// lowest paw, over [0, duration]: every stance of every leg sampled 33 times.
struct Slide {
  double max_m = 0, min_y_m = 1;
  int stances = 0;
};
Slide MeasureSlide(const Animation& a, double duration_s) {
  Slide out;
  MotionFrame f;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const int paw = a.body().joints().leg[leg][3];
    double start = -1;
    const double dt = 1.0 / 500;
    for (double t = 0; t <= duration_s; t += dt) {
      const LegState s = a.timeline().At(t).legs[leg];
      if (s.stance && start < 0) start = t;
      if ((!s.stance || t + dt > duration_s) && start >= 0) {
        const double end = t - dt;
        Vec3 first{};
        for (int i = 0; i <= 32; ++i) {
          a.Evaluate(start + (end - start) * i / 32, f);
          const Vec3 q = f.world_m[paw];
          if (i == 0) first = q;
          out.max_m = std::max(out.max_m, std::hypot(q.x - first.x, q.z - first.z));
          out.min_y_m = std::min(out.min_y_m, q.y);
        }
        ++out.stances;
        start = -1;
      }
    }
  }
  return out;
}

// Random speeds (the motion tests' RandomKeys) with a random turn at every
// key, each within the dog's limits with a margin: radius at least 1.3 times
// max(1.5 m, v^2 / (mu g)).
Script RandomTurningScript(unsigned seed, double duration_s) {
  static const DefaultDog dog;
  Script script;
  script.path = fmt::format("random-{}.txt", seed);
  script.keys = RandomKeys(seed, duration_s, dog.gait.top_speed_mps);
  script.duration_s.value = duration_s;
  script.duration_s.set = true;
  std::mt19937 rng(seed * 7919u);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (size_t i = 0; i < script.keys.size(); ++i) {
    const double v = script.keys[i].speed_mps;
    const double r_min = 1.3 * std::max(1.5, v * v / (0.7 * kG));
    const double rate = v / r_min * unit(rng);
    if (rate != 0) script.turns.push_back({i, rate, {}});
  }
  return script;
}

TEST(Turning, PlantedPawsStayPlantedOnEveryTurningScript) {
  std::vector<std::pair<std::string, Animation>> cases;
  cases.emplace_back("trot circle", LoadText(Circle(2.4, 2.0, 2, 10)));
  cases.emplace_back("gallop circle", LoadText(Circle(6.0, 8.0, 3, 10)));
  cases.emplace_back("walk circle", LoadText(Circle(0.9, 0.6, 2, 10)));
  for (unsigned seed = 1; seed <= 6; ++seed) {
    cases.emplace_back(fmt::format("random {}", seed),
                       Animation::Load(RandomTurningScript(seed, 12)));
  }
  double worst = 0;
  for (const auto& [name, a] : cases) {
    ASSERT_TRUE(a.Turns()) << name;
    const Slide s = MeasureSlide(a, a.script().DurationS());
    fmt::print("{}: {} stances, max slide {:.3g} mm, lowest paw {:.3g} mm\n", name, s.stances,
               s.max_m * 1e3, s.min_y_m * 1e3);
    EXPECT_GT(s.stances, 20) << name;
    EXPECT_LT(s.max_m, 1e-3) << name;
    EXPECT_GT(s.min_y_m, -1e-3) << name;
    worst = std::max(worst, s.max_m);
  }
  fmt::print("worst stance slide on the turning scripts: {:.3g} mm\n", worst * 1e3);
}

TEST(Turning, BonesKeepTheirLengthsOnTheCurve) {
  // W(s, y, z) alone would shorten along-path bones by (1 - kappa z); the
  // stage follows each bone from its parent and solves the legs again.
  const Animation a = LoadText(Circle(2.4, 2.0, 2, 8));
  const Animation straight = LoadText("duration 8\n0 0\n2 2.4 ease\n8 2.4\n");
  const Skeleton& sk = a.skeleton();
  MotionFrame f, g;
  double worst_m = 0;
  std::string worst_joint;
  for (int i = 0; i <= 200; ++i) {
    const double t = 3 + 4.0 * i / 200;
    a.Evaluate(t, f);
    straight.Evaluate(t, g);
    for (size_t k = 1; k < sk.joints.size(); ++k) {
      const int pk = sk.joints[k].parent;
      const double d = std::abs(Dist(f.world_m[k], f.world_m[pk]) - Dist(g.world_m[k], g.world_m[pk]));
      if (d > worst_m) worst_m = d, worst_joint = sk.joints[k].name;
    }
  }
  fmt::print("largest bone length change on a 2 m circle: {:.3g} mm ({})\n", worst_m * 1e3,
             worst_joint);
  EXPECT_LT(worst_m, 1e-6);
}

// The lookups a frame makes from a hint (MapFrameToPath's) give the same
// bits as the full search, from any hint, before, after and on the path's
// standing stretches (where many samples share one arc length).
TEST(Turning, PathLookupsFromAHintGiveTheSameBitsAsTheFullSearch) {
  const Animation a = LoadText("duration 9\n0 0\n2 2 turn 1.3 rad/s ease\n5 2 turn -1 rad/s\n"
                               "6 0 hold\n7 0\n8 1.5 turn 0.5 rad/s\n");
  const GroundPath& path = a.path();
  const double end_m = a.speed().DistanceAt(9);
  std::mt19937 random(14);
  std::uniform_real_distribution<double> s_of(-1, end_m + 1);
  std::uniform_int_distribution<size_t> hint_of(0, 1000);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    const double s = i % 10 == 0 ? a.speed().DistanceAt(6.5) : s_of(random);  // a standing stretch
    size_t hint = hint_of(random), hint2 = hint;
    Vec3 p, q;
    double h = 0, g = 0;
    path.At(s, p, h);
    path.At(s, q, g, hint);
    ASSERT_EQ(p, q) << s;
    ASSERT_EQ(h, g) << s;
    ASSERT_EQ(path.HeadingAtS(s), path.HeadingAtS(s, hint2)) << s;
    ++checked;
  }
  EXPECT_EQ(checked, 20000);
}

// The map's lookups (GroundPath::Direction: each sample's stored direction
// turned by a short series) give At's point and heading to round-off, on a
// path that curves both ways, stands, and turns on the spot.
TEST(Turning, TheMapsDirectionLookupsAgreeWithAtToRoundOff) {
  const Animation curvy = LoadText("duration 9\n0 0\n2 2 turn 1.3 rad/s ease\n5 2 turn -1 rad/s\n"
                                   "6 0 hold\n7 0\n8 1.5 turn 0.5 rad/s\n");
  const Animation spot = LoadSpotSceneForLookups();
  double worst_m = 0, worst_rad = 0;
  for (const Animation* a : {&curvy, &spot}) {
    const GroundPath& path = a->path();
    const double end_m = a->speed().DistanceAt(a->script().DurationS());
    size_t hint = 0;
    for (int i = 0; i <= 20000; ++i) {
      const double s = -1 + (end_m + 2) * i / 20000;
      const GroundPath::Span span = path.SpanAt(s);
      Vec3 p, q;
      double h = 0, c = 0, sn = 0;
      path.At(s, span, p, h, hint);
      path.Direction(s, span, q, true, c, sn, hint);
      worst_m = std::max(worst_m, Dist(p, q));
      worst_rad = std::max({worst_rad, std::abs(c - std::cos(h)), std::abs(sn - std::sin(h))});
    }
  }
  fmt::print("Direction against At: {:.3g} m, {:.3g} in the direction's cosine and sine\n",
             worst_m, worst_rad);
  EXPECT_LT(worst_m, 1e-13);
  EXPECT_LT(worst_rad, 1e-15);
}

TEST(Turning, ATurnTighterThanTheDogCanMakeIsRefusedAtItsKey) {
  // Galloping at 6 m/s the paws' grip (mu 0.7) allows no radius under
  // 36 / (0.7 * 9.81) = 5.24 m; 90 deg/s at 6 m/s is 3.82 m.
  EXPECT_EQ(Refusal("0 6 turn 90 deg/s\n2 6 turn 90 deg/s\n", "tight.txt"),
            "tight.txt:1:10: turn 90 deg/s at 6 m/s is a radius of 3.82 m (at 0 s, gallop), "
            "tighter than the 5.24 m the dog can turn at that speed ([turn] of its dog "
            "file), expected at most 65.58 deg/s");
  // The per-gait floor: a 0.5 m circle at a trot (the default dog's least is 0.8 m).
  {
    const std::string what =
        Refusal("duration 6\n0 0\n2 2.4 turn 4.8 rad/s ease\n6 2.4 turn 4.8 rad/s\n", "tight.txt");
    EXPECT_EQ(what.rfind("tight.txt:3:12: turn ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;  // one stretch, one message
    EXPECT_NE(what.find("is a radius of 0.5 m"), std::string::npos) << what;
    EXPECT_NE(what.find("tighter than the 0.8 m the dog can turn"), std::string::npos) << what;
  }
}

TEST(Turning, AScriptWithoutTurnsIsPosedExactlyAsBefore) {
  const Animation a = LoadText("duration 6\n0 0\n1 2.4 turn 0 deg/s ease\n6 2.4\n");
  EXPECT_FALSE(a.Turns());  // a zero rate is no turn
  EXPECT_TRUE(a.script().turns.empty());
  for (long long k = 0; k < a.FrameCount(); k += 7) {
    const Pose mine = a.PoseAt(k);
    const Pose model = a.body().PoseAt(a.timeline(), a.speed(), a.track(), a.FrameTimeS(k));
    ASSERT_EQ(mine.world_m.size(), model.world_m.size());
    for (size_t j = 0; j < mine.world_m.size(); ++j) EXPECT_EQ(mine.world_m[j], model.world_m[j]);
    const PathPlace p = a.PlaceAt(k);
    EXPECT_EQ(p.heading_rad, 0);
    EXPECT_EQ(p.x_m, a.TravelM(k));
  }
}

TEST(Turning, FramesArePureFunctionsOfTheirTime) {
  const Animation a = LoadText(Circle(2.4, 2.0, 2, 8));
  MotionFrame f, g;
  a.Evaluate(7.3, f);
  for (double t : {0.5, 3.0, 7.9}) a.Evaluate(t, g);
  a.Evaluate(7.3, g);
  for (int j = 0; j < kMaxDogJoints; ++j) EXPECT_EQ(f.world_m[j], g.world_m[j]);
}

TEST(Turning, TheTraceGainsTheRootAndHeadingOnlyWhenTheScriptTurns) {
  const Animation turning = LoadText(Circle(2.4, 2.0, 2, 4));
  std::ostringstream out;
  WriteTrace(turning, {0, 90}, out);
  const std::string text = out.str();
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_NE(header.find(",RF_scapula_z,root_x,root_z,heading_deg"), std::string::npos) << header;
  // Frame 90 (3 s): the last three cells are the path's place.
  const PathPlace p = turning.PlaceAt(90);
  const std::string row = text.substr(text.rfind('\n', text.size() - 2) + 1);
  EXPECT_NE(row.find(fmt::format(",{:.6f},{:.6f},{:.6f}\n", p.x_m, p.z_m,
                                 p.heading_rad * 180 / kPi)),
            std::string::npos)
      << row;
  const Animation straight = LoadText("duration 4\n0 0\n2 2.4 ease\n");
  std::ostringstream plain;
  WriteTrace(straight, {0}, plain);
  EXPECT_EQ(plain.str().find("root_x"), std::string::npos);
  EXPECT_EQ(plain.str().substr(0, plain.str().find('\n')).size(),
            header.size() - std::string(",root_x,root_z,heading_deg").size());
}

TEST(Turning, FixedAndThreeQuarterCamerasFrameTheWholeTrackAndFollowKeepsTheDogCentred) {
  const Animation a = LoadText(
      "duration 13\n0 0\n1.5 2.0 turn 1.3333 rad/s ease\n5.31 2.0 turn 1.3333 rad/s\n"
      "5.91 2.0 turn -1.3333 rad/s\n10.32 2.0 turn -1.3333 rad/s\n10.92 2.0 ease\n12.5 0\n");
  const int w = 640, h = 360;
  const std::vector<Vec3> track = a.GroundTrackM();
  ASSERT_GT(track.size(), 100u);
  for (CameraKind kind : {CameraKind::kFixed, CameraKind::kThreeQuarter}) {
    const CameraTrack cameras(a, kind, w, h);
    for (long long k : {0LL, 150LL, 300LL, a.FrameCount() - 1}) {
      const Camera c = cameras.At(a.PlaceAt(k));
      for (const Vec3& p : track) {
        const Vec2 px = c.ToPixel(p);
        EXPECT_TRUE(px.x >= 0 && px.x <= w && px.y >= 0 && px.y <= h)
            << static_cast<int>(kind) << " frame " << k << ": " << px.x << ", " << px.y;
      }
      // The whole dog too.
      for (const Vec3& p : a.PoseAt(k).world_m) {
        const Vec2 px = c.ToPixel(p);
        EXPECT_TRUE(px.x >= 0 && px.x <= w && px.y >= 0 && px.y <= h) << static_cast<int>(kind);
      }
    }
  }
  // Follow: from the dog's left whatever its heading, the root's ground point
  // a fixed offset from the image's centre line.
  const CameraTrack follow(a, CameraKind::kFollow, w, h);
  const double x0 = follow.At(a.PlaceAt(0)).ToPixel({a.PlaceAt(0).x_m, 0, a.PlaceAt(0).z_m}).x;
  for (long long k = 0; k < a.FrameCount(); k += 13) {
    const PathPlace p = a.PlaceAt(k);
    const Camera c = follow.At(p);
    EXPECT_NEAR(c.ToPixel({p.x_m, 0, p.z_m}).x, x0, 1e-6);
    EXPECT_EQ(c.NearSide({p.x_m, 0.3, p.z_m}), BodySide::kLeft);
  }
}

// Largest frame-to-frame change of a joint's velocity (second difference at
// 30 fps) over the script, legs below the shoulder and hip left out (a swing
// paw's is its flight's).
double LargestJerkM(const Animation& a) {
  const DogJoints& j = a.body().joints();
  std::array<bool, kMaxDogJoints> leg{};
  for (int l = 0; l < kLegCount; ++l) {
    for (int k = 1; k < 4; ++k) leg[j.leg[l][k]] = true;
  }
  std::vector<MotionFrame> f(3);
  double worst = 0;
  for (long long k = 0; k < a.FrameCount(); ++k) {
    a.Evaluate(a.FrameTimeS(k), f[k % 3]);
    if (k < 2) continue;
    const MotionFrame &c = f[k % 3], &b = f[(k + 2) % 3], &p = f[(k + 1) % 3];
    for (size_t i = 0; i < a.skeleton().joints.size(); ++i) {
      if (!leg[i]) worst = std::max(worst, Length(c.world_m[i] - b.world_m[i] * 2 + p.world_m[i]));
    }
  }
  return worst;
}

TEST(Turning, TheFigureOfEightsReversalsAddNoJumps) {
  const std::string keys[] = {"1.5 2.0 turn 1.3333 rad/s ease", "5.31 2.0 turn 1.3333 rad/s",
                              "5.91 2.0 turn -1.3333 rad/s", "10.32 2.0 turn -1.3333 rad/s"};
  std::string turning = "duration 13\n0 0\n", straight = turning;
  for (const std::string& k : keys) {
    turning += k + "\n";
    straight += k.substr(0, k.find(" turn")) + (k.find("ease") != std::string::npos ? " ease" : "") + "\n";
  }
  turning += "10.92 2.0 ease\n12.5 0\n";
  straight += "10.92 2.0 ease\n12.5 0\n";
  const double bent = LargestJerkM(LoadText(turning)), flat = LargestJerkM(LoadText(straight));
  fmt::print("largest frame-to-frame velocity change of a trunk, head or tail joint: figure of "
             "eight {:.2f} cm, the same speeds straight {:.2f} cm\n",
             bent * 100, flat * 100);
  EXPECT_LT(bent, 1.1 * flat);
}

// ---- Turning on the spot (docs/motion.md, "Turning on the spot") ----

// The scene's script: a walk along +x, a stop, 180 deg to the left on the
// spot at up to 90 deg/s (eased in and out from and to a stand), a stand and
// a walk back.
constexpr const char* kSpotScene = DOGWALK_SOURCE_DIR "/scenes/turn-on-spot.txt";
constexpr double kSpinFromS = 5.5, kSpinToS = 8.5;

Animation LoadSpotScene() { return Animation::Load(ParseScript(ReadTextFile(kSpotScene), kSpotScene)); }

// The trunk's heading in the world: from the pelvis to the withers, on the ground.
double TrunkHeadingRad(const Animation& a, const MotionFrame& f) {
  const Vec3 d = f.world_m[a.body().joints().withers] - f.world_m[a.body().joints().pelvis];
  return std::atan2(d.z, d.x);
}

double WrapRad(double x) { return std::remainder(x, 2 * kPi); }

TEST(Turning, OnTheSpotTheRootStaysAndTheHeadingFollowsTheRateExactly) {
  const Animation a = LoadSpotScene();
  ASSERT_TRUE(a.Turns());
  ASSERT_EQ(a.path().spins().size(), 1u);
  const SpeedCurve turn = TurnCurve(a.script());
  MotionFrame f;
  a.Evaluate(kSpinFromS, f);
  const Vec3 stop = f.root_m;
  double heading_err_deg = 0, trunk_err_deg = 0, root_moved_m = 0, place_moved_m = 0;
  for (int i = 0; i <= 600; ++i) {
    const double t = kSpinFromS - 0.5 + (kSpinToS - kSpinFromS + 1.0) * i / 600;
    const double exact = turn.DistanceAt(t);  // the integral of the rate
    const PathPlace p = a.path().PlaceAt(t);
    heading_err_deg = std::max(heading_err_deg, std::abs(WrapRad(p.heading_rad - exact)) * 180 / kPi);
    a.Evaluate(t, f);
    trunk_err_deg = std::max(trunk_err_deg, std::abs(WrapRad(TrunkHeadingRad(a, f) - exact)) * 180 / kPi);
    root_moved_m = std::max(root_moved_m, std::hypot(f.root_m.x - stop.x, f.root_m.z - stop.z));
    place_moved_m = std::max(place_moved_m, std::hypot(p.x_m - stop.x, p.z_m - stop.z));
  }
  EXPECT_NEAR(turn.DistanceAt(kSpinToS), kPi, 1e-12);  // the scene turns round
  fmt::print("turn on the spot: heading error {:.3g} deg (path), {:.3g} deg (trunk, pelvis to "
             "withers); root moved {:.3g} mm, path place {:.3g} mm\n",
             heading_err_deg, trunk_err_deg, root_moved_m * 1e3, place_moved_m * 1e3);
  EXPECT_LT(heading_err_deg, 0.1);
  EXPECT_LT(trunk_err_deg, 0.1);
  EXPECT_LT(root_moved_m, 1e-3);
  EXPECT_LT(place_moved_m, 1e-3);
  // It walks off the way it now faces: back along -x past where it started from.
  const PathPlace end = a.path().PlaceAt(a.script().DurationS());
  EXPECT_NEAR(end.heading_rad, kPi, 1e-12);
  EXPECT_LT(end.x_m, stop.x - 2.5);
  EXPECT_NEAR(end.z_m, 0, 1e-9);
}

// World places of a leg's touch-downs within [t0, t1], and when.
std::vector<Vec3> PlantsIn(const Animation& a, int leg, double t0, double t1,
                           std::vector<double>* when = nullptr) {
  std::vector<Vec3> out;
  MotionFrame f;
  bool was = true;
  for (double t = t0; t <= t1; t += 1.0 / 1000) {
    const bool stance = a.timeline().At(t).legs[leg].stance;
    if (stance && !was) {
      a.Evaluate(t, f);
      out.push_back(f.world_m[a.body().joints().leg[leg][3]]);
      if (when != nullptr) when->push_back(t);
    }
    was = stance;
  }
  return out;
}

TEST(Turning, OnTheSpotTheLegsWalkRoundTheHindquarters) {
  const Animation a = LoadSpotScene();
  // The legs walk in the walk's footfall order while it turns.
  for (double t = 6.6; t < 8.3; t += 0.05) ASSERT_EQ(a.timeline().At(t).gait, Gait::kWalk) << t;
  std::array<double, kLegCount> first_lift{};
  double fore_step = 0, hind_step = 0;
  MotionFrame f;
  for (int leg = 0; leg < kLegCount; ++leg) {
    std::vector<double> when;
    const std::vector<Vec3> plants = PlantsIn(a, leg, kSpinFromS, kSpinToS + 0.6, &when);
    ASSERT_GE(plants.size(), 2u) << leg;  // it steps, it does not spin on planted paws
    double step = 0;
    for (size_t i = 1; i < plants.size(); ++i) step += Dist(plants[i], plants[i - 1]);
    step /= plants.size() - 1;
    (IsFore(static_cast<Leg>(leg)) ? fore_step : hind_step) += step / 2;
    for (double t = kSpinFromS; t < kSpinToS; t += 1.0 / 1000) {
      if (!a.timeline().At(t).legs[leg].stance) {
        first_lift[leg] = t;
        break;
      }
    }
    // Every plant of the steady turn is where the paw stands from the pivot:
    // the paws walk round it (the first and last steps land a stride's
    // part ahead, as a walk's do when it starts and stops).
    a.Evaluate(kSpinFromS, f);
    const Vec3 pivot = f.root_m;
    const double stand_r = std::hypot(a.body().StandPawAheadM(leg), a.body().StandPawSideM(leg));
    int steady = 0;
    for (size_t i = 0; i < plants.size(); ++i) {
      if (when[i] < 6.6 || when[i] > 7.4) continue;
      EXPECT_NEAR(std::hypot(plants[i].x - pivot.x, plants[i].z - pivot.z), stand_r, 1e-9) << leg;
      ++steady;
    }
    EXPECT_GE(steady, 1) << leg;
    fmt::print("leg {}: stands {:.3f} m ahead of the pivot, {:.3f} m to its left ({:.3f} m from it)\n",
               leg, a.body().StandPawAheadM(leg), a.body().StandPawSideM(leg), stand_r);
  }
  fmt::print("turn on the spot: mean step fore {:.3g} m, hind {:.3g} m; first lift-offs LF {:.3f} "
             "RF {:.3f} LH {:.3f} RH {:.3f} s\n",
             fore_step, hind_step, first_lift[0], first_lift[1], first_lift[2], first_lift[3]);
  // Pivoting about the hindquarters: the fore paws walk round, the hind ones step in place.
  EXPECT_GT(fore_step, 3 * hind_step);
  EXPECT_GT(fore_step, 0.1);
  // The walk's lateral sequence, LH -> LF -> RH -> RF (the dog file's
  // lift_off_phase), here from the LF it starts with.
  EXPECT_LT(first_lift[0], first_lift[3]);
  EXPECT_LT(first_lift[3], first_lift[1]);
  EXPECT_LT(first_lift[1], first_lift[2]);
}

TEST(Turning, OnTheSpotPlantedPawsStayPlantedAndBonesKeepTheirLengths) {
  const Animation a = LoadSpotScene();
  const Slide s = MeasureSlide(a, a.script().DurationS());
  fmt::print("turn on the spot: {} stances, max slide {:.3g} mm, lowest paw {:.3g} mm\n",
             s.stances, s.max_m * 1e3, s.min_y_m * 1e3);
  EXPECT_GT(s.stances, 30);
  EXPECT_LT(s.max_m, 1e-3);
  EXPECT_GT(s.min_y_m, -1e-3);
  // Every bone keeps its posed length (the legs are solved again with theirs).
  const Skeleton& sk = a.skeleton();
  MotionFrame f, posed;
  double worst_m = 0;
  for (int i = 0; i <= 300; ++i) {
    const double t = 4 + 6.0 * i / 300;
    a.Evaluate(t, f);
    a.body().Evaluate(a.timeline(), a.speed(), a.track(), t, posed);
    for (size_t k = 1; k < sk.joints.size(); ++k) {
      const int pk = sk.joints[k].parent;
      worst_m = std::max(worst_m, std::abs(Dist(f.world_m[k], f.world_m[pk]) -
                                           Dist(posed.world_m[k], posed.world_m[pk])));
    }
  }
  fmt::print("turn on the spot: largest bone length change {:.3g} mm\n", worst_m * 1e3);
  EXPECT_LT(worst_m, 1e-6);
}

TEST(Turning, OnTheSpotTooFastACurvedApproachOrAReversalIsRefusedAtItsKey) {
  // The default dog's walk steps at most 1.39 m/s (walk_to_trot_froude 0.55)
  // with its fore paws about 0.43 m from the pivot: about 180 deg/s.
  const SpotTurn spot = SpotTurnOf(LoadText("duration 1\n0 0\n").body(), DefaultDog().gait);
  const double max_degps = spot.max_rate_radps * 180 / kPi;
  fmt::print("turn on the spot: fore paws {:.3g} m from the pivot, at most {:.4g} deg/s\n",
             spot.radius_m, max_degps);
  EXPECT_GT(max_degps, 150);
  EXPECT_LT(max_degps, 200);
  {
    const std::string what = Refusal("duration 4\n0 0\n1 0 turn 300 deg/s\n3 0\n", "spin.txt");
    EXPECT_EQ(what.rfind("spin.txt:3:10: turn ", 0), 0u) << what;
    EXPECT_NE(what.find("on the spot"), std::string::npos) << what;
    EXPECT_NE(what.find(fmt::format("expected at most {:.4g} deg/s", max_degps)), std::string::npos)
        << what;
  }
  EXPECT_NO_THROW(LoadText(fmt::format("duration 4\n0 0\n1 0 turn {} deg/s\n3 0\n",
                                       0.99 * max_degps)));
  // Walking a curve right up to the stop: the body cannot pivot from a bent path.
  {
    const std::string what =
        Refusal("duration 8\n0 0\n1 0.8 turn 60\n2 0\n3 0 turn 60\n5 0\n", "bent.txt");
    EXPECT_EQ(what.rfind("bent.txt:", 0), 0u) << what;
    EXPECT_NE(what.find("turn on the spot from 2 s"), std::string::npos) << what;
    EXPECT_NE(what.find("before it"), std::string::npos) << what;
  }
  {
    const std::string what =
        Refusal("duration 8\n0 0\n1 0 turn 60\n2 0 turn -60\n3 0\n", "reverse.txt");
    EXPECT_EQ(what.rfind("reverse.txt:4:10: turn on the spot reverses", 0), 0u) << what;
  }
}

TEST(Turning, OnTheSpotSlowHeldAndEndlessTurnsStayPlanted) {
  std::vector<std::pair<std::string, Animation>> cases;
  // 5 deg/s: R |rate| is 0.04 m/s, below the walk's start speed; it steps at
  // twice that (SpotTurn::min_stepping_mps), in smaller steps.
  cases.emplace_back("slow", LoadText("duration 12\n0 0\n1 0 turn 5\n10 0 turn 5\n11 0\n"));
  // Held: the rate steps to 40 deg/s from a stand and back to 0.
  cases.emplace_back("held", LoadText("duration 6\n0 0\n1 0 turn 40 hold\n3 0 turn 0\n"));
  // From t = 0, and turning on past the last key.
  cases.emplace_back("endless", LoadText("duration 6\n0 0 turn -120\n"));
  for (const auto& [name, a] : cases) {
    ASSERT_EQ(a.path().spins().size(), 1u) << name;
    const Slide s = MeasureSlide(a, a.script().DurationS());
    fmt::print("turn on the spot, {}: {} stances, max slide {:.3g} mm, lowest paw {:.3g} mm\n",
               name, s.stances, s.max_m * 1e3, s.min_y_m * 1e3);
    EXPECT_LT(s.max_m, 1e-3) << name;
    EXPECT_GT(s.min_y_m, -1e-3) << name;
    EXPECT_GT(s.stances, 12) << name;  // it steps round, not on planted paws
    MotionFrame f;
    a.Evaluate(a.script().DurationS(), f);
    EXPECT_LT(std::hypot(f.root_m.x, f.root_m.z), 1e-9) << name;  // it never left the spot
    const double turned = TurnCurve(a.script()).DistanceAt(a.script().DurationS());
    EXPECT_LT(std::abs(WrapRad(TrunkHeadingRad(a, f) - turned)) * 180 / kPi, 0.1) << name;
    for (int leg = 0; leg < kLegCount; ++leg) {
      // Every leg reaches its paw: it steps rather than stretching after the
      // turn. (A fore leg may straighten onto the line to its paw near the
      // end of its reach, which the IK reports as not reached: the paw is
      // still on its target, so what is checked is the distance.)
      for (double t = 0; t <= a.script().DurationS(); t += 0.05) {
        a.Evaluate(t, f);
        ASSERT_LT(f.ik_short_m[leg], 1e-6) << name << " leg " << leg << " at " << t;
      }
    }
  }
}

// A random turning script (RandomTurningScript's first 6 s), then straight
// for 2 s, a stop, a random turn on the spot (either way, up to 0.9 of the
// limit, eased in and out), a stand and a straight walk off.
Script RandomSpotScript(unsigned seed) {
  static const DefaultDog dog;
  Script script = RandomTurningScript(seed, 6);
  std::vector<SpeedKey> keys;
  for (const SpeedKey& k : script.keys) {
    if (k.time_s < 5.5) keys.push_back(k);
  }
  std::erase_if(script.turns, [&](const TurnKey& t) { return t.key_index >= keys.size(); });
  std::mt19937 rng(seed * 104729u);
  std::uniform_real_distribution<double> unit(0, 1);
  static const double max_rate =
      SpotTurnOf(Animation::Load(ParseScript("duration 1\n0 0\n", "s.txt")).body(), dog.gait).max_rate_radps;
  const double v = 0.6 + 1.5 * unit(rng);
  const double rate = (unit(rng) < 0.5 ? -1 : 1) * (0.2 + 0.7 * unit(rng)) * max_rate;
  const double hold = 0.5 + 2 * unit(rng);
  const auto key = [&](double t, double speed, Segment seg) {
    SpeedKey k;
    k.time_s = t, k.speed_mps = speed, k.to_next = seg;
    keys.push_back(k);
  };
  key(6, v, Segment::kLinear);  // the turn goes to 0 here
  key(8, v, Segment::kEase);
  key(9.5, 0, Segment::kLinear);
  key(10, 0, Segment::kEase);
  key(10.8, 0, Segment::kLinear);
  script.turns.push_back({keys.size() - 1, rate, {}});
  key(10.8 + hold, 0, Segment::kEase);
  script.turns.push_back({keys.size() - 1, rate, {}});
  key(11.6 + hold, 0, Segment::kLinear);
  key(12 + hold, 0, Segment::kEase);
  key(13.5 + hold, v, Segment::kLinear);
  script.keys = keys;
  script.duration_s.value = 16 + hold;
  return script;
}

TEST(Turning, RandomScriptsWithTurnsOnTheSpotStayPlantedAndArePure) {
  double worst = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Animation a = Animation::Load(RandomSpotScript(seed));
    ASSERT_EQ(a.path().spins().size(), 1u) << seed;
    const Slide s = MeasureSlide(a, a.script().DurationS());
    fmt::print("random spot turn {}: {} stances, max slide {:.3g} mm, lowest paw {:.3g} mm\n",
               seed, s.stances, s.max_m * 1e3, s.min_y_m * 1e3);
    EXPECT_GT(s.stances, 30) << seed;
    EXPECT_LT(s.max_m, 1e-3) << seed;
    EXPECT_GT(s.min_y_m, -1e-3) << seed;
    worst = std::max(worst, s.max_m);
    // A frame is the same whatever was evaluated before it, and the same
    // script loaded again gives the same bits.
    const Animation b = Animation::Load(RandomSpotScript(seed));
    MotionFrame f, g;
    const double t = 11 + 0.37 * seed;
    a.Evaluate(t, f);
    for (double u : {0.5, 15.0, 9.9}) b.Evaluate(u, g);
    b.Evaluate(t, g);
    for (int k = 0; k < kMaxDogJoints; ++k) ASSERT_EQ(f.world_m[k], g.world_m[k]) << seed;
  }
  fmt::print("worst stance slide on the random spot-turn scripts: {:.3g} mm\n", worst * 1e3);
}

}  // namespace
}  // namespace dogwalk::testing
