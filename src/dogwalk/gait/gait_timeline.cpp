#include "dogwalk/gait/gait_timeline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "dogwalk/common/check.h"

namespace dogwalk {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Phase at touch-down and while standing stays inside (0, 1) so the stance
// that follows still runs forward to 1 at the next lift-off.
constexpr double kMinKnotPhase = 0.01;
constexpr double kMaxKnotPhase = 0.99;
// A leg standing since the script began has no cycle; it holds mid-cycle.
constexpr double kInitialStandPhase = 0.5;
// How far past duration_s the simulation may run to close the last segments.
constexpr double kMaxOverrunS = 60.0;
// A planted paw lifts this much before the body reaches its travel cap, so
// the cap holds whatever the rounding, m; the lift time is found to this, s.
constexpr double kCapMarginM = 1e-6;
constexpr double kCapToleranceS = 1e-9;

double Frac(double x) { return x - std::floor(x); }

// Signed circular difference a - b, in [-0.5, 0.5).
double CircularDiff(double a, double b) { return Frac(a - b + 0.5) - 0.5; }

template <typename T, typename Key>
size_t LastAtOrBefore(const std::vector<T>& items, double time_s, Key key) {
  const auto it = std::upper_bound(items.begin(), items.end(), time_s,
                                   [&](double t, const T& item) { return t < key(item); });
  return it == items.begin() ? 0 : static_cast<size_t>(it - items.begin()) - 1;
}

constexpr uint8_t kStanceBit = 1, kExtraBit = 2;
constexpr int kGaitShift = 2;

}  // namespace

CircularShift CircularLeastSquaresShift(const std::array<double, kLegCount>& values) {
  std::array<double, kLegCount> sorted;
  for (int i = 0; i < kLegCount; ++i) sorted[i] = Frac(values[i]);
  std::sort(sorted.begin(), sorted.end());
  CircularShift best;
  best.cost = kInf;
  // Cutting the circle before sorted[k] (adding 1 to the k smallest values)
  // gives one unwrapping; its mean is the candidate. The true minimum is the
  // mean of the unwrapping whose arc contains it, so it is among these.
  for (int k = 0; k < kLegCount; ++k) {
    double sum = 0;
    for (int i = 0; i < kLegCount; ++i) sum += sorted[i] + (i < k ? 1.0 : 0.0);
    const double shift = Frac(sum / kLegCount);
    double cost = 0;
    for (double v : values) cost += CircularDiff(v, shift) * CircularDiff(v, shift);
    if (cost < best.cost - 1e-15 || (std::abs(cost - best.cost) <= 1e-15 && shift < best.shift)) {
      best.cost = cost;
      best.shift = shift;
    }
  }
  for (int i = 0; i < kLegCount; ++i) best.residual[i] = CircularDiff(values[i], best.shift);
  return best;
}

// Runs the fixed-step simulation and fills a GaitTimeline's tables.
class TimelineBuilder {
 public:
  explicit TimelineBuilder(GaitTimeline& out) : out_(out), p_(out.params_) {}

  void Run() {
    for (int i = 0; i < kLegCount; ++i) {
      out_.segments_[i].Push(0.0, true, Gait::kStand, false, kInitialStandPhase);
    }
    out_.intervals_.push_back({0.0, kInf, Gait::kStand, false, Gait::kStand});
    const double dt = GaitTimeline::kStepS;
    double v_a = out_.speed_.SpeedAt(0.0);  // each step's end speed is the next one's start
    for (long long k = 0;; ++k) {
      const double t_a = static_cast<double>(k) * dt;
      const Gait wanted = p_.Choose(chosen_, v_a);
      if (wanted != chosen_) {
        chosen_ = wanted;
        StartTransition(t_a, wanted);
      }
      if (t_a >= out_.duration_s_ && Complete()) break;
      DOGWALK_CHECK_LT(t_a, out_.duration_s_ + kMaxOverrunS);
      const double t_b = static_cast<double>(k + 1) * dt;
      const double v_b = out_.speed_.SpeedAt(t_b);
      const double clock_b = clock_ + 0.5 * (ClockRate(v_a) + ClockRate(v_b)) * dt;
      Step(t_a, t_b, clock_b);
      clock_ = clock_b;
      v_a = v_b;
    }
    RemoveEmptyIntervals();
  }

