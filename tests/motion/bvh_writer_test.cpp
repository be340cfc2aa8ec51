// BVH export round trip: parse the file back with a small reader, run its FK
// (general Rz * Rx * Ry per joint) and compare with the poses the trace shows.
#include "dogwalk/motion/bvh_writer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "cli/run_binary.h"
#include "test_util.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/motion/joint_frames.h"
#include "dogwalk/skeleton/dog_skeleton.h"

namespace dogwalk {
namespace {

struct BvhJoint {
  std::string name;
  int parent = -1;
  std::array<double, 3> offset{};
  std::vector<std::string> channels;
};

struct Bvh {
  std::vector<BvhJoint> joints;  // channel order
  long long frames = 0;
  std::string frame_time;
  std::vector<std::vector<double>> motion;
};

Bvh ParseBvh(const std::string& text) {
  std::istringstream in(text);
  Bvh bvh;
  std::string word;
  std::vector<int> stack;
  bool end_site = false;
  in >> word;
  EXPECT_EQ(word, "HIERARCHY");
  while (in >> word) {
    if (word == "ROOT" || word == "JOINT") {
      BvhJoint j;
      in >> j.name;
      j.parent = stack.empty() ? -1 : stack.back();
      bvh.joints.push_back(j);
    } else if (word == "End") {
      in >> word;  // Site
      end_site = true;
    } else if (word == "{") {
      stack.push_back(end_site ? -2 : static_cast<int>(bvh.joints.size()) - 1);
      end_site = false;
    } else if (word == "}") {
      stack.pop_back();
    } else if (word == "OFFSET") {
      std::array<double, 3> o{};
      in >> o[0] >> o[1] >> o[2];
      if (stack.back() >= 0) bvh.joints[stack.back()].offset = o;
    } else if (word == "CHANNELS") {
      int n = 0;
      in >> n;
      for (int i = 0; i < n; ++i) {
        in >> word;
        bvh.joints.back().channels.push_back(word);
      }
    } else if (word == "MOTION") {
      break;
    }
  }
  // Stack entries of End Sites are -2; parents are always real joints.
  in >> word >> bvh.frames;  // Frames:
  in >> word >> word >> bvh.frame_time;  // Frame Time:
  size_t values = 0;
  for (const BvhJoint& j : bvh.joints) values += j.channels.size();
  for (long long f = 0; f < bvh.frames; ++f) {
    std::vector<double> row(values);
    for (double& v : row) in >> v;
    bvh.motion.push_back(row);
  }
  return bvh;
}

using Mat = std::array<std::array<double, 3>, 3>;
Mat Mul(const Mat& a, const Mat& b) {
  Mat c{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}
Mat Rot(char axis, double deg) {
  const double a = deg * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
  if (axis == 'X') return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  if (axis == 'Y') return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

// World joint positions of one frame by the BVH's own FK.
std::vector<Vec3> BvhPositions(const Bvh& bvh, const std::vector<double>& row) {
  std::vector<Vec3> pos(bvh.joints.size());
  std::vector<Mat> rot(bvh.joints.size());
  size_t c = 0;
  for (size_t j = 0; j < bvh.joints.size(); ++j) {
    const BvhJoint& joint = bvh.joints[j];
    // Position channels stand for the OFFSET, as Blender reads them (the
    // root's OFFSET is 0, so for it they are also added to it).
    const bool moves = std::find(joint.channels.begin(), joint.channels.end(), "Xposition") !=
                       joint.channels.end();
    Vec3 p = moves ? Vec3{} : Vec3{joint.offset[0], joint.offset[1], joint.offset[2]};
    Mat r = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    for (const std::string& ch : joint.channels) {
      const double v = row[c++];
      if (ch == "Xposition") p.x += v;
      else if (ch == "Yposition") p.y += v;
      else if (ch == "Zposition") p.z += v;
      else r = Mul(r, Rot(ch[0], v));
    }
    if (joint.parent >= 0) {
      const Mat& pr = rot[joint.parent];
      const Vec3& pp = pos[joint.parent];
      p = {pp.x + pr[0][0] * p.x + pr[0][1] * p.y + pr[0][2] * p.z,
           pp.y + pr[1][0] * p.x + pr[1][1] * p.y + pr[1][2] * p.z,
           pp.z + pr[2][0] * p.x + pr[2][1] * p.y + pr[2][2] * p.z};
      r = Mul(pr, r);
    }
    pos[j] = p;
    rot[j] = r;
  }
  return pos;
}

TEST(BvhExportTest, ExportedMotionReproducesThePosesOfEveryFrame) {
  testing::TempDir dir;
  const std::string script = dir.Write("run.txt", "duration 6\n0 0\n1 0\n2 1.0\n3 2.4\n4.5 6\n6 6\n");
  const std::string bvh_path = (dir.path() / "run.bvh").string();
  const testing::RunResult r = testing::RunDogwalk({"export", script, "-o", bvh_path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const Bvh bvh = ParseBvh(ReadTextFile(bvh_path));
  const Animation a = Animation::Load(ParseScript(ReadTextFile(script), script));
  ASSERT_EQ(bvh.frames, a.FrameCount());
  EXPECT_EQ(bvh.frame_time, "0.033333333");
  ASSERT_GE(bvh.joints.size(), a.skeleton().joints.size());
  EXPECT_EQ(bvh.joints[0].channels,
            (std::vector<std::string>{"Xposition", "Yposition", "Zposition", "Zrotation",
                                      "Xrotation", "Yrotation"}));
  double worst = 0;
  ASSERT_EQ(static_cast<long long>(bvh.motion.size()), a.FrameCount());
  for (long long f = 0; f < a.FrameCount(); ++f) {
    const std::vector<Vec3> got = BvhPositions(bvh, bvh.motion[f]);
    const Pose want = a.PoseAt(f);
    size_t matched = 0;
    for (size_t j = 0; j < bvh.joints.size(); ++j) {
      const int k = a.skeleton().Find(bvh.joints[j].name);
      if (k < 0) {  // a helper that carries a branch
        ASSERT_NE(bvh.joints[j].name.find("_to_"), std::string::npos) << bvh.joints[j].name;
        continue;
      }
      ++matched;
      worst = std::max(worst, Length(got[j] - want.world_m[k]));
    }
    ASSERT_EQ(matched, a.skeleton().joints.size());
  }
  // Six decimals of metres and degrees: errors of a few micrometres.
  EXPECT_LT(worst, 2e-5);
  for (const char* name : {"LF_j3", "RH_j3", "pelvis", "withers", "head", "tail_tip"}) {
    EXPECT_GE(a.skeleton().Find(name), 0) << name;
  }
}

// Blender points a bone at the average of its children's heads: every BVH
// joint with several children must have them all start at one point away
// from its own head, and every skeleton joint must still be in the file.
TEST(BvhExportTest, BranchingJointsPointAtOneChildSoBlenderImportsNoStubs) {
  const Animation a = Animation::Load(testing::DemoScript());
  std::ostringstream out;
  WriteBvh(a.skeleton(), 2, 1.0 / 30,
           [&a](long long k, MotionFrame& f) {
             a.Evaluate(a.FrameTimeS(k), f);
           },
           out);
  const Bvh bvh = ParseBvh(out.str());
  std::vector<std::vector<int>> children(bvh.joints.size());
  for (size_t j = 0; j < bvh.joints.size(); ++j) {
    if (bvh.joints[j].parent >= 0) children[bvh.joints[j].parent].push_back(static_cast<int>(j));
  }
  int branching = 0;
  for (size_t j = 0; j < bvh.joints.size(); ++j) {
    if (children[j].size() < 2) continue;
    ++branching;
    const std::array<double, 3>& first = bvh.joints[children[j][0]].offset;
    EXPECT_GT(std::hypot(first[0], first[1], first[2]), 0.01) << bvh.joints[j].name;
    for (int c : children[j]) EXPECT_EQ(bvh.joints[c].offset, first) << bvh.joints[c].name;
  }
  // pelvis and withers branch in the default dog.
  EXPECT_GE(branching, 2);
  for (const Joint& joint : a.skeleton().joints) {
    EXPECT_NE(out.str().find(" " + joint.name + "\n"), std::string::npos) << joint.name;
  }
}

// A turning script (docs/interchange.md, "Turning scripts"): the BVH's own
// FK of its rotations and the side branches' positions puts every joint of
// every frame of the figure of eight where the renderer poses it, the root
// turned to the path's heading and rolled by its bank.
TEST(BvhExportTest, TurningScriptReproducesTheRenderedPosesOfTheFigureOfEight) {
  testing::TempDir dir;
  const std::string script = DOGWALK_SOURCE_DIR "/scenes/figure-eight.txt";
  const std::string bvh_path = (dir.path() / "eight.bvh").string();
  const testing::RunResult r = testing::RunDogwalk({"export", script, "-o", bvh_path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Bvh bvh = ParseBvh(ReadTextFile(bvh_path));
  const Animation a = Animation::Load(ParseScript(ReadTextFile(script), script));
  ASSERT_TRUE(a.Turns());
  ASSERT_EQ(bvh.frames, a.FrameCount());
  ASSERT_EQ(static_cast<long long>(bvh.motion.size()), a.FrameCount());
  // The children hung from helpers move; every other joint only turns.
  for (size_t j = 1; j < bvh.joints.size(); ++j) {
    const bool under_helper = bvh.joints[bvh.joints[j].parent].name.find("_to_") != std::string::npos;
    EXPECT_EQ(bvh.joints[j].channels.size(), under_helper ? 6u : 3u) << bvh.joints[j].name;
  }
  double worst = 0, worst_bank = 0, worst_heading = 0;
  for (long long f = 0; f < a.FrameCount(); ++f) {
    const std::vector<Vec3> got = BvhPositions(bvh, bvh.motion[f]);
    const Pose want = a.PoseAt(f);
    for (size_t j = 0; j < bvh.joints.size(); ++j) {
      const int k = a.skeleton().Find(bvh.joints[j].name);
      if (k >= 0) worst = std::max(worst, Length(got[j] - want.world_m[k]));
    }
    // The root's channels: Rz Rx Ry of its Z, X, Y rotations (degrees).
    const std::vector<double>& row = bvh.motion[f];
    const Mat root = Mul(Mul(Rot('Z', row[3]), Rot('X', row[4])), Rot('Y', row[5]));
    // Its z axis (to the dog's left) is the path's left normal rolled by the
    // bank: (-sin h cos b, -sin b, cos h cos b).
    const Vec3 left{root[0][2], root[1][2], root[2][2]};
    const double t = a.FrameTimeS(f);
    worst_bank = std::max(worst_bank, std::abs(std::asin(-left.y) - a.path().BankAt(t)));
    // The heading at the middle of the pelvis's bone to the spine, within a
    // few degrees of the root's own (the path bends over those 15 cm).
    const double h = std::atan2(-left.x, left.z);
    const double d = std::remainder(h - a.PlaceAt(f).heading_rad, 2 * std::numbers::pi);
    worst_heading = std::max(worst_heading, std::abs(d));
  }
  std::printf("figure of eight: worst joint %.3g m, bank %.3g rad, heading %.3g rad from the root's\n",
              worst, worst_bank, worst_heading);
  EXPECT_LT(worst, 1e-3);  // the brief's 1 mm; six decimals give micrometres
  EXPECT_LT(worst, 5e-5);
  EXPECT_LT(worst_bank, 1e-6);
  EXPECT_LT(worst_heading, 0.1);
}

// The rotations are the renderer's frames: before a turning script's first
// turn (heading and bank still 0, the whole dog on the straight part of the
// path) they are the straight script's sagittal rotations Rz(world angle).
TEST(BvhExportTest, BeforeItsFirstTurnATurningScriptExportsTheStraightChannels) {
  const Animation straight = Animation::Load(
      ParseScript("duration 3\n0 0\n1 1.2\n2.5 2.4\n3 2.4\n", "s.txt"));
  // The rate rises from 0 at 2.5 s, 2 m of travel after the last time asked.
  const Animation turning = Animation::Load(
      ParseScript("duration 3\n0 0\n1 1.2\n2.5 2.4\n3 2.4 turn 5\n", "t.txt"));
  ASSERT_TRUE(turning.Turns());
  const std::vector<int> main_child = MainChildren(turning.skeleton());
  double worst = 0;
  for (double t : {0.2, 0.5, 0.9, 1.3}) {
    MotionFrame f;
    straight.Evaluate(t, f);
    JointFrames frames;
    turning.EvaluateJointFrames(t, main_child, frames);
    for (size_t j = 0; j < straight.skeleton().joints.size(); ++j) {
      const Basis want = RotationZ(f.world_angle_rad[j]);
      for (const auto& [a, b] : {std::pair{want.x, frames.rotation[j].x},
                                 std::pair{want.y, frames.rotation[j].y},
                                 std::pair{want.z, frames.rotation[j].z}}) {
        worst = std::max(worst, Length(a - b));
      }
      worst = std::max(worst, Length(frames.world_m[j] - f.world_m[j]));
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(BvhExportTest, UnwritableOutputFailsWithoutLeavingAFile) {
  testing::TempDir dir;
  const std::string script = dir.Write("s.txt", "duration 1\n0 0\n");
  const std::string out = (dir.path() / "missing" / "m.bvh").string();
  const testing::RunResult r = testing::RunDogwalk({"export", script, "-o", out});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace dogwalk
