#include "dogwalk/app/motion_report.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "dogwalk/app/animation.h"
#include "dogwalk/motion/dog_model.h"

namespace dogwalk {
namespace {

constexpr double kRad = 180.0 / std::numbers::pi;
constexpr double kSampleHz = 600;
constexpr double kInf = std::numeric_limits<double>::infinity();
// A cycle counts as steady once LF's stance is within this share of the
// stretch's last stance length.
constexpr double kSteadyStance = 0.03;

// The real dog's ranges (docs/motion.md, "Motion report"): dog-body-cycles.md
// (per-cycle peak-to-peak, clearance mean ± SD), dog-leg-cycles.md and
// dog-locomotion.md (joint ranges, stance, duty).
struct Reference {
  const char* name;
  const char* unit;
  std::array<std::array<double, 2>, 3> range;  // walk, trot, gallop; {1, 0} = none
};
constexpr std::array<double, 2> kNone{1, 0};
const Reference kReferences[] = {
    {"withers rise and fall", "cm", {{{1.5, 3.5}, {2.5, 4.5}, {4.5, 7.5}}}},
    {"pelvis rise and fall", "cm", {{{1.5, 3.5}, {3.5, 6.0}, {8.0, 13.0}}}},
    {"trunk pitch range", "deg", {{{3, 12}, {4, 9}, {9, 17}}}},
    {"head / withers rise", "ratio", {{{0.1, 0.9}, {0.1, 0.9}, {0.1, 0.9}}}},
    {"skull nod range", "deg", {{{1.5, 10}, {1.5, 10}, {1.5, 12}}}},
    {"tail swing against the pelvis", "deg", {{{8, 45}, {8, 45}, {8, 60}}}},
    {"spine flexion range", "deg", {{kNone, kNone, {8, 30}}}},
    {"largest share of the bend at one joint", "ratio", {{{0, 0.6}, {0, 0.6}, {0, 0.6}}}},
    {"largest elbow angle", "deg", {{{110, 150}, {120, 150}, {120, 150}}}},
    {"largest stifle angle", "deg", {{{100, 140}, {105, 140}, {100, 140}}}},
    // From the mean curve's peak-to-peak (dog-leg-cycles.md, shoulder 3D) to
    // the per-stride min-max span (dog-locomotion.md).
    {"shoulder angle swing", "deg", {{{18, 22}, {10, 15}, {28.5, 32}}}},
    {"fore stance travel", "m", {{{0.25, 0.45}, {0.20, 0.35}, {0.15, 0.35}}}},
    {"hind stance travel", "m", {{{0.25, 0.45}, {0.18, 0.35}, {0.13, 0.35}}}},
    {"fore paw lands ahead of the shoulder", "m", {{{0.04, 0.12}, {0.04, 0.12}, {0.04, 0.14}}}},
    {"fore swing clearance", "cm", {{{5.8, 10.2}, {8.2, 12.6}, {16.7, 22.3}}}},
    {"hind swing clearance", "cm", {{{4.6, 8.0}, {6.7, 9.1}, {14.0, 20.0}}}},
    {"duty factor", "ratio", {{{0.55, 0.72}, {0.28, 0.48}, {0.14, 0.32}}}},
    {"flight share of the stride", "ratio", {{{0, 0}, {0, 0.2}, {0.15, 0.4}}}},
    {"stride length", "m", {{kNone, kNone, kNone}}},
    {"same-side leg planes apart", "cm", {{{1, 10}, {1, 10}, {1, 10}}}},
    {"largest stance paw slide", "mm", {{{0, 1}, {0, 1}, {0, 1}}}},
    {"lowest paw", "mm", {{{-0.01, 1000}, {-0.01, 1000}, {-0.01, 1000}}}},
};

struct Range {
  double lo = kInf, hi = -kInf;
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double Span() const { return hi >= lo ? hi - lo : 0; }
};

double SegmentAngle(const Vec3& a, const Vec3& b) { return std::atan2(b.x - a.x, -(b.y - a.y)); }

struct Mean {
  double sum = 0;
  int n = 0;
  void Add(double v) {
    sum += v;
    ++n;
  }
  double Value() const { return n ? sum / n : 0; }
};

GaitMotionReport MeasureStretch(const Animation& a, Gait gait, double c0, double c1, int cycles) {
  const DogModel& body = a.body();
  const DogJoints& J = body.joints();
  GaitMotionReport r;
  r.gait = gait;
  r.start_s = c0;
  r.end_s = c1;
  r.cycles = cycles;
  r.speed_mps = (a.speed().DistanceAt(c1) - a.speed().DistanceAt(c0)) / (c1 - c0);

  // Per-cycle spans, averaged over the cycles.
  const LegSegments& lf = a.timeline().segments(Leg::kLF);
  std::vector<double> cuts;
  for (const LegSegment& s : lf) {
    if (!s.stance && s.start_s >= c0 - 1e-9 && s.start_s <= c1 + 1e-9) cuts.push_back(s.start_s);
  }
  Mean withers, pelvis, pitch, head_ratio, nod, tail, flex, shoulder;
  double largest_share = 0, elbow = 0, stifle = 0, flight = 0, samples = 0;
  double planes = kInf;
  MotionFrame f;
  for (size_t c = 0; c + 1 < cuts.size(); ++c) {
    Range w, p, pt, h, sk, tl, fx, sh;
    const int n = std::max(8, static_cast<int>((cuts[c + 1] - cuts[c]) * kSampleHz));
    for (int i = 0; i < n; ++i) {
      const double t = cuts[c] + (cuts[c + 1] - cuts[c]) * i / n;
      a.Evaluate(t, f);
      w.Add(f.world_m[J.withers].y);
      p.Add(f.world_m[J.pelvis].y);
      const Vec3& pv = f.world_m[J.pelvis];
      const Vec3& sp = f.world_m[J.spine];
      pt.Add(std::atan2(sp.y - pv.y, sp.x - pv.x) * kRad);
      h.Add(f.world_m[J.head].y);
      sk.Add(f.world_angle_rad[J.head] * kRad);
      tl.Add((f.world_angle_rad[J.tail[kTailSegments - 1]] - f.world_angle_rad[J.pelvis]) * kRad);
      double sum = 0, big = 0, abs_sum = 0;
      for (int b : J.spine_bend()) {
        sum += f.local_angle_rad[b];
        abs_sum += std::fabs(f.local_angle_rad[b]);
        big = std::max(big, std::fabs(f.local_angle_rad[b]));
      }
      fx.Add(sum * kRad);
      // LF's shoulder angle: scapula (joint -> blade top) against the humerus.
      const Vec3& j0 = f.world_m[J.leg[0][0]];
      const Vec3 blade = f.world_m[J.scapula[0]] - j0, humerus = f.world_m[J.leg[0][1]] - j0;
      sh.Add(std::acos(std::clamp(Dot(blade, humerus) / (Length(blade) * Length(humerus)), -1.0, 1.0)) *
             kRad);
      if (abs_sum * kRad > 2) largest_share = std::max(largest_share, big / abs_sum);
      for (int leg = 0; leg < kLegCount; ++leg) {
        const auto& idx = J.leg[leg];
        const double a1 = SegmentAngle(f.world_m[idx[0]], f.world_m[idx[1]]);
        const double a2 = SegmentAngle(f.world_m[idx[1]], f.world_m[idx[2]]);
        if (IsFore(static_cast<Leg>(leg))) {
          elbow = std::max(elbow, 180 - (a2 - a1) * kRad);
        } else {
          stifle = std::max(stifle, 180 + (a2 - a1) * kRad);
        }
      }
      bool any = false;
      for (int leg = 0; leg < kLegCount; ++leg) any = any || f.paw_planted[leg];
      flight += any ? 0 : 1;
      samples += 1;
      for (int side = 0; side < 2; ++side) {
        const int fore = J.leg[side][3], hind = J.leg[2 + side][3];
        planes = std::min(planes, std::fabs(f.world_m[fore].z - f.world_m[hind].z) * 100);
      }
    }
    withers.Add(w.Span() * 100);
    pelvis.Add(p.Span() * 100);
    pitch.Add(pt.Span());
    head_ratio.Add(w.Span() > 0 ? h.Span() / w.Span() : 0);
    nod.Add(sk.Span());
    tail.Add(tl.Span());
    flex.Add(fx.Span());
    shoulder.Add(sh.Span());
  }

  // Per stance and swing of every leg inside the span.
  Mean travel[2], landing, clearance[2], duty, stride;
  double slide = 0, lowest = kInf;
  for (int leg = 0; leg < kLegCount; ++leg) {
    const bool fore = IsFore(static_cast<Leg>(leg));
    const auto& idx = J.leg[leg];
    const LegSegments& segs = a.timeline().segments(static_cast<Leg>(leg));
    for (size_t k = 0; k < segs.size(); ++k) {
      const LegSegment& s = segs[k];
      if (!(s.start_s >= c0 && s.end_s <= c1)) continue;
      const double len = s.end_s - s.start_s;
      if (s.stance) {
        travel[fore ? 0 : 1].Add(a.speed().DistanceAt(s.end_s) - a.speed().DistanceAt(s.start_s));
        a.Evaluate(s.start_s + 1e-6 * len, f);
        const Vec3 td = f.world_m[idx[3]];
        if (fore) landing.Add(td.x - f.world_m[idx[0]].x);
        for (int i = 0; i <= 24; ++i) {
          a.Evaluate(s.start_s + len * (1e-6 + (1 - 2e-6) * i / 24), f);
          const Vec3& pw = f.world_m[idx[3]];
          slide = std::max(slide, std::hypot(pw.x - td.x, pw.z - td.z) * 1000);
          lowest = std::min(lowest, pw.y * 1000);
        }
        if (k > 0 && !segs[k - 1].stance) {
          const double swing = segs[k - 1].end_s - segs[k - 1].start_s;
          duty.Add(len / (len + swing));
          stride.Add(r.speed_mps * (len + swing));
        }
      } else {
        double peak = 0;
        for (int i = 0; i <= 40; ++i) {
          a.Evaluate(s.start_s + len * i / 40.0, f);
          peak = std::max(peak, f.world_m[idx[3]].y);
          lowest = std::min(lowest, f.world_m[idx[3]].y * 1000);
        }
        clearance[fore ? 0 : 1].Add(peak * 100);
      }
    }
  }

  const double values[] = {withers.Value(),   pelvis.Value(),   pitch.Value(),
                           head_ratio.Value(), nod.Value(),     tail.Value(),
                           flex.Value(),       largest_share,   elbow,
                           stifle,             shoulder.Value(),
                           travel[0].Value(),  travel[1].Value(),
                           landing.Value(),    clearance[0].Value(), clearance[1].Value(),
                           duty.Value(),       samples > 0 ? flight / samples : 0,
                           stride.Value(),     planes,          slide,
                           lowest};
  static_assert(std::size(values) == std::size(kReferences));
  const int g = static_cast<int>(gait) - 1;
  for (size_t i = 0; i < std::size(kReferences); ++i) {
    const Reference& ref = kReferences[i];
    r.figures.push_back({ref.name, ref.unit, values[i], ref.range[g][0], ref.range[g][1]});
  }
  return r;
}

}  // namespace

const MotionFigure* GaitMotionReport::Find(const std::string& name) const {
  for (const MotionFigure& f : figures) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::vector<GaitMotionReport> MeasureMotion(const Animation& animation) {
  std::vector<GaitMotionReport> out;
  const double duration = animation.script().DurationS();
  const LegSegments& lf = animation.timeline().segments(Leg::kLF);
  for (const GaitInterval& in : animation.timeline().intervals()) {
    if (in.connecting || in.gait == Gait::kStand) continue;
    const double end = std::min(in.end_s, duration);
    // LF lift-offs inside the stretch, each with the LF stance that ends at
    // it. The first cycle settles; so do the cycles before LF's stance has
    // reached its steady length (within kSteadyStance of the stretch's last),
    // while the speed still changes or the legs still enter the gait.
    std::vector<double> lifts, stance;
    for (size_t k = 1; k < lf.size(); ++k) {
      const LegSegment& s = lf[k];
      if (!s.stance && s.start_s >= in.start_s && s.start_s <= end && lf[k - 1].stance) {
        lifts.push_back(s.start_s);
        stance.push_back(lf[k - 1].end_s - lf[k - 1].start_s);
      }
    }
    if (lifts.size() < 4) continue;
    size_t first = lifts.size() - 1;
    while (first > 1 && std::fabs(stance[first - 1] - stance.back()) <= kSteadyStance * stance.back()) {
      --first;
    }
    if (lifts.size() - first < 3) continue;
    const int cycles = static_cast<int>(lifts.size() - first) - 1;
    out.push_back(MeasureStretch(animation, in.gait, lifts[first], lifts.back(), cycles));
  }
  return out;
}

std::string FormatMotionReport(const std::vector<GaitMotionReport>& reports) {
  if (reports.empty()) {
    return "no steady walk, trot or gallop of three cycles or more to measure\n";
  }
  std::string s;
  for (const GaitMotionReport& r : reports) {
    s += fmt::format("{} at {:.2f} m/s, {:.3f} - {:.3f} s ({} cycles)\n", GaitName(r.gait),
                     r.speed_mps, r.start_s, r.end_s, r.cycles);
    for (const MotionFigure& f : r.figures) {
      const std::string range =
          f.HasReference() ? fmt::format("{:g} - {:g}", f.low, f.high) : std::string("-");
      s += fmt::format("  {:<40} {:>9.3f} {:<6} real dog {:<14} {}\n", f.name, f.value, f.unit,
                       range, f.HasReference() ? (f.InRange() ? "ok" : "OUT") : "");
    }
  }
  return s;
}

}  // namespace dogwalk