 private:
  struct LegSim {
    bool stance = true;
    double touchdown_s = 0;       // while swinging: when the paw lands
    double earliest_lift_s = 0;   // touch-down + min_stance_s
    double lift_clock = 0;        // clock value at the last lift-off
    double target = 0;            // clock value of the next lift-off
    bool has_target = false;      // false while standing or stopping
    bool entered = true;          // has lifted off in the gait being entered
    double stance_start_m = 0;    // body distance when the paw was planted
    bool off_clock = false;       // out of step: after an extra step or a late lift
    bool pending = false;         // a clock lift-off waits for the paw to be allowed
    double pending_clock = 0;     // the clock crossing it belongs to
  };
  enum class EventKind { kTouchDown, kLiftOff, kTravelCap, kLateLift };
  struct Event {
    double time_s;
    double clock;
    int leg;
    EventKind kind;
  };

  double CapM(int i) const { return p_.MaxStanceTravelM(static_cast<Leg>(i)); }

  // The gait an extra step swings in: the gait being entered, or while
  // stopping or standing the last gait moved in.
  Gait StepGait() const { return entering_ == Gait::kStand ? last_moving_ : entering_; }

  // Every planted paw can stay where it is until the body stops.
  bool StopFits() const {
    const double d_end = out_.speed_.DistanceAt(stop_end_s_);
    for (int i = 0; i < kLegCount; ++i) {
      if (d_end - legs_[i].stance_start_m > CapM(i)) return false;
    }
    return true;
  }

  // The period's pow() is the step loop's dearest call and the speed is
  // mostly the same step after step: the last answer is kept.
  double ClockRate(double speed_mps) {
    if (clock_gait_ != rate_gait_ || speed_mps != rate_speed_mps_) {
      rate_gait_ = clock_gait_;
      rate_speed_mps_ = speed_mps;
      rate_ = clock_gait_ == Gait::kStand ? 0.0 : 1.0 / p_[clock_gait_].PeriodS(speed_mps);
    }
    return rate_;
  }

  int PawsDown() const {
    int n = 0;
    for (const LegSim& leg : legs_) n += leg.stance ? 1 : 0;
    return n;
  }

  // Every leg's segment at duration_s has ended, or the dog stands for good.
  bool Complete() const {
    const bool standing = entering_ == Gait::kStand && !connecting_;
    for (int i = 0; i < kLegCount; ++i) {
      if (!standing && out_.segments_[i].back().start_s <= out_.duration_s_) return false;
    }
    return true;
  }

