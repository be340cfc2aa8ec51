// The glTF, the BVH and the camera script imported into Debian's Blender,
// headless, as docs/interchange.md tells users to (tests/blender/roundtrip.py):
// joint positions against the trace, fps and frame count, the imported
// cameras against the renderer's pixels, and no stub bones; and a turning
// script's glTF and BVH against its trace.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/run_binary.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/app/camera_track.h"
#include "dogwalk/render/hull.h"
#include "test_util.h"

namespace dogwalk {
namespace {

using testing::RunDogwalk;

TEST(BlenderRoundTrip, GltfBvhAndCameraScriptMatchTheTraceAndTheRenderer) {
  ASSERT_TRUE(std::filesystem::exists("/usr/bin/blender"))
      << "Debian's blender is missing: scripts/setup.sh installs it";
  testing::TempDir dir;
  constexpr const char* kScript = "duration 2\nsize 640x360\n0 0.4\n1 1.2\n2 2.6\n";
  const std::string script = dir.Write("s.txt", kScript);
  // Trotting into a left turn of 1.9 m radius, rolling into the bank.
  constexpr const char* kTurnScript = "duration 2\nsize 640x360\n0 1.2\n0.5 2 turn 60 ease\n2 2 turn 60\n";
  const std::string turn_script = dir.Write("turn.txt", kTurnScript);
  const auto path = [&dir](const char* name) { return (dir.path() / name).string(); };
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"export", script, "-o", path("dog.glb"), "--camera", "three-quarter"},
        std::vector<std::string>{"export", script, "-o", path("dog.bvh"), "--camera", "follow",
                                 "--camera-file", path("camera.py")},
        std::vector<std::string>{"trace", script, "-o", path("trace.csv")},
        std::vector<std::string>{"export", turn_script, "-o", path("turn.glb")},
        std::vector<std::string>{"export", turn_script, "-o", path("turn.bvh")},
        std::vector<std::string>{"trace", turn_script, "-o", path("turn.csv")}}) {
    const auto r = RunDogwalk(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }

  const Animation a = Animation::Load(ParseScript(kScript, script));
  // The glTF carries the perspective camera, the script the orthographic one.
  const CameraTrack perspective(a, CameraKind::kThreeQuarter, 640, 360);
  const CameraTrack orthographic(a, CameraKind::kFollow, 640, 360);
  const std::vector<long long> frames{0, 17, 38, a.FrameCount() - 1};
  std::string joints, gltf_pixels, script_pixels, branching;
  std::vector<int> children(a.skeleton().joints.size());
  for (const Joint& j : a.skeleton().joints) {
    joints += fmt::format("{}\"{}\"", joints.empty() ? "" : ",", j.name);
    if (j.parent >= 0) ++children[j.parent];
  }
  for (size_t j = 0; j < children.size(); ++j) {
    if (children[j] < 2) continue;
    branching += fmt::format("{}\"{}\"", branching.empty() ? "" : ",", a.skeleton().joints[j].name);
  }
  for (const auto& [track, pixels] : {std::pair{&perspective, &gltf_pixels},
                                      std::pair{&orthographic, &script_pixels}}) {
    for (long long k : frames) {
      const Camera cam = track->At(a.TravelM(k));
      const Pose pose = a.PoseAt(k);
      for (size_t j = 0; j < pose.world_m.size(); j += 3) {
        const Vec2 px = cam.ToPixel(pose.world_m[j]);
        *pixels += fmt::format("{}[{},\"{}\",{:.6f},{:.6f}]", pixels->empty() ? "" : ",", k,
                               a.skeleton().joints[j].name, px.x, px.y);
      }
    }
  }
  std::string check_frames;
  for (long long k : frames) check_frames += fmt::format("{}{}", check_frames.empty() ? "" : ",", k);
  const std::string expected = dir.Write(
      "expected.json",
      fmt::format("{{\"fps\":{},\"frames\":{},\"width\":640,\"height\":360,\"check_frames\":[{}],"
                  "\"turn_check_frames\":[0,20,45,59],"
                  "\"joints\":[{}],\"branching\":[{}],\"gltf_pixels\":[{}],"
                  "\"script_pixels\":[{}],\"mesh_vertices\":{}}}",
                  a.Fps(), a.FrameCount(), check_frames, joints, branching, gltf_pixels,
                  script_pixels,
                  BuildHullMesh(BuildHullLayout(a.skeleton(), a.hull()), a.skeleton())
                      .positions_m.size()));

  // Debian's Blender runs its Python against the first python3 on PATH
  // (../shared/notes/blender-in-tests.md): put /usr/bin first.
  testing::RunOptions options;
  options.env = {"PATH=/usr/bin:/bin"};
  const testing::RunResult r = testing::RunProgram(
      "/usr/bin/blender",
      {"-b", "--factory-startup", "--python-exit-code", "1", "--python",
       DOGWALK_SOURCE_DIR "/tests/blender/roundtrip.py", "--", path("dog.glb"), path("dog.bvh"),
       path("camera.py"), path("trace.csv"), expected, path("turn.glb"), path("turn.bvh"),
       path("turn.csv")},
      options);
  const size_t at = r.out.find("ROUNDTRIP ");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  ASSERT_NE(at, std::string::npos) << r.out << r.err;
  std::printf("%s\n", r.out.substr(at, r.out.find('\n', at) - at).c_str());
}

}  // namespace
}  // namespace dogwalk
