// A hand-made stick dog for render tests: a spine, neck, head and tail on the
// centre line and four three-joint legs swinging sinusoidally, trotting at a
// constant speed. Test scaffolding only - the product draws the real body.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "dogwalk/app/render_job.h"

namespace dogwalk::testing {

inline Skeleton StickSkeleton() {
  Skeleton s;
  auto add = [&](std::string name, int parent, BodySide side) {
    s.joints.push_back({std::move(name), parent, side});
    return static_cast<int>(s.joints.size()) - 1;
  };
  const int pelvis = add("pelvis", -1, BodySide::kCenter);
  const int withers = add("withers", pelvis, BodySide::kCenter);
  const int neck = add("neck", withers, BodySide::kCenter);
  add("head", neck, BodySide::kCenter);
  add("tail", pelvis, BodySide::kCenter);
  for (const char* leg : {"LF", "RF", "LH", "RH"}) {
    const bool fore = leg[1] == 'F';
    const BodySide side = leg[0] == 'L' ? BodySide::kLeft : BodySide::kRight;
    const int top = add(std::string(leg) + "_top", fore ? withers : pelvis, side);
    const int knee = add(std::string(leg) + "_knee", top, side);
    add(std::string(leg) + "_paw", knee, side);
  }
  return s;
}

class StickDog final : public FrameSource {
 public:
  StickDog(long long frames, double speed_mps) : frames_(frames), speed_mps_(speed_mps) {}
  long long FrameCount() const override { return frames_; }
  double Fps() const override { return 30; }
  const Skeleton& skeleton() const override { return skeleton_; }
  double TravelM(long long frame) const override { return speed_mps_ * frame / 30.0; }
  GaitSample GaitAt(long long frame) const override {
    GaitSample g;
    g.time_s = frame / 30.0;
    g.speed_mps = speed_mps_;
    g.gait = speed_mps_ > 0 ? Gait::kTrot : Gait::kStand;
    return g;
  }
  Pose PoseAt(long long frame) const override {
    const double x = TravelM(frame), t = frame / 30.0;
    const double phase = speed_mps_ > 0 ? 2 * std::numbers::pi * 2.5 * t : 0;
    Pose p;
    auto put = [&](double px, double py, double pz) { p.world_m.push_back({x + px, py, pz}); };
    put(-0.30, 0.50, 0);  // pelvis
    put(0.25, 0.52, 0);   // withers
    put(0.40, 0.66, 0);   // neck
    put(0.55, 0.62, 0);   // head
    put(-0.52, 0.56, 0);  // tail
    // Trot: diagonal pairs (LF+RH, RF+LH) in phase.
    const double offsets[4] = {0, std::numbers::pi, std::numbers::pi, 0};
    for (int leg = 0; leg < 4; ++leg) {
      const bool fore = leg < 2;
      const double z = (leg % 2 == 0) ? 0.1 : -0.1;
      const double hx = fore ? 0.25 : -0.30, hy = fore ? 0.50 : 0.48;
      const double swing = std::sin(phase + offsets[leg]);
      const double lift = std::max(0.0, std::cos(phase + offsets[leg])) * 0.06;
      put(hx, hy, z);
      put(hx + 0.10 * swing + (fore ? -0.02 : 0.06), 0.25 + lift, z);
      put(hx + 0.22 * swing, lift, z);
    }
    return p;
  }

 private:
  Skeleton skeleton_ = StickSkeleton();
  long long frames_;
  double speed_mps_;
};

}  // namespace dogwalk::testing