  // Touch-downs in (t_a, t_b] and target crossings in [clock_, clock_b], in
  // time order (ties by leg), with the clock interpolated linearly in the step.
  void Step(double t_a, double t_b, double clock_b) {
    const double dt = t_b - t_a;
    const double d_b = out_.speed_.DistanceAt(t_b);
    const bool slow = entering_ == Gait::kWalk || entering_ == Gait::kStand;
    const double v_b = out_.speed_.SpeedAt(t_b);
    std::array<Event, 4 * kLegCount> events;
    int n = 0;
    for (int i = 0; i < kLegCount; ++i) {
      const LegSim& leg = legs_[i];
      if (!leg.stance && leg.touchdown_s > t_a && leg.touchdown_s <= t_b) {
        const double f = (leg.touchdown_s - t_a) / dt;
        events[n++] = {leg.touchdown_s, clock_ + f * (clock_b - clock_), i, EventKind::kTouchDown};
      }
      // Crossings are seen whether the leg stands or swings: a swinging leg
      // cannot take its lift-off and waits a cycle.
      if (leg.has_target && leg.target >= clock_ && leg.target <= clock_b && clock_b > clock_) {
        const double f = (leg.target - clock_) / (clock_b - clock_);
        events[n++] = {t_a + f * dt, leg.target, i, EventKind::kLiftOff};
      }
      if (leg.pending && leg.stance && leg.earliest_lift_s <= t_b) {
        const double t = std::max(t_a, leg.earliest_lift_s);
        events[n++] = {t, clock_ + (t - t_a) / dt * (clock_b - clock_), i, EventKind::kLateLift};
      }
      // The body reaches the planted paw's travel cap in this step: the time
      // it does, to within kCapToleranceS (distance never decreases). At
      // walking speeds and while standing, where a lift may have to wait for
      // two other paws to be down, the paw goes a swing's travel earlier, so
      // that wait (at most a swing) still ends within the cap.
      const double cap_m = leg.stance_start_m + CapM(i) - kCapMarginM;
      double ahead_s = 0;
      if (slow && (connecting_ || entering_ == Gait::kWalk) && leg.stance && d_b + v_b * p_[StepGait()].swing_s > cap_m) {
        // Only a paw that would not lift on its clock before the cap: the
        // crossing's time estimated at the present clock rate.
        const double rate = ClockRate(v_b);
        const bool late = connecting_ || !leg.has_target || rate <= 0 ||
                          out_.speed_.DistanceAt(t_b + std::max(0.0, leg.target - clock_b) / rate) > cap_m;
        if (late) ahead_s = p_[StepGait()].swing_s;
      }
      if (leg.stance && (ahead_s > 0 ? out_.speed_.DistanceAt(t_b + ahead_s) : d_b) > cap_m) {
        auto d = [&](double t) { return out_.speed_.DistanceAt(t + ahead_s); };
        double lo = t_a, hi = t_b;
        if (d(lo) >= cap_m) {
          hi = lo;
        } else {
          while (hi - lo > kCapToleranceS) {
            const double mid = 0.5 * (lo + hi);
            (d(mid) >= cap_m ? hi : lo) = mid;
          }
        }
        // lo: the last time known to be within the cap.
        const double t = lo;
        const double f = (t - t_a) / dt;
        events[n++] = {t, clock_ + f * (clock_b - clock_), i, EventKind::kTravelCap};
      }
    }
    // Insertion sort: at most eight events, already in leg order.
    for (int e = 1; e < n; ++e) {
      for (int j = e; j > 0 && events[j].time_s < events[j - 1].time_s; --j) {
        std::swap(events[j], events[j - 1]);
      }
    }
    for (int e = 0; e < n; ++e) {
      switch (events[e].kind) {
        case EventKind::kLiftOff: TryLiftOff(events[e].leg, events[e].time_s); break;
        case EventKind::kTouchDown:
          TouchDown(events[e].leg, events[e].time_s, events[e].clock);
          break;
        case EventKind::kTravelCap:
          ExtraStep(events[e].leg, events[e].time_s, events[e].clock);
          break;
        case EventKind::kLateLift: LateLift(events[e].leg, events[e].time_s); break;
      }
    }
  }

  void TouchDown(int i, double time_s, double clock) {
    LegSim& leg = legs_[i];
    LegSegments& segs = out_.segments_[i];
    const double phase = std::clamp(clock - leg.lift_clock, kMinKnotPhase, kMaxKnotPhase);
    segs.Push(time_s, true, segs.back().curve_gait, false, phase);
    leg.stance = true;
    leg.earliest_lift_s = time_s + p_.min_stance_s;
    leg.stance_start_m = out_.speed_.DistanceAt(time_s);
    if (entering_ == Gait::kStand && connecting_ && PawsDown() == kLegCount && StopFits()) {
      EnterStand(time_s, clock);
    }
  }

  void TryLiftOff(int i, double time_s) {
    LegSim& leg = legs_[i];
    const bool walk_guard = entering_ == Gait::kWalk && !OnClockMayTakeSlot(i, time_s);
    if (!leg.stance || time_s < leg.earliest_lift_s || walk_guard) {
      if (leg.off_clock || (walk_guard && leg.stance && time_s >= leg.earliest_lift_s)) {
        // Out of step after an extra step or a late lift, or held down by the
        // walk's two paws: lift as soon as the paw may (touch-down +
        // min_stance_s, two other paws down), on this crossing's clock; the
        // next stance is shorter, so the leg catches up with its gait (a
        // cycle's wait would outrun the stance travel cap).
        leg.pending = true;
        leg.pending_clock = leg.target;
        leg.target += 1.0;
        return;
      }
      // Not yet allowed (still landing, or planted too briefly): wait one
      // cycle, keeping the phase relation.
      leg.target += 1.0;
      return;
    }
    leg.off_clock = false;
    OnClockLift(i, time_s, leg.target);
  }

  // Leg i lifts off on its clock crossing `crossing` (now, early or late):
  // a swing in the gait being entered, and the leg's entry into it.
  void OnClockLift(int i, double time_s, double crossing) {
    LegSim& leg = legs_[i];
    Lift(i, time_s, entering_, false);
    leg.lift_clock = crossing;
    if (leg.target <= crossing) leg.target = crossing + 1.0;
    leg.pending = false;
    if (connecting_ && !leg.entered) {
      leg.entered = true;
      if (std::all_of(legs_.begin(), legs_.end(), [](const LegSim& l) { return l.entered; })) {
        out_.intervals_.back().end_s = time_s;
        out_.intervals_.push_back({time_s, kInf, entering_, false, entering_});
        connecting_ = false;
      }
    }
  }

