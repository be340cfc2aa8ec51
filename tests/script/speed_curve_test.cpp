// SpeedCurve against closed-form integrals, and the real binary's trace
// against the script: speed_curve.h promises DistanceAt is the exact integral
// of SpeedAt, and the stance-travel and paw-contact tests measure with that
// same DistanceAt, so only an outside oracle can catch a wrong integral.
#include "dogwalk/script/speed_curve.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>

#include "cli/run_binary.h"

namespace dogwalk {
namespace {

SpeedCurve Curve(const std::vector<std::tuple<double, double, Segment>>& keys) {
  std::vector<SpeedKey> out;
  for (const auto& [t, v, seg] : keys) out.push_back({t, v, seg, {}});
  return SpeedCurve(out);
}

// Relative to the numbers involved (metres of tens, doubles): only rounding.
constexpr double kExact = 1e-12;

TEST(SpeedCurveTest, NoKeysStandsStill) {
  const SpeedCurve c(std::vector<SpeedKey>{});
  EXPECT_EQ(c.SpeedAt(3), 0.0);
  EXPECT_EQ(c.DistanceAt(3), 0.0);
}

TEST(SpeedCurveTest, OneKeyHoldsItsSpeedForAllTime) {
  const SpeedCurve c = Curve({{2, 1.5, Segment::kLinear}});
  for (double t : {0.0, 1.0, 2.0, 7.5}) {
    EXPECT_EQ(c.SpeedAt(t), 1.5) << t;
    EXPECT_NEAR(c.DistanceAt(t), 1.5 * t, kExact) << t;
  }
}

TEST(SpeedCurveTest, LinearSegmentIsTheTrapezoidAndTheFirstAndLastSpeedsHold) {
  // 1 m/s held from t = 0 to the first key at 2 s, linear to 3 m/s at 6 s, then held.
  const SpeedCurve c = Curve({{2, 1.0, Segment::kLinear}, {6, 3.0, Segment::kLinear}});
  EXPECT_EQ(c.SpeedAt(0.5), 1.0);
  EXPECT_NEAR(c.DistanceAt(0.5), 0.5, kExact);  // before the first key
  EXPECT_NEAR(c.DistanceAt(2), 2.0, kExact);
  EXPECT_NEAR(c.SpeedAt(3), 1.5, kExact);
  // Inside: v0 (t - a) + (v1 - v0) (t - a)^2 / (2 (b - a)).
  for (double t : {2.5, 3.0, 4.0, 5.9}) {
    const double d = t - 2;
    EXPECT_NEAR(c.DistanceAt(t), 2.0 + 1.0 * d + 2.0 * d * d / 8, kExact) << t;
  }
  // The whole segment: the trapezoid (v0 + v1) / 2 * (b - a) = 8 m.
  EXPECT_NEAR(c.DistanceAt(6) - c.DistanceAt(2), 8.0, kExact);
  // After the last key: its speed holds.
  EXPECT_EQ(c.SpeedAt(9), 3.0);
  EXPECT_NEAR(c.DistanceAt(9), 10.0 + 3.0 * 3, kExact);
  EXPECT_EQ(c.MinSpeedMps(), 1.0);
  EXPECT_EQ(c.MaxSpeedMps(), 3.0);
}

TEST(SpeedCurveTest, EaseSegmentIsSmoothstepAndCoversTheSameDistanceAsLinear) {
  // Smoothstep s(u) = 3u^2 - 2u^3, so v = v0 + (v1 - v0) s(u) and
  //   distance(u) = span (v0 u + (v1 - v0) (u^3 - u^4 / 2)),
  // which at u = 1 is (v0 + v1) / 2 * span exactly, as a linear ramp.
  const double a = 1, b = 4, v0 = 0.5, v1 = 6.5, span = b - a;
  const SpeedCurve c = Curve({{a, v0, Segment::kEase}, {b, v1, Segment::kLinear}});
  const double before = v0 * a;
  for (double u : {0.0, 0.1, 0.25, 0.5, 0.8, 1.0}) {
    const double t = a + u * span;
    EXPECT_NEAR(c.SpeedAt(t), v0 + (v1 - v0) * (3 * u * u - 2 * u * u * u), kExact) << u;
    EXPECT_NEAR(c.DistanceAt(t), before + span * (v0 * u + (v1 - v0) * (u * u * u - u * u * u * u / 2)),
                kExact)
        << u;
  }
  EXPECT_NEAR(c.DistanceAt(b) - c.DistanceAt(a), (v0 + v1) / 2 * span, kExact);
  // Half way, by symmetry of smoothstep: half the speed change, and less than
  // half the distance (the ease starts slowly): v0 span/2 + dv span (1/8 - 1/32).
  EXPECT_NEAR(c.SpeedAt(a + span / 2), (v0 + v1) / 2, kExact);
  EXPECT_NEAR(c.DistanceAt(a + span / 2) - before, v0 * span / 2 + (v1 - v0) * span * 3 / 32, kExact);
  // Zero acceleration at both keys: the speed change over 1 ms is O(ms^2).
  EXPECT_LT(std::abs(c.SpeedAt(a + 1e-3) - v0), (v1 - v0) * 3 * 1e-6 / (span * span) * 1.01);
  EXPECT_LT(std::abs(c.SpeedAt(b - 1e-3) - v1), (v1 - v0) * 3 * 1e-6 / (span * span) * 1.01);
  EXPECT_NEAR(c.DistanceAt(7) - c.DistanceAt(b), v1 * 3, kExact);
}

TEST(SpeedCurveTest, HoldSegmentKeepsItsSpeedThenSteps) {
  const SpeedCurve c = Curve({{0, 2.0, Segment::kHold}, {3, 0.5, Segment::kLinear}});
  EXPECT_EQ(c.SpeedAt(2.999), 2.0);
  EXPECT_EQ(c.SpeedAt(3), 0.5);
  EXPECT_NEAR(c.DistanceAt(1.5), 3.0, kExact);
  EXPECT_NEAR(c.DistanceAt(3), 2.0 * 3, kExact);  // v0 * span, not the trapezoid
  EXPECT_NEAR(c.DistanceAt(5), 6.0 + 0.5 * 2, kExact);
}

// A script of every kind, cut at arbitrary times, against a fine midpoint sum
// of SpeedAt: an oracle that knows nothing of the closed forms.
TEST(SpeedCurveTest, DistanceIsTheIntegralOfSpeedEverywhere) {
  const SpeedCurve c = Curve({{0.4, 0.0, Segment::kEase},
                              {1.7, 0.9, Segment::kLinear},
                              {3.0, 2.4, Segment::kHold},
                              {4.1, 6.5, Segment::kEase},
                              {5.5, 1.2, Segment::kLinear},
                              {6.0, 1.2, Segment::kHold},
                              {7.25, 0.0, Segment::kLinear}});
  const double h = 1e-5;
  double sum = 0, worst = 0;
  long long k = 0;  // steps summed; time k * h, not an accumulated float
  for (double check : {0.2, 0.4, 1.0, 1.7, 2.33, 3.0, 3.5, 4.1, 4.9, 5.5, 6.0, 6.6, 7.25, 8.0}) {
    for (const long long n = std::llround(check / h); k < n; ++k) sum += c.SpeedAt((k + 0.5) * h) * h;
    // A hold's step costs at most jump * h / 2 of the midpoint sum.
    EXPECT_NEAR(c.DistanceAt(check), sum, 1e-5) << check;
    worst = std::max(worst, std::abs(c.DistanceAt(check) - sum));
  }
  fmt::print("DistanceAt vs a midpoint sum of SpeedAt (h = 10 us): worst {:.2e} m\n", worst);
}

// --- end to end: the real binary's trace, nothing else ---------------------

struct Csv {
  std::map<std::string, size_t> column;
  std::vector<std::vector<std::string>> rows;
  double Num(size_t row, const std::string& name) const { return std::stod(rows[row][column.at(name)]); }
  const std::string& Cell(size_t row, const std::string& name) const { return rows[row][column.at(name)]; }
};

Csv ParseCsv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::istringstream s(l);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  for (size_t i = 0; i < header.size(); ++i) csv.column[header[i]] = i;
  while (std::getline(in, line)) csv.rows.push_back(split(line));
  return csv;
}

// Stand 1 s, ease up to v by 3 s, then steady v to the end (16 s). Over the
// steady gait the pelvis must advance v per second. A real dog's pelvis surges
// and lags within a stride (and a model may add that), so the advance is
// measured between LF lift-offs, a whole number of strides apart: any
// within-stride motion cancels and only the mean speed remains. The lift-off
// times come from the trace's LF_phase column (linear in time in a steady
// gait, so a wrap between two rows is interpolated), the pelvis between rows
// linearly (error ~ dt^2 times its acceleration, micrometres).
TEST(SpeedCurveTraceTest, ThePelvisAdvancesAtTheScriptedSpeedInEverySteadyGait) {
  struct Case {
    const char* gait;
    double speed_mps;
  };
  for (const Case& c : {Case{"walk", 0.9}, Case{"trot", 2.4}, Case{"gallop", 6.5}}) {
    testing::TempDir dir;
    const std::string v = fmt::format("{}", c.speed_mps);
    const std::string script = dir.Write("s.txt", "duration 16\n0 0\n1 0 ease\n3 " + v + "\n");
    const testing::RunResult r = testing::RunDogwalk({"trace", script, "-o", "-"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Csv csv = ParseCsv(r.out);
    ASSERT_EQ(csv.rows.size(), 480u) << c.gait;
    // Lift-offs of LF inside the steady gait at the scripted speed.
    std::vector<std::pair<double, double>> lift_offs;  // time_s, pelvis_x
    const std::string speed_cell = fmt::format("{:.6f}", c.speed_mps);
    auto steady = [&](size_t i) {
      return csv.Cell(i, "gait") == c.gait && csv.Cell(i, "connecting") == "0" &&
             csv.Cell(i, "speed_mps") == speed_cell;
    };
    for (size_t i = 0; i + 1 < csv.rows.size(); ++i) {
      if (!steady(i) || !steady(i + 1)) continue;
      const double p0 = csv.Num(i, "LF_phase"), p1 = csv.Num(i + 1, "LF_phase");
      if (p1 >= p0) continue;
      const double t0 = csv.Num(i, "time_s"), t1 = csv.Num(i + 1, "time_s");
      const double w = (1 - p0) / ((1 - p0) + p1);
      const double x0 = csv.Num(i, "pelvis_x"), x1 = csv.Num(i + 1, "pelvis_x");
      lift_offs.push_back({t0 + w * (t1 - t0), x0 + w * (x1 - x0)});
    }
    ASSERT_GE(lift_offs.size(), 6u) << c.gait << ": too few steady strides in the trace";
    const auto [ta, xa] = lift_offs.front();
    const auto [tb, xb] = lift_offs.back();
    const double want = c.speed_mps * (tb - ta);
    const double error = (xb - xa - want) / want;
    // And the whole run, stand and eased ramp included: the pelvis's advance
    // from the first row to the last is the script's closed-form integral,
    // 0 standing + v (3 - 1) / 2 eased + v (t - 3) steady.
    const size_t last = csv.rows.size() - 1;
    const double whole_want = c.speed_mps * (3 - 1) / 2 + c.speed_mps * (csv.Num(last, "time_s") - 3);
    const double whole_error = (csv.Num(last, "pelvis_x") - csv.Num(0, "pelvis_x") - whole_want) / whole_want;
    fmt::print("{} at {} m/s: {} strides over {:.3f} s, pelvis advance {:.6f} m vs v dt {:.6f} m "
               "({:+.1e}); whole run {:+.1e}\n",
               c.gait, c.speed_mps, lift_offs.size() - 1, tb - ta, xb - xa, want, error, whole_error);
    EXPECT_LT(std::abs(error), 0.005) << c.gait;
    EXPECT_LT(std::abs(whole_error), 0.005) << c.gait;
  }
}

}  // namespace
}  // namespace dogwalk
