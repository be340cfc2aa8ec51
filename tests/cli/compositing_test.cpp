// EXR frames as a compositor uses them (docs/render.md, "EXR channels and
// attributes"), rendered by the real binary and read back with OpenEXR:
//   - a transparent frame laid over a plate with `oiiotool --over` has no
//     fringe: premultiplied edges, result = fg + (1 - A) * plate, and over
//     the default colour it is the opaque frame;
//   - worldToNDC puts each joint on the pixel where it is drawn, and
//     worldToCamera's z is the Z channel there;
//   - Z separates the near and far legs by the dog's track width.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <Imath/ImathMatrix.h>
#include <Imath/ImathVec.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <gtest/gtest.h>

#include "cli/run_binary.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/app/camera_track.h"
#include "dogwalk/dog/dog_loader.h"
#include "dogwalk/render/frame_painter.h"
#include "test_util.h"

namespace dogwalk {
namespace {

using testing::RunDogwalk;
using testing::RunProgram;

constexpr int kW = 640, kH = 360;
// A steady trot, 2 s: legs apart in every frame's side view at some point.
constexpr const char* kScript = "duration 2\nsize 640x360\n0 2.2\n2 2.2\n";

// Every channel of an EXR as floats, row-major, and its header.
struct Exr {
  Imf::Header header;
  std::map<std::string, std::vector<float>> channels;
  const std::vector<float>& operator[](const std::string& name) const { return channels.at(name); }
  float At(const std::string& name, int x, int y) const {
    return channels.at(name)[static_cast<size_t>(y) * kW + x];
  }
};

Exr ReadExr(const std::string& path) {
  Imf::InputFile in(path.c_str());
  Exr e;
  e.header = in.header();
  const Imath::Box2i dw = in.header().dataWindow();
  EXPECT_EQ(dw.max.x - dw.min.x + 1, kW);
  EXPECT_EQ(dw.max.y - dw.min.y + 1, kH);
  Imf::FrameBuffer fb;
  for (auto it = in.header().channels().begin(); it != in.header().channels().end(); ++it) {
    std::vector<float>& v = e.channels[it.name()];
    v.resize(static_cast<size_t>(kW) * kH);
    fb.insert(it.name(), Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(v.data()), sizeof(float),
                                    kW * sizeof(float)));
  }
  in.setFrameBuffer(fb);
  in.readPixels(dw.min.y, dw.max.y);
  return e;
}

class CompositingTest : public ::testing::Test {
 protected:
  void SetUp() override { script_ = dir_.Write("trot.txt", kScript); }
  // Renders `frames` as EXR into dir_/<name>.####.exr with `extra` options.
  void Render(const std::string& name, const std::string& frames,
              const std::vector<std::string>& extra) {
    std::vector<std::string> args{"render", script_, "--format", "exr", "--frames", frames,
                                  "--output", Path(name + ".####.exr"), "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const testing::RunResult r = RunDogwalk(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  std::string Path(const std::string& name) const { return (dir_.path() / name).string(); }
  void Oiiotool(const std::vector<std::string>& args) const {
    const testing::RunResult r = RunProgram("/usr/bin/oiiotool", args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  testing::TempDir dir_;
  std::string script_;
};

TEST_F(CompositingTest, TransparentExrOverAPlateWithOiiotoolHasNoFringe) {
  ASSERT_TRUE(std::filesystem::exists("/usr/bin/oiiotool"))
      << "oiiotool is missing: scripts/setup.sh installs openimageio-tools";
  for (const char* camera : {"follow", "three-quarter"}) {
    SCOPED_TRACE(camera);
    const std::string fg = std::string("fg-") + camera, ref = std::string("ref-") + camera;
    Render(fg, "17", {"--camera", camera, "--background", "transparent", "--hud"});
    Render(ref, "17", {"--camera", camera, "--hud"});
    // Two plates: the default background (the opaque frame is the oracle)
    // and a saturated colour far from it (a fringe would show most there).
    const Rgba d = FrameStyle{}.background;
    const std::vector<std::array<float, 3>> plates{{d.r, d.g, d.b}, {0.02f, 0.45f, 0.9f}};
    for (size_t k = 0; k < plates.size(); ++k) {
      const auto& c = plates[k];
      const std::string plate = Path(fmt::format("plate{}-{}.exr", k, camera));
      const std::string comp = Path(fmt::format("comp{}-{}.exr", k, camera));
      Oiiotool({"--pattern", fmt::format("constant:color={:.9g},{:.9g},{:.9g},1", c[0], c[1], c[2]),
                fmt::format("{}x{}", kW, kH), "4", "-d", "half", "-o", plate});
      // The dogwalk frame's R, G, B, A over the plate (Z is not composited).
      Oiiotool({Path(fg + ".0017.exr"), "--ch", "R,G,B,A", plate, "--over", "-d", "float", "-o", comp});
      const Exr f = ReadExr(Path(fg + ".0017.exr")), p = ReadExr(plate), o = ReadExr(comp),
                r = ReadExr(Path(ref + ".0017.exr"));
      int edges = 0, empty = 0;
      double worst_formula = 0, worst_vs_opaque = 0;
      for (size_t i = 0; i < f["A"].size(); ++i) {
        const float a = f["A"][i];
        ASSERT_GE(a, 0.0f);
        ASSERT_LE(a, 1.0f);
        if (a == 0) {
          ++empty;
          EXPECT_EQ(f["R"][i] + f["G"][i] + f["B"][i], 0.0f) << i;
          EXPECT_EQ(f["Z"][i], std::numeric_limits<float>::infinity()) << i;
        }
        if (a > 0 && a < 1) {
          ++edges;
          // Premultiplied: no channel above alpha (each rounded to half once).
          for (const char* ch : {"R", "G", "B"}) ASSERT_LE(f[ch][i], a * (1 + 1e-3f)) << ch << i;
        }
        EXPECT_FLOAT_EQ(o["A"][i], 1.0f);
        for (const char* ch : {"R", "G", "B"}) {
          const double want = f[ch][i] + (1.0 - a) * p[ch][i];
          worst_formula = std::max(worst_formula, std::abs(o[ch][i] - want));
          if (k == 0) worst_vs_opaque = std::max(worst_vs_opaque, double(std::abs(o[ch][i] - r[ch][i])));
        }
      }
      EXPECT_GT(edges, 1000);           // the dog's edges, the shadow, the HUD (and the grid)
      EXPECT_GT(empty, kW * kH / 2);    // most of the frame is nothing
      EXPECT_LT(worst_formula, 1e-5);   // fg + (1 - A) * plate, up to float rounding
      // Over the default colour: the opaque frame, to within half precision
      // (a fringe - straight colour taken as premultiplied, or edges mixed
      // with the default grey - is tens of times this).
      if (k == 0) {
        EXPECT_LT(worst_vs_opaque, 2e-3);
      }
    }
  }
}

// The camera attributes, frame by frame, against the renderer's own camera
// and the pixels: worldToNDC lands each joint on its pixel, worldToCamera's z
// is the Z there for joints on the near side.
TEST_F(CompositingTest, ExrCameraMatricesPutJointsWhereTheyAreDrawn) {
  const Animation a = Animation::Load(ParseScript(kScript, script_));
  // The fixed camera sees the dog only mid-script.
  for (const auto& [name, kind, frames] :
       {std::tuple{"follow", CameraKind::kFollow, std::vector<long long>{0, 23, 59}},
        std::tuple{"three-quarter", CameraKind::kThreeQuarter, std::vector<long long>{0, 23, 59}},
        std::tuple{"front", CameraKind::kFront, std::vector<long long>{0, 23, 59}},
        std::tuple{"fixed", CameraKind::kFixed, std::vector<long long>{30}}}) {
    SCOPED_TRACE(name);
    std::string list;
    for (long long f : frames) list += fmt::format("{}{}", list.empty() ? "" : ",", f);
    // The skeleton style draws every joint as a dot, at the joint's own depth.
    Render(name, list, {"--camera", name, "--background", "transparent", "--style", "skeleton"});
    const CameraTrack track(a, kind, kW, kH);
    for (long long frame : frames) {
      SCOPED_TRACE(frame);
      const Exr e = ReadExr(Path(fmt::format("{}.{:04d}.exr", name, frame)));
      ASSERT_TRUE(Imf::hasWorldToNDC(e.header));
      ASSERT_TRUE(Imf::hasWorldToCamera(e.header));
      const Imath::M44f& ndc = Imf::worldToNDC(e.header);
      const Imath::M44f& cam = Imf::worldToCamera(e.header);
      const Camera camera = track.At(a.TravelM(frame));
      const Pose pose = a.PoseAt(frame);
      const Skeleton& sk = a.skeleton();
      double worst_px = 0, worst_near_depth_m = 0;
      int near_joints = 0;
      for (size_t j = 0; j < pose.world_m.size(); ++j) {
        const Vec3 w = pose.world_m[j];
        const Imath::V3f p(static_cast<float>(w.x), static_cast<float>(w.y), static_cast<float>(w.z));
        const Imath::V3f n = p * ndc;  // Imath divides by w
        const double px = n.x * kW, py = n.y * kH;
        const Vec2 drawn = camera.ToPixel(w);
        worst_px = std::max({worst_px, std::abs(px - drawn.x), std::abs(py - drawn.y)});
        const int x = static_cast<int>(std::floor(px)), y = static_cast<int>(std::floor(py));
        ASSERT_TRUE(x >= 0 && x < kW && y >= 0 && y < kH) << sk.joints[j].name;
        // The joint's dot covers its pixel: drawn there, with depth.
        EXPECT_GT(e.At("A", x, y), 0.99f) << sk.joints[j].name;
        const float z_cam = (p * cam).z;
        EXPECT_NEAR(z_cam, camera.DepthM(w), 1e-4) << sk.joints[j].name;
        // Nothing at the pixel is behind the joint's own dot.
        EXPECT_LE(e.At("Z", x, y), z_cam + 1e-3f) << sk.joints[j].name;
        if (sk.joints[j].side == camera.NearSide(Vec3{}) && sk.joints[j].name.find("_j") != std::string::npos) {
          ++near_joints;
          // Z is sampled at the pixel's centre, up to 0.71 px from the joint,
          // where a bone meeting the joint may be nearer by its depth slope
          // (depth change per pixel along it): allow that for the steepest one.
          double slope_m_per_px = 0;
          for (size_t k = 0; k < sk.joints.size(); ++k) {
            if (static_cast<int>(k) != sk.joints[j].parent && sk.joints[k].parent != static_cast<int>(j)) continue;
            const Vec2 a = camera.ToPixel(w), b = camera.ToPixel(pose.world_m[k]);
            const double len_px = std::hypot(b.x - a.x, b.y - a.y);
            if (len_px > 0) {
              slope_m_per_px = std::max(slope_m_per_px,
                                        std::abs(camera.DepthM(pose.world_m[k]) - camera.DepthM(w)) / len_px);
            }
          }
          const double excess = std::abs(e.At("Z", x, y) - z_cam) - 0.71 * slope_m_per_px;
          worst_near_depth_m = std::max(worst_near_depth_m, excess);
        }
      }
      EXPECT_LT(worst_px, 0.5);  // in fact float rounding: about 1e-4 px
      EXPECT_EQ(near_joints, 8);  // two legs of four joints
      // Beyond the bones' slope over the distance to the pixel's centre, Z is
      // the joint's depth within float rounding and the dot's own extent.
      EXPECT_LT(worst_near_depth_m, 0.5e-3);
    }
  }
}

// Depth resolves the dog: at the follow camera the far legs are the track
// width (twice the dog's half width, fore and hind) behind the near ones.
TEST_F(CompositingTest, DepthSeparatesNearAndFarLegsByTheTrackWidth) {
  const Animation a = Animation::Load(ParseScript(kScript, script_));
  const RawDog dog = LoadRawDog(DefaultDogPath());
  const CameraTrack track(a, CameraKind::kFollow, kW, kH);
  const Skeleton& sk = a.skeleton();
  for (const auto& [near_name, far_name, half_width_m] :
       {std::tuple{"LF_j2", "RF_j2", dog.skeleton.shoulder_half_width_m},
        std::tuple{"LH_j2", "RH_j2", dog.skeleton.hip_half_width_m}}) {
    SCOPED_TRACE(near_name);
    const int near = sk.Find(near_name), far = sk.Find(far_name);
    ASSERT_GE(near, 0);
    ASSERT_GE(far, 0);
    // The frame where the two joints are furthest apart in the image (a
    // trot's diagonal pairs swing opposite), so neither leg hides the other.
    long long best = 0;
    double apart_px = -1;
    for (long long k = 0; k < a.FrameCount(); ++k) {
      const Camera c = track.At(a.TravelM(k));
      const Pose pose = a.PoseAt(k);
      const double d = std::abs(c.ToPixel(pose.world_m[near]).x - c.ToPixel(pose.world_m[far]).x);
      if (d > apart_px) apart_px = d, best = k;
    }
    ASSERT_GT(apart_px, 12);
    const std::string name = fmt::format("depth-{}", near_name);
    // The skeleton style: each leg's bones at its own plane's depth.
    Render(name, std::to_string(best), {"--camera", "follow", "--style", "skeleton"});
    const Exr e = ReadExr(Path(fmt::format("{}.{:04d}.exr", name, best)));
    const Camera c = track.At(a.TravelM(best));
    const Pose pose = a.PoseAt(best);
    const auto z_at = [&](int joint) {
      const Vec2 p = c.ToPixel(pose.world_m[joint]);
      return e.At("Z", static_cast<int>(p.x), static_cast<int>(p.y));
    };
    const float z_near = z_at(near), z_far = z_at(far);
    EXPECT_TRUE(std::isfinite(z_near) && std::isfinite(z_far));
    EXPECT_NEAR(z_far - z_near, 2 * half_width_m, 1e-3) << "frame " << best;
  }
}

}  // namespace
}  // namespace dogwalk
