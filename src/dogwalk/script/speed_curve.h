// Speed and distance over time from a script's keyframes.
#pragma once

#include <vector>

#include "dogwalk/script/script.h"

namespace dogwalk {

// Piecewise speed curve: each segment between keys is linear, eased
// (smoothstep) or held; the first key's speed holds before it and the last
// key's after it. No keys means standing still.
class SpeedCurve {
 public:
  // A key without its source position: the curve is copied into every stage
  // that evaluates it, and a script may have a million keys.
  struct Key {
    double time_s = 0;
    double speed_mps = 0;
    Segment to_next = Segment::kLinear;
  };

  explicit SpeedCurve(const std::vector<SpeedKey>& keys);

  // Speed at time t, m/s. O(log keys).
  double SpeedAt(double time_s) const;
  // Distance travelled from t = 0 to t, metres (exact integral of SpeedAt).
  double DistanceAt(double time_s) const;
  double MaxSpeedMps() const { return max_speed_mps_; }
  double MinSpeedMps() const { return min_speed_mps_; }
  const std::vector<Key>& keys() const { return keys_; }

 private:
  // Index of the last key with time <= t, or -1 before the first key.
  long long KeyBefore(double time_s) const;
  // Distance covered from key i's time to t inside segment i.
  double SegmentDistance(size_t i, double time_s) const;

  std::vector<Key> keys_;
  std::vector<double> distance_at_key_m_;  // distance from t = 0 to each key
  double max_speed_mps_ = 0;
  double min_speed_mps_ = 0;
};

}  // namespace dogwalk