  // The paw lifts: ends the stance and starts a swing in `gait`.
  void Lift(int i, double time_s, Gait gait, bool extra) {
    LegSim& leg = legs_[i];
    LegSegments& segs = out_.segments_[i];
    const bool was_standing = segs.back().curve_gait == Gait::kStand;
    // The phase the stance reaches as the paw lifts; the swing restarts at 0.
    double reached = was_standing ? segs.LastStartPhase() : 1.0;
    if (segs.start_s_.back() == time_s) {  // a stand that never lasted (t = 0)
      reached = segs.phase_.back();  // the piece before it ran to its phase
      segs.PopBack();
    }
    const double swing_s = p_[gait].swing_s;
    segs.Push(time_s, false, gait, extra, reached);
    segs.last_end_s_ = time_s + swing_s;
    leg.stance = false;
    leg.touchdown_s = time_s + swing_s;
  }

  // Leg i's paw may lift now: planted min_stance_s, and at walking speeds or
  // standing, two paws stay down and no more urgent paw needs the place.
  bool MayLift(int i, double time_s) const {
    const LegSim& leg = legs_[i];
    const bool slow = entering_ == Gait::kWalk || entering_ == Gait::kStand;
    return leg.stance && time_s >= leg.earliest_lift_s && !(slow && !OnClockMayTakeSlot(i, time_s));
  }

  // Leg j's planted paw will outrun its cap within a swing of the step gait.
  bool Urgent(int j, double time_s) const {
    const LegSim& leg = legs_[j];
    return leg.stance && out_.speed_.DistanceAt(time_s + p_[StepGait()].swing_s) >
                             leg.stance_start_m + CapM(j) - kCapMarginM;
  }

  // In a walk, a lift-off on the clock leaves at least two paws down, and
  // does not take the last free place from a paw that must step soon.
  // The most urgent paw (least travel left before its cap) goes first.
  bool OnClockMayTakeSlot(int i, double time_s) const {
    const int after = PawsDown() - 1;
    if (after < 2) return false;
    if (after > 2) return true;
    const double d = out_.speed_.DistanceAt(time_s);
    const double left_i = Urgent(i, time_s) ? legs_[i].stance_start_m + CapM(i) - d : kInf;
    for (int j = 0; j < kLegCount; ++j) {
      if (j != i && Urgent(j, time_s) && legs_[j].stance_start_m + CapM(j) - d < left_i) {
        return false;
      }
    }
    return true;
  }

  // A pending late lift (TryLiftOff) when the paw may go.
  void LateLift(int i, double time_s) {
    if (!legs_[i].pending || !MayLift(i, time_s)) return;
    legs_[i].off_clock = true;
    OnClockLift(i, time_s, legs_[i].pending_clock);
  }

  // The body is about to travel further than leg i's planted paw can stay
  // put (docs/gait.md, "Stance travel"). If its next clock lift-off is only a
  // little ahead (within the slack a steady stance leaves under the cap), the
  // leg takes it now; otherwise it takes an extra step in StepGait(), off the
  // clock, and still enters its gait at a swing start on the clock later.
  void ExtraStep(int i, double time_s, double clock) {
    LegSim& leg = legs_[i];
    if (!MayLift(i, time_s)) return;
    if (leg.has_target && clock_gait_ != Gait::kStand && !leg.pending) {
      const double v = out_.speed_.SpeedAt(time_s);
      const GaitTiming& t = p_[clock_gait_];
      const double slack = std::max(0.0, CapM(i) / std::max(v, 1e-9) - t.StanceS(v)) / t.PeriodS(v);
      if (leg.target - clock <= slack) {
        OnClockLift(i, time_s, leg.target);
        leg.lift_clock = clock;  // the phase counts from where the leg really lifted
        return;
      }
    }
    Lift(i, time_s, StepGait(), true);
    leg.lift_clock = clock;
    leg.off_clock = true;
  }

