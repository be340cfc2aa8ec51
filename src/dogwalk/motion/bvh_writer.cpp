#include "dogwalk/motion/bvh_writer.h"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/common/diagnostic.h"
#include "dogwalk/motion/joint_frames.h"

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

// A joint as the BVH writes it: one of the skeleton's, or a helper that
// carries a branch (see BuildNodes).
struct BvhNode {
  std::string name;
  int joint = -1;  // skeleton joint, or -1 for a helper (rotation channels always 0)
  Vec3 offset_m{};
  std::vector<int> children;  // indices into the node list
  // A branch's child hanging from a helper: in a turning script's file it
  // carries position channels (its offset bends with the path).
  bool under_helper = false;
};

// Blender's BVH importer points a bone at the average of its children's
// heads, so a joint with several children (pelvis: hips, tail, spine;
// withers: shoulders, neck) would come in as a stub pointing between them.
// So a branching joint keeps one direct child, its main one (MainChildren:
// a centre-line child before a leg, then the largest subtree, then the
// first), and every other child hangs from a helper joint "<joint>_to_<child>"
// that starts at the main child's head and does not turn: all of the joint's
// children then start at one point, the bone points along the body, and the
// child sits exactly where it did (its offset less the main child's, in the
// same frame).
int BuildNodes(const Skeleton& sk, const std::vector<std::vector<int>>& children,
               const std::vector<int>& main_child, int j, std::vector<BvhNode>& nodes) {
  const int self = static_cast<int>(nodes.size());
  nodes.push_back({sk.joints[j].name, j, sk.joints[j].parent < 0 ? Vec3{} : sk.joints[j].offset_m, {}});
  const std::vector<int>& kids = children[j];
  if (kids.size() < 2) {
    for (int c : kids) {
      const int child = BuildNodes(sk, children, main_child, c, nodes);
      nodes[self].children.push_back(child);
    }
    return self;
  }
  const int main = main_child[j];
  for (int c : kids) {
    if (c == main) {
      const int child = BuildNodes(sk, children, main_child, c, nodes);
      nodes[self].children.push_back(child);
      continue;
    }
    std::string name = sk.joints[j].name + "_to_" + sk.joints[c].name;
    while (sk.Find(name) >= 0) name += "_";
    const int helper = static_cast<int>(nodes.size());
    nodes.push_back({name, -1, sk.joints[main].offset_m, {}});
    nodes[self].children.push_back(helper);
    const int child = BuildNodes(sk, children, main_child, c, nodes);
    nodes[child].offset_m = sk.joints[c].offset_m - sk.joints[main].offset_m;
    nodes[child].under_helper = true;
    nodes[helper].children.push_back(child);
  }
  return self;
}

void WriteNode(const std::vector<BvhNode>& nodes, int i, int depth, bool turning,
               std::string& text) {
  const std::string pad(2 * depth, ' ');
  const BvhNode& node = nodes[i];
  const bool root = depth == 0;
  text += fmt::format("{}{} {}\n{}{{\n", pad, root ? "ROOT" : "JOINT", node.name, pad);
  const Vec3 o = node.offset_m;
  text += fmt::format("{}  OFFSET {} {} {}\n", pad, Num(o.x), Num(o.y), Num(o.z));
  text += root || (turning && node.under_helper)
              ? fmt::format("{}  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n", pad)
              : fmt::format("{}  CHANNELS 3 Zrotation Xrotation Yrotation\n", pad);
  for (int c : node.children) WriteNode(nodes, c, depth + 1, turning, text);
  if (node.children.empty()) {
    // Continue the bone's direction (its offset from the parent), or point down.
    const double len = Length(o);
    const Vec3 tip = len > 0 ? o * (kEndSiteM / len) : Vec3{0, -kEndSiteM, 0};
    text += fmt::format("{}  End Site\n{}  {{\n{}    OFFSET {} {} {}\n{}  }}\n", pad, pad, pad,
                        Num(tip.x), Num(tip.y), Num(tip.z), pad);
  }
  text += fmt::format("{}}}\n", pad);
}

