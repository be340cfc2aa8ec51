// The gait engine: from a speed curve to every leg's swing and stance over the
// whole script, with the paper's connecting states (section 5.3) between gaits.
// Built once by integrating from t = 0 with a fixed step, then immutable:
// At() is a lookup, so any time's state is the same whatever range is asked
// for, on any thread. The model and its choices are in docs/gait.md.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "dogwalk/gait/gait.h"
#include "dogwalk/gait/gait_params.h"
#include "dogwalk/script/speed_curve.h"

namespace dogwalk {

// A stretch of time in one steady gait, or one connecting state.
struct GaitInterval {
  double start_s = 0;
  double end_s = 0;            // the last interval ends at +inf
  Gait gait = Gait::kStand;    // the steady gait, or the gait being entered
  bool connecting = false;     // a connecting state (paper 5.3)
  Gait from_gait = Gait::kStand;  // the gait being left (== gait when steady)
};

// One swing or stance of one leg. A stand is a stance whose curve_gait is kStand.
struct LegSegment {
  double start_s = 0;
  double end_s = 0;            // +inf for a stance that never ends
  bool stance = false;
  Gait curve_gait = Gait::kStand;  // swing: the gait it lifted off in; stance:
                                   // the gait of the swing before it; stand: kStand
  // A swing forced by the stance-travel cap (docs/gait.md, "Stance travel"):
  // an extra step off the gait's clock, not a leg's entry into a new gait.
  bool extra = false;
};

// One leg's swings and stances, held compactly: a segment is its start, one
// phase and one byte (docs/gait.md, "Memory"). It ends where the next one
// starts. The leg's phase is piecewise linear between segment starts: a stance
// starts at its `phase`, a swing at 0, and each piece runs to the next
// segment's `phase` (for a swing start, the phase the stance before it
// reached as it lifted: 1, or where a stand held it).
class LegSegments {
 public:
  size_t size() const { return start_s_.size(); }
  bool empty() const { return start_s_.empty(); }
  LegSegment operator[](size_t i) const;
  LegSegment front() const { return (*this)[0]; }
  LegSegment back() const { return (*this)[size() - 1]; }
  // The last segment starting at or before time_s (the first if none does).
  size_t IndexAt(double time_s) const;

  class Iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = LegSegment;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = LegSegment;
    Iterator(const LegSegments* segs, size_t i) : segs_(segs), i_(i) {}
    LegSegment operator*() const { return (*segs_)[i_]; }
    Iterator& operator++() {
      ++i_;
      return *this;
    }
    bool operator==(const Iterator& o) const { return i_ == o.i_; }
    bool operator!=(const Iterator& o) const { return i_ != o.i_; }

   private:
    const LegSegments* segs_;
    size_t i_;
  };
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, size()}; }

 private:
  friend class GaitTimeline;
  friend class TimelineBuilder;
  void Push(double start_s, bool stance, Gait curve_gait, bool extra, double phase);
  void PopBack();
  // The phase the leg has at the last segment's start (0 for a swing).
  double LastStartPhase() const;

  std::vector<double> start_s_;
  std::vector<double> phase_;
  std::vector<uint8_t> info_;     // bit 0 stance, bit 1 extra, bits 2.. curve_gait
  double last_end_s_ = 0;         // the last segment's end (+inf: it never ends)
};

// Result of the circular least-squares shift (paper 5.3 step 1, on a circle).
struct CircularShift {
  double shift = 0;                       // in [0, 1)
  std::array<double, kLegCount> residual{};  // signed circular difference, [-0.5, 0.5)
  double cost = 0;                        // sum of squared residuals
};

// The shift s minimizing sum_i d(values[i] - s)^2, d the signed circular
// difference in [-0.5, 0.5). Exact: the minimum is the mean of one of the n
// unwrappings that cut the circle between sorted neighbours; all are tried.
// Ties go to the smallest s.
CircularShift CircularLeastSquaresShift(const std::array<double, kLegCount>& values);

class GaitTimeline {
 public:
  // Fixed integration step; event times are interpolated inside a step.
  static constexpr double kStepS = 1.0 / 2000.0;

  // Simulates from t = 0 to at least duration_s (further, until every leg's
  // segment at duration_s has ended, so the last frames are complete).
  GaitTimeline(const GaitParams& params, const SpeedCurve& speed, double duration_s);

  // State at time_s (clamped to >= 0). O(log n) lookups, no allocation.
  GaitSample At(double time_s) const;

  const std::vector<GaitInterval>& intervals() const { return intervals_; }
  const LegSegments& segments(Leg leg) const { return segments_[static_cast<int>(leg)]; }
  const GaitParams& params() const { return params_; }
  const SpeedCurve& speed() const { return speed_; }
  double duration_s() const { return duration_s_; }
  // Bytes held by the timeline's tables (for the memory claim in docs/gait.md).
  size_t MemoryBytes() const;

 private:
  friend class TimelineBuilder;
  GaitParams params_;
  SpeedCurve speed_;
  double duration_s_ = 0;
  std::vector<GaitInterval> intervals_;
  std::array<LegSegments, kLegCount> segments_;
};

// The timeline as text for `dogwalk check`: one line per interval,
//   "  0.000 -   1.133 s  stand"
//   "  1.133 -   2.046 s  stand -> walk (connecting)"
// ending at the timeline's duration.
std::string FormatGaitTimeline(const GaitTimeline& timeline);

}  // namespace dogwalk
