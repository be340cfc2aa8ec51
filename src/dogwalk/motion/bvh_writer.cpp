#include "dogwalk/motion/bvh_writer.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"

namespace dogwalk {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// End Site length after a leaf joint, m (BVH importers need a bone tail).
constexpr double kEndSiteM = 0.02;

// Prints -0 and tiny negatives that round to it as 0.
std::string Num(double v) {
  std::string s = fmt::format("{:.6f}", v);
  if (s == "-0.000000") s = "0.000000";
  return s;
}

void WriteJoint(const Skeleton& sk, const std::vector<std::vector<int>>& children, int j,
                int depth, std::string& text) {
  const std::string pad(2 * depth, ' ');
  const Joint& joint = sk.joints[j];
  const bool root = joint.parent < 0;
  text += fmt::format("{}{} {}\n{}{{\n", pad, root ? "ROOT" : "JOINT", joint.name, pad);
  const Vec3 o = root ? Vec3{} : joint.offset_m;
  text += fmt::format("{}  OFFSET {} {} {}\n", pad, Num(o.x), Num(o.y), Num(o.z));
  text += root ? fmt::format("{}  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n", pad)
               : fmt::format("{}  CHANNELS 3 Zrotation Xrotation Yrotation\n", pad);
  for (int c : children[j]) WriteJoint(sk, children, c, depth + 1, text);
  if (children[j].empty()) {
    // Continue the bone's direction (its offset from the parent), or point down.
    const double len = Length(o);
    const Vec3 tip = len > 0 ? o * (kEndSiteM / len) : Vec3{0, -kEndSiteM, 0};
    text += fmt::format("{}  End Site\n{}  {{\n{}    OFFSET {} {} {}\n{}  }}\n", pad, pad, pad,
                        Num(tip.x), Num(tip.y), Num(tip.z), pad);
  }
  text += fmt::format("{}}}\n", pad);
}

// Joints in the order their channels appear: depth-first from the root.
void ChannelOrder(const std::vector<std::vector<int>>& children, int j, std::vector<int>& order) {
  order.push_back(j);
  for (int c : children[j]) ChannelOrder(children, c, order);
}

}  // namespace

void WriteBvh(const Skeleton& skeleton, long long frame_count, double frame_time_s,
              const BvhFrameSource& source, std::ostream& out) {
  const int n = static_cast<int>(skeleton.joints.size());
  std::vector<std::vector<int>> children(n);
  int root = -1;
  for (int j = 0; j < n; ++j) {
    if (skeleton.joints[j].parent < 0) {
      root = j;
    } else {
      children[skeleton.joints[j].parent].push_back(j);
    }
  }
  std::string text = "HIERARCHY\n";
  WriteJoint(skeleton, children, root, 0, text);
  std::vector<int> order;
  ChannelOrder(children, root, order);
  text += fmt::format("MOTION\nFrames: {}\nFrame Time: {:.9f}\n", frame_count, frame_time_s);
  out << text;
  MotionFrame frame;
  for (long long k = 0; k < frame_count; ++k) {
    source(k, frame);
    text.clear();
    for (int j : order) {
      if (j == root) {
        text += fmt::format("{} {} {} ", Num(frame.root_m.x), Num(frame.root_m.y), Num(frame.root_m.z));
      }
      text += fmt::format("{} 0.000000 0.000000", Num(frame.local_angle_rad[j] * kRadToDeg));
      text += j == order.back() ? "\n" : " ";
    }
    out << text;
    if (!out) throw OutputError("could not write the BVH motion (disk full?)");
  }
  out.flush();
  if (!out) throw OutputError("could not write the BVH motion (disk full?)");
}

}  // namespace dogwalk