  // Paper 5.3 generalized: a connecting state from whatever the legs are doing
  // now into `to` (docs/gait.md, "Connecting states").
  void StartTransition(double t0, Gait to) {
    const Gait from = entering_;
    out_.intervals_.back().end_s = t0;
    out_.intervals_.push_back({t0, kInf, to, true, from});
    entering_ = to;
    connecting_ = true;
    if (from != Gait::kStand) last_moving_ = from;
    if (to == Gait::kStand) {
      // Stopping: nobody lifts on the clock again; swinging legs land, then
      // the dog stands once every paw can stay planted until the body stops
      // (until then paws whose travel runs out take extra steps).
      for (LegSim& leg : legs_) leg.has_target = leg.pending = false;
      stop_end_s_ = p_.RestS(out_.speed_, t0);
      if (PawsDown() == kLegCount && StopFits()) EnterStand(t0, clock_);
      return;
    }
    std::array<double, kLegCount> remaining{};  // clock cycles to each leg's next lift-off
    for (int i = 0; i < kLegCount; ++i) {
      const double r = legs_[i].target - clock_;
      remaining[i] = r - std::ceil(r) + 1.0;  // in (0, 1]: the next lift-off, undeferred
    }
    const std::array<double, kLegCount>& offsets = p_[to].lift_off_phase;
    if (from == Gait::kStand) {
      // Starting (or restarting while still stopping): LF lifts first, the
      // others follow the new gait's offsets within one cycle.
      for (int i = 0; i < kLegCount; ++i) legs_[i].target = clock_ + offsets[i];
    } else {
      // Step 1: the shift s of the new gait's offsets that is closest, in the
      // circular least-squares sense, to when each leg would lift off anyway.
      std::array<double, kLegCount> wanted{};
      for (int i = 0; i < kLegCount; ++i) wanted[i] = Frac(offsets[i] - remaining[i]);
      const CircularShift shift = CircularLeastSquaresShift(wanted);
      // Step 2: each leg's stance is stretched or shrunk by its residual, so it
      // lifts off exactly where the shifted new gait wants it.
      for (int i = 0; i < kLegCount; ++i) {
        double r = remaining[i] + shift.residual[i];
        if (r < 0) r += 1.0;
        legs_[i].target = clock_ + r;
      }
    }
    for (LegSim& leg : legs_) {
      leg.has_target = true;
      leg.entered = false;
      leg.pending = false;
    }
    clock_gait_ = to;
  }

  // All four paws are down after a stop: from now on every leg is a stand.
  void EnterStand(double time_s, double clock) {
    out_.intervals_.back().end_s = time_s;
    out_.intervals_.push_back({time_s, kInf, Gait::kStand, false, Gait::kStand});
    connecting_ = false;
    clock_gait_ = Gait::kStand;
    for (int i = 0; i < kLegCount; ++i) {
      LegSegments& segs = out_.segments_[i];
      if (segs.back().curve_gait == Gait::kStand) continue;  // never moved: already a stand
      if (segs.start_s_.back() == time_s) {  // landed just now: its stance is the stand
        segs.info_.back() = kStanceBit | static_cast<uint8_t>(static_cast<int>(Gait::kStand) << kGaitShift);
        continue;
      }
      const double phase =
          std::clamp(clock - legs_[i].lift_clock, segs.LastStartPhase(), kMaxKnotPhase);
      segs.Push(time_s, true, Gait::kStand, false, phase);
    }
  }

  void RemoveEmptyIntervals() {
    std::vector<GaitInterval>& in = out_.intervals_;
    in.erase(std::remove_if(in.begin(), in.end(),
                            [](const GaitInterval& g) { return g.end_s <= g.start_s; }),
             in.end());
    // Two steady pieces of one gait can meet when an empty connecting state
    // between them is gone; merge them.
    std::vector<GaitInterval> merged;
    for (const GaitInterval& g : in) {
      if (!merged.empty() && !g.connecting && !merged.back().connecting &&
          merged.back().gait == g.gait) {
        merged.back().end_s = g.end_s;
      } else {
        merged.push_back(g);
      }
    }
    in = std::move(merged);
  }

  GaitTimeline& out_;
  const GaitParams& p_;
  std::array<LegSim, kLegCount> legs_{};
  Gait chosen_ = Gait::kStand;      // hysteresis state: the gait last chosen
  Gait entering_ = Gait::kStand;    // the current interval's gait
  bool connecting_ = false;
  Gait clock_gait_ = Gait::kStand;  // whose period drives the clock; stand: stopped
  Gait last_moving_ = Gait::kWalk;  // the last gait moved in (extra steps while stopping)
  double stop_end_s_ = 0;           // while stopping: when the body comes to rest (RestS)
  double clock_ = 0;                // integrated phase, cycles: d(clock)/dt = 1/T(v)
  // ClockRate's last answer and what it was for.
  Gait rate_gait_ = Gait::kStand;
  double rate_speed_mps_ = 0, rate_ = 0;
};