// The node list and the HIERARCHY text (with MOTION's header).
std::vector<BvhNode> Header(const Skeleton& skeleton, long long frame_count, double frame_time_s,
                            bool turning, std::string& text) {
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
  // Nodes are built depth-first, which is the order of their channels.
  std::vector<BvhNode> nodes;
  BuildNodes(skeleton, children, MainChildren(skeleton), root, nodes);
  text = "HIERARCHY\n";
  WriteNode(nodes, 0, 0, turning, text);
  text += fmt::format("MOTION\nFrames: {}\nFrame Time: {:.9f}\n", frame_count, frame_time_s);
  return nodes;
}

void CheckStream(std::ostream& out) {
  if (!out) throw OutputError("could not write the BVH motion (disk full?)");
}

}  // namespace

void WriteBvh(const Skeleton& skeleton, long long frame_count, double frame_time_s,
              const BvhFrameSource& source, std::ostream& out) {
  std::string text;
  const std::vector<BvhNode> nodes = Header(skeleton, frame_count, frame_time_s, false, text);
  out << text;
  MotionFrame frame;
  for (long long k = 0; k < frame_count; ++k) {
    source(k, frame);
    text.clear();
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (i == 0) {
        text += fmt::format("{} {} {} ", Num(frame.root_m.x), Num(frame.root_m.y), Num(frame.root_m.z));
      }
      const int j = nodes[i].joint;
      text += fmt::format("{} 0.000000 0.000000", j < 0 ? Num(0) : Num(frame.local_angle_rad[j] * kRadToDeg));
      text += i + 1 == nodes.size() ? "\n" : " ";
    }
    out << text;
    CheckStream(out);
  }
  out.flush();
  CheckStream(out);
}

void WriteTurningBvh(const Skeleton& skeleton, long long frame_count, double frame_time_s,
                     const BvhJointSource& source, std::ostream& out) {
  std::string text;
  const std::vector<BvhNode> nodes = Header(skeleton, frame_count, frame_time_s, true, text);
  out << text;
  // Each node's skeleton joint and the helper's frame: a helper turns with
  // the branching joint (its skeleton parent) and sits at its main child.
  std::vector<int> bvh_parent(nodes.size(), -1);
  for (size_t i = 0; i < nodes.size(); ++i) {
    for (int c : nodes[i].children) bvh_parent[c] = static_cast<int>(i);
  }
  JointFrames frame;
  for (long long k = 0; k < frame_count; ++k) {
    source(k, frame);
    text.clear();
    for (size_t i = 0; i < nodes.size(); ++i) {
      const int j = nodes[i].joint;
      if (j < 0) {  // a helper: never turns
        text += "0.000000 0.000000 0.000000";
      } else {
        const int parent = skeleton.joints[j].parent;
        Basis local = frame.rotation[j];
        if (parent >= 0) local = frame.rotation[parent].Inverse(local);
        if (i == 0 || nodes[i].under_helper) {
          // Position channels stand for the OFFSET (as Blender reads them):
          // the root's world place, or the child's place from its helper.
          Vec3 at = frame.world_m[j];
          if (i != 0) {
            const int helper = bvh_parent[i];
            at = frame.rotation[parent].Inverse(at - frame.world_m[parent]) - nodes[helper].offset_m;
          }
          text += fmt::format("{} {} {} ", Num(at.x), Num(at.y), Num(at.z));
        }
        const std::array<double, 3> e = EulerZxyOf(local);
        text += fmt::format("{} {} {}", Num(e[0] * kRadToDeg), Num(e[1] * kRadToDeg),
                            Num(e[2] * kRadToDeg));
      }
      text += i + 1 == nodes.size() ? "\n" : " ";
    }
    out << text;
    CheckStream(out);
  }
  out.flush();
  CheckStream(out);
}

}  // namespace dogwalk
