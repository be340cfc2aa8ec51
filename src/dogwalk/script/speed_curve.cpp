#include "dogwalk/script/speed_curve.h"

#include <algorithm>

namespace dogwalk {
namespace {

double Smoothstep(double u) { return u * u * (3.0 - 2.0 * u); }
// Integral of Smoothstep from 0 to u.
double SmoothstepIntegral(double u) { return u * u * u * (1.0 - 0.5 * u); }

}  // namespace

SpeedCurve::SpeedCurve(const std::vector<SpeedKey>& keys) {
  keys_.reserve(keys.size());
  for (const SpeedKey& k : keys) keys_.push_back({k.time_s, k.speed_mps, k.to_next});
  distance_at_key_m_.resize(keys_.size());
  if (keys_.empty()) return;
  max_speed_mps_ = min_speed_mps_ = keys_.front().speed_mps;
  // Before the first key the first speed holds, from t = 0.
  double distance_m = keys_.front().speed_mps * std::max(0.0, keys_.front().time_s);
  for (size_t i = 0; i < keys_.size(); ++i) {
    if (i > 0) distance_m += SegmentDistance(i - 1, keys_[i].time_s);
    distance_at_key_m_[i] = distance_m;
    max_speed_mps_ = std::max(max_speed_mps_, keys_[i].speed_mps);
    min_speed_mps_ = std::min(min_speed_mps_, keys_[i].speed_mps);
  }
}

long long SpeedCurve::KeyBefore(double time_s) const {
  const auto it = std::upper_bound(keys_.begin(), keys_.end(), time_s,
                                   [](double t, const Key& k) { return t < k.time_s; });
  return static_cast<long long>(it - keys_.begin()) - 1;
}

double SpeedCurve::SegmentDistance(size_t i, double time_s) const {
  const Key& a = keys_[i];
  const double dt = time_s - a.time_s;
  if (i + 1 >= keys_.size()) return a.speed_mps * dt;
  const Key& b = keys_[i + 1];
  const double span = b.time_s - a.time_s;
  const double u = std::clamp(dt / span, 0.0, 1.0);
  const double dv = b.speed_mps - a.speed_mps;
  switch (a.to_next) {
    case Segment::kHold:
      return a.speed_mps * dt;
    case Segment::kEase:
      return span * (a.speed_mps * u + dv * SmoothstepIntegral(u));
    case Segment::kLinear:
      break;
  }
  return span * (a.speed_mps * u + dv * 0.5 * u * u);
}

double SpeedCurve::SpeedAt(double time_s) const {
  if (keys_.empty()) return 0.0;
  const long long i = KeyBefore(time_s);
  if (i < 0) return keys_.front().speed_mps;
  const size_t k = static_cast<size_t>(i);
  if (k + 1 >= keys_.size()) return keys_.back().speed_mps;
  const Key& a = keys_[k];
  const Key& b = keys_[k + 1];
  const double u = (time_s - a.time_s) / (b.time_s - a.time_s);
  switch (a.to_next) {
    case Segment::kHold:
      return a.speed_mps;
    case Segment::kEase:
      return a.speed_mps + (b.speed_mps - a.speed_mps) * Smoothstep(u);
    case Segment::kLinear:
      break;
  }
  return a.speed_mps + (b.speed_mps - a.speed_mps) * u;
}

double SpeedCurve::DistanceAt(double time_s) const {
  if (keys_.empty()) return 0.0;
  const long long i = KeyBefore(time_s);
  if (i < 0) return keys_.front().speed_mps * time_s;
  const size_t k = static_cast<size_t>(i);
  return distance_at_key_m_[k] + SegmentDistance(k, time_s);
}

}  // namespace dogwalk