GaitTimeline::GaitTimeline(const GaitParams& params, const SpeedCurve& speed, double duration_s)
    : params_(params), speed_(speed), duration_s_(duration_s) {
  DOGWALK_CHECK(duration_s >= 0 && std::isfinite(duration_s));
  TimelineBuilder(*this).Run();
}

GaitSample GaitTimeline::At(double time_s) const {
  const double t = std::max(time_s, 0.0);
  GaitSample s;
  s.time_s = time_s;
  s.speed_mps = speed_.SpeedAt(t);
  const GaitInterval& in =
      intervals_[LastAtOrBefore(intervals_, t, [](const GaitInterval& g) { return g.start_s; })];
  s.gait = in.gait;
  s.connecting = in.connecting;
  for (int i = 0; i < kLegCount; ++i) {
    const LegSegments& segs = segments_[i];
    const size_t k = segs.IndexAt(t);
    const LegSegment seg = segs[k];
    double phase = seg.stance ? segs.phase_[k] : 0.0;
    if (k + 1 < segs.size()) {
      const double a_s = segs.start_s_[k], b_s = segs.start_s_[k + 1];
      phase = phase + (segs.phase_[k + 1] - phase) * ((t - a_s) / (b_s - a_s));
    }
    LegState& leg = s.legs[i];
    leg.phase = phase;
    leg.stance = seg.stance;
    leg.segment_start_s = seg.start_s;
    leg.segment_end_s = seg.end_s;
    leg.u = std::isinf(seg.end_s)
                ? 0.0
                : std::clamp((t - seg.start_s) / (seg.end_s - seg.start_s), 0.0, 1.0);
    leg.curve_gait = seg.curve_gait;
  }
  return s;
}

size_t GaitTimeline::MemoryBytes() const {
  size_t bytes = intervals_.capacity() * sizeof(GaitInterval);
  for (const LegSegments& segs : segments_) {
    bytes += segs.start_s_.capacity() * sizeof(double) + segs.phase_.capacity() * sizeof(double) +
             segs.info_.capacity();
  }
  return bytes;
}

LegSegment LegSegments::operator[](size_t i) const {
  DOGWALK_CHECK_LT(i, size());
  LegSegment s;
  s.start_s = start_s_[i];
  s.end_s = i + 1 < size() ? start_s_[i + 1] : last_end_s_;
  s.stance = (info_[i] & kStanceBit) != 0;
  s.extra = (info_[i] & kExtraBit) != 0;
  s.curve_gait = static_cast<Gait>(info_[i] >> kGaitShift);
  return s;
}

size_t LegSegments::IndexAt(double time_s) const {
  return LastAtOrBefore(start_s_, time_s, [](double start_s) { return start_s; });
}

void LegSegments::Push(double start_s, bool stance, Gait curve_gait, bool extra, double phase) {
  start_s_.push_back(start_s);
  phase_.push_back(phase);
  info_.push_back(static_cast<uint8_t>((stance ? kStanceBit : 0) | (extra ? kExtraBit : 0) |
                                       (static_cast<int>(curve_gait) << kGaitShift)));
  last_end_s_ = kInf;
}

void LegSegments::PopBack() {
  start_s_.pop_back();
  phase_.pop_back();
  info_.pop_back();
}

double LegSegments::LastStartPhase() const {
  return (info_.back() & kStanceBit) != 0 ? phase_.back() : 0.0;
}

std::string FormatGaitTimeline(const GaitTimeline& timeline) {
  std::string text;
  for (const GaitInterval& g : timeline.intervals()) {
    if (g.start_s >= timeline.duration_s() && !text.empty()) break;
    const double end_s = std::min(g.end_s, timeline.duration_s());
    if (g.connecting) {
      text += fmt::format("{:8.3f} - {:8.3f} s  {} -> {} (connecting)\n", g.start_s, end_s,
                          GaitName(g.from_gait), GaitName(g.gait));
    } else {
      text += fmt::format("{:8.3f} - {:8.3f} s  {}\n", g.start_s, end_s, GaitName(g.gait));
    }
  }
  return text;
}

}  // namespace dogwalk
