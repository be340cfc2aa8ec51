// glTF and camera-file export through the real binary, read back with
// tinygltf (Debian's libtinygltf-dev, the loader half): the FK of the glTF's
// own node transforms must reproduce `dogwalk trace`, and its camera must put
// joints on the pixels where the renderer's camera puts them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

#include "cli/run_binary.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/app/camera_track.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/common/diagnostic.h"
#include "dogwalk/output/camera_export.h"
#include "dogwalk/motion/joint_frames.h"
#include "dogwalk/output/gltf_writer.h"
#include "dogwalk/render/hull.h"
#include "test_util.h"

namespace dogwalk {
namespace {

using testing::RunDogwalk;

// A short script through every gait: stand, walk, trot, gallop.
constexpr const char* kScript = "duration 5\nsize 640x360\n0 0\n0.5 0\n1.5 1.0\n2.5 2.4\n4 6\n5 6\n";

tinygltf::Model Load(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = path.ends_with(".glb") ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                          : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  EXPECT_TRUE(ok) << err;
  EXPECT_EQ(err, "");
  EXPECT_EQ(warn, "");
  return model;
}

// The float values of an accessor (tightly packed floats, as dogwalk writes them).
std::vector<float> Floats(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors.at(accessor);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  EXPECT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const size_t n = a.count * tinygltf::GetNumComponentsInType(a.type);
  std::vector<float> out(n);
  std::memcpy(out.data(), m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset,
              n * sizeof(float));
  return out;
}

struct Trs {
  std::array<double, 3> t{};
  std::array<double, 4> r{0, 0, 0, 1};  // x y z w
};

Vec3 Rotate(const std::array<double, 4>& q, const Vec3& v) {
  // v + 2 w (u x v) + 2 u x (u x v)
  const Vec3 u{q[0], q[1], q[2]};
  const Vec3 c = Cross(u, v);
  return v + c * (2 * q[3]) + Cross(u, c) * 2;
}
std::array<double, 4> Compose(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  return {a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
          a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
          a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]};
}

// Every node's local TRS at animation sample k: static values overridden by
// the animation's channels (which must sample time k / fps).
std::vector<Trs> NodesAt(const tinygltf::Model& m, long long k, double fps) {
  std::vector<Trs> nodes(m.nodes.size());
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const tinygltf::Node& n = m.nodes[i];
    EXPECT_TRUE(n.matrix.empty());
    EXPECT_TRUE(n.scale.empty());
    if (!n.translation.empty()) nodes[i].t = {n.translation[0], n.translation[1], n.translation[2]};
    if (!n.rotation.empty()) nodes[i].r = {n.rotation[0], n.rotation[1], n.rotation[2], n.rotation[3]};
  }
  const tinygltf::Animation& anim = m.animations.at(0);
  for (const tinygltf::AnimationChannel& c : anim.channels) {
    const tinygltf::AnimationSampler& s = anim.samplers.at(c.sampler);
    EXPECT_EQ(s.interpolation, "LINEAR");
    EXPECT_FLOAT_EQ(Floats(m, s.input).at(k), static_cast<float>(k / fps));
    const std::vector<float> out = Floats(m, s.output);
    Trs& n = nodes.at(c.target_node);
    if (c.target_path == "translation") {
      n.t = {out.at(3 * k), out.at(3 * k + 1), out.at(3 * k + 2)};
    } else {
      EXPECT_EQ(c.target_path, "rotation");
      n.r = {out.at(4 * k), out.at(4 * k + 1), out.at(4 * k + 2), out.at(4 * k + 3)};
    }
  }
  return nodes;
}

// World position and rotation of every node (parents may come in any order).
void WorldOf(const tinygltf::Model& m, const std::vector<Trs>& local, std::vector<Vec3>& pos,
             std::vector<std::array<double, 4>>& rot) {
  std::vector<int> parent(m.nodes.size(), -1);
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    for (int c : m.nodes[i].children) parent.at(c) = static_cast<int>(i);
  }
  pos.assign(m.nodes.size(), {});
  rot.assign(m.nodes.size(), {0, 0, 0, 1});
  std::vector<bool> done(m.nodes.size(), false);
  std::function<void(int)> solve = [&](int i) {
    if (done[i]) return;
    const Vec3 t{local[i].t[0], local[i].t[1], local[i].t[2]};
    if (parent[i] < 0) {
      pos[i] = t;
      rot[i] = local[i].r;
    } else {
      solve(parent[i]);
      pos[i] = pos[parent[i]] + Rotate(rot[parent[i]], t);
      rot[i] = Compose(rot[parent[i]], local[i].r);
    }
    done[i] = true;
  };
  for (size_t i = 0; i < m.nodes.size(); ++i) solve(static_cast<int>(i));
}

int NodeNamed(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    if (m.nodes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// Trace rows as name -> values, one map per frame.
std::vector<std::map<std::string, double>> ReadTrace(const std::string& csv) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::map<std::string, double> values;
    size_t i = 0;
    for (std::string cell; std::getline(row, cell, ','); ++i) {
      if (names.at(i).ends_with("_x") || names.at(i).ends_with("_y") || names.at(i).ends_with("_z")) {
        values[names[i]] = std::stod(cell);
      }
    }
    rows.push_back(values);
  }
  return rows;
}

class GltfExport : public ::testing::Test {
 protected:
  void SetUp() override { script_ = dir_.Write("run.txt", kScript); }
  std::string Path(const std::string& name) const { return (dir_.path() / name).string(); }
  testing::TempDir dir_;
  std::string script_;
};

TEST_F(GltfExport, NodeTransformsReproduceTheTraceAtEveryGait) {
  const auto trace = RunDogwalk({"trace", script_, "-o", "-"});
  ASSERT_EQ(trace.exit_code, 0) << trace.err;
  const std::vector<std::map<std::string, double>> rows = ReadTrace(trace.out);
  for (const char* name : {"dog.gltf", "dog.glb"}) {
    SCOPED_TRACE(name);
    const auto r = RunDogwalk({"export", script_, "-o", Path(name)});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const tinygltf::Model m = Load(Path(name));
    const Animation a = Animation::Load(ParseScript(kScript, "run.txt"));
    ASSERT_EQ(rows.size(), static_cast<size_t>(a.FrameCount()));
    ASSERT_EQ(m.animations.size(), 1u);
    // Every joint is a node of the same name; the skin lists them all.
    ASSERT_EQ(m.skins.size(), 1u);
    EXPECT_EQ(m.skins[0].joints.size(), a.skeleton().joints.size());
    const int times = m.animations[0].samplers.at(0).input;
    EXPECT_EQ(m.accessors.at(times).count, static_cast<size_t>(a.FrameCount()));
    double worst = 0;
    for (long long k : {0LL, 15LL, 40LL, 70LL, 110LL, a.FrameCount() - 1}) {
      std::vector<Vec3> pos;
      std::vector<std::array<double, 4>> rot;
      WorldOf(m, NodesAt(m, k, a.Fps()), pos, rot);
      for (const Joint& joint : a.skeleton().joints) {
        const int node = NodeNamed(m, joint.name);
        ASSERT_GE(node, 0) << joint.name;
        const Vec3 want{rows[k].at(joint.name + "_x"), rows[k].at(joint.name + "_y"),
                        rows[k].at(joint.name + "_z")};
        worst = std::max(worst, Length(pos[node] - want));
      }
    }
    RecordProperty(std::string("worst_m_") + name, std::to_string(worst));
    std::printf("%s: worst joint distance from the trace %.3g m\n", name, worst);
    EXPECT_LT(worst, 1e-4);  // the brief's 0.1 mm
  }
}

TEST_F(GltfExport, CameraPutsJointsOnTheRenderersPixels) {
  const Animation a = Animation::Load(ParseScript(kScript, "run.txt"));
  for (const auto& [kind_name, kind] :
       std::vector<std::pair<std::string, CameraKind>>{{"follow", CameraKind::kFollow},
                                                       {"fixed", CameraKind::kFixed},
                                                       {"three-quarter", CameraKind::kThreeQuarter},
                                                       {"front", CameraKind::kFront}}) {
    SCOPED_TRACE(kind_name);
    const std::string path = Path(kind_name + ".glb");
    const auto r = RunDogwalk({"export", script_, "-o", path, "--camera", kind_name});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const tinygltf::Model m = Load(path);
    const CameraTrack track(a, kind, 640, 360);  // the script's size
    const int cam_node = NodeNamed(m, "dogwalk_camera");
    ASSERT_GE(cam_node, 0);
    const tinygltf::Camera& cam = m.cameras.at(m.nodes[cam_node].camera);
    const bool perspective = kind == CameraKind::kThreeQuarter || kind == CameraKind::kFront;
    EXPECT_EQ(cam.type, perspective ? "perspective" : "orthographic");
    double worst_px = 0;
    for (long long k : {0LL, 33LL, 90LL, a.FrameCount() - 1}) {
      std::vector<Vec3> pos;
      std::vector<std::array<double, 4>> rot;
      WorldOf(m, NodesAt(m, k, a.Fps()), pos, rot);
      const Camera want = track.At(a.TravelM(k));
      // World to camera: R^T (p - eye), by the conjugate quaternion.
      std::array<double, 4> inv = rot[cam_node];
      inv[0] = -inv[0], inv[1] = -inv[1], inv[2] = -inv[2];
      for (const Vec3& joint : a.PoseAt(k).world_m) {
        const Vec3 v = Rotate(inv, joint - pos[cam_node]);
        double ndc_x, ndc_y;
        if (cam.type == "perspective") {
          const double t = std::tan(cam.perspective.yfov / 2);
          EXPECT_DOUBLE_EQ(cam.perspective.aspectRatio, 640.0 / 360);
          ASSERT_LT(v.z, 0);  // in front
          ndc_x = v.x / (cam.perspective.aspectRatio * t * -v.z);
          ndc_y = v.y / (t * -v.z);
        } else {
          ndc_x = v.x / cam.orthographic.xmag;
          ndc_y = v.y / cam.orthographic.ymag;
        }
        const Vec2 got{320 * (1 + ndc_x), 180 * (1 - ndc_y)};
        const Vec2 px = want.ToPixel(joint);
        worst_px = std::max({worst_px, std::abs(got.x - px.x), std::abs(got.y - px.y)});
      }
    }
    std::printf("%s camera: worst pixel difference %.3g px\n", kind_name.c_str(), worst_px);
    EXPECT_LT(worst_px, 0.01);
  }
}

TEST_F(GltfExport, SameScriptGivesTheSameBytes) {
  ASSERT_EQ(RunDogwalk({"export", script_, "-o", Path("a.glb")}).exit_code, 0);
  // --format overrides the extension: a .bin written as glb is the same glb.
  ASSERT_EQ(RunDogwalk({"export", script_, "-o", Path("c.bin"), "--format", "glb"}).exit_code, 0);
  EXPECT_EQ(testing::ReadAll(Path("c.bin")), testing::ReadAll(Path("a.glb")));
  EXPECT_EQ(testing::ReadAll(Path("c.bin")).substr(0, 4), "glTF");
}

TEST_F(GltfExport, RefusesAnExistingFileAndAnUnwritablePath) {
  const std::string path = dir_.Write("old.glb", "old");
  auto r = RunDogwalk({"export", script_, "-o", path});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(path + " already exists; pass --overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(testing::ReadAll(path), "old");
  r = RunDogwalk({"export", script_, "-o", path, "--overwrite"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(testing::ReadAll(path).substr(0, 4), "glTF");

  const std::string missing = Path("no/such/folder/dog.gltf");
  r = RunDogwalk({"export", script_, "-o", missing});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(missing), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(missing));
}

// Skinning the body mesh follows the posed hull to this (tests/render/hull_mesh_test.cpp
// measures the skinning itself; here float positions and weights add a little).
constexpr double kHullSkinningBoundM = 0.025;

// An accessor's values, of its component type.
template <typename T>
std::vector<T> Values(const tinygltf::Model& m, int accessor, int component_type) {
  const tinygltf::Accessor& a = m.accessors.at(accessor);
  EXPECT_EQ(a.componentType, component_type);
  const tinygltf::BufferView& v = m.bufferViews.at(a.bufferView);
  const size_t n = a.count * tinygltf::GetNumComponentsInType(a.type);
  std::vector<T> out(n);
  std::memcpy(out.data(), m.buffers.at(v.buffer).data.data() + v.byteOffset + a.byteOffset,
              n * sizeof(T));
  return out;
}

// The body mesh: BuildHullMesh's, in the file as a skinned primitive on a
// root node; skinned with the file's own node transforms and inverse bind
// matrices it lands on the hull the renderer poses; --no-mesh leaves it out.
// The body mesh of primitive `p` skinned by the file's joints at `frames`
// (each joint's world TRS times its inverse bind matrix, column-major,
// blended by the weights), against the hull the renderer poses: the worst
// distance of a vertex, m.
double WorstSkinnedMeshErrorM(const tinygltf::Model& m, const tinygltf::Primitive& p,
                              const Animation& a, const HullLayout& layout,
                              std::initializer_list<long long> frames) {
  const std::vector<float> pos = Values<float>(m, p.attributes.at("POSITION"), TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::vector<uint16_t> jnt =
      Values<uint16_t>(m, p.attributes.at("JOINTS_0"), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const std::vector<float> wgt = Values<float>(m, p.attributes.at("WEIGHTS_0"), TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::vector<float> ibm = Floats(m, m.skins[0].inverseBindMatrices);
  const std::vector<int>& joints = m.skins[0].joints;
  HullFrame hull;
  double worst = 0;
  for (long long k : frames) {
    std::vector<Vec3> wp;
    std::vector<std::array<double, 4>> wr;
    WorldOf(m, NodesAt(m, k, a.Fps()), wp, wr);
    hull.Build(layout, a.PoseAt(k).world_m, Camera::Orthographic({0, 0, 0}, {0, 0}, 1, 1), 0, 0, 0);
    for (size_t v = 0; v < pos.size() / 3; ++v) {
      const Vec3 rest{pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]};
      Vec3 got{};
      for (int i = 0; i < 4; ++i) {
        const int j = jnt[4 * v + i];
        const float* b = &ibm[16 * j];
        const Vec3 local{b[0] * rest.x + b[4] * rest.y + b[8] * rest.z + b[12],
                         b[1] * rest.x + b[5] * rest.y + b[9] * rest.z + b[13],
                         b[2] * rest.x + b[6] * rest.y + b[10] * rest.z + b[14]};
        const int n = joints.at(j);
        got = got + (wp[n] + Rotate(wr[n], local)) * wgt[4 * v + i];
      }
      worst = std::max(worst, Length(got - hull.world()[v]));
    }
  }
  return worst;
}

TEST_F(GltfExport, BodyMeshIsTheHullSkinnedToTheJoints) {
  const Animation a = Animation::Load(ParseScript(kScript, "run.txt"));
  const HullLayout layout = BuildHullLayout(a.skeleton(), a.hull());
  const HullMesh want = BuildHullMesh(layout, a.skeleton());
  ASSERT_FALSE(want.empty());
  const std::string path = Path("body.glb");
  ASSERT_EQ(RunDogwalk({"export", script_, "-o", path}).exit_code, 0);
  const tinygltf::Model m = Load(path);
  const int body = NodeNamed(m, "dogwalk_body");
  ASSERT_GE(body, 0);
  const tinygltf::Node& node = m.nodes[body];
  EXPECT_EQ(node.skin, 0);
  EXPECT_TRUE(node.translation.empty() && node.rotation.empty() && node.matrix.empty());
  const auto& roots = m.scenes.at(0).nodes;
  EXPECT_NE(std::find(roots.begin(), roots.end(), body), roots.end());
  ASSERT_EQ(m.meshes.at(node.mesh).primitives.size(), 1u);
  const tinygltf::Primitive& p = m.meshes[node.mesh].primitives[0];
  EXPECT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
  ASSERT_GE(p.material, 0);
  EXPECT_EQ(m.materials.at(p.material).pbrMetallicRoughness.metallicFactor, 0);
  const std::vector<float> pos = Values<float>(m, p.attributes.at("POSITION"), TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::vector<float> nrm = Values<float>(m, p.attributes.at("NORMAL"), TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::vector<uint16_t> jnt =
      Values<uint16_t>(m, p.attributes.at("JOINTS_0"), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const std::vector<float> wgt = Values<float>(m, p.attributes.at("WEIGHTS_0"), TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::vector<uint32_t> idx = Values<uint32_t>(m, p.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  const size_t nv = want.positions_m.size();
  ASSERT_EQ(pos.size(), 3 * nv);
  ASSERT_EQ(nrm.size(), 3 * nv);
  ASSERT_EQ(jnt.size(), 4 * nv);
  ASSERT_EQ(wgt.size(), 4 * nv);
  ASSERT_EQ(idx.size(), 3 * want.triangles.size());
  for (size_t t = 0; t < want.triangles.size(); ++t) {
    for (int i = 0; i < 3; ++i) ASSERT_EQ(idx[3 * t + i], static_cast<uint32_t>(want.triangles[t][i]));
  }
  for (size_t v = 0; v < nv; ++v) {
    EXPECT_EQ(pos[3 * v], static_cast<float>(want.positions_m[v].x));
    EXPECT_EQ(pos[3 * v + 2], static_cast<float>(want.positions_m[v].z));
    EXPECT_NEAR(wgt[4 * v] + wgt[4 * v + 1] + wgt[4 * v + 2] + wgt[4 * v + 3], 1, 2e-7);
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(static_cast<int>(jnt[4 * v + i]), want.joints[v][i]);
      EXPECT_NEAR(wgt[4 * v + i], want.weights[v][i], 1e-7);
    }
  }

  // Skin with the file's joints at a few frames.
  const double worst =
      WorstSkinnedMeshErrorM(m, p, a, layout, {0, 40, 70, 110, a.FrameCount() - 1});
  std::printf("glTF body mesh skinned by the file's joints: worst %.3f mm from the hull\n",
              worst * 1e3);
  EXPECT_LT(worst, kHullSkinningBoundM);

  // --no-mesh: the skeleton only; BVH has no mesh to leave out.
  ASSERT_EQ(RunDogwalk({"export", script_, "-o", Path("bones.gltf"), "--no-mesh"}).exit_code, 0);
  const tinygltf::Model bones = Load(Path("bones.gltf"));
  EXPECT_TRUE(bones.meshes.empty());
  EXPECT_TRUE(bones.materials.empty());
  EXPECT_EQ(NodeNamed(bones, "dogwalk_body"), -1);
  EXPECT_EQ(bones.skins.size(), 1u);
  const auto r = RunDogwalk({"export", script_, "-o", Path("m.bvh"), "--no-mesh"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--no-mesh: a BVH holds no mesh; --no-mesh applies to glTF (.gltf, .glb) only"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(Path("m.bvh")));
}

// A turning script (docs/interchange.md, "Turning scripts"): FK of the
// glTF's node transforms puts every joint of every frame of the figure of
// eight where the renderer poses it; only the side branches' translations
// are animated besides the root's; the skinned body follows the hull.
TEST_F(GltfExport, TurningScriptReproducesTheRenderedPosesOfTheFigureOfEight) {
  const std::string script = DOGWALK_SOURCE_DIR "/scenes/figure-eight.txt";
  const std::string path = Path("eight.glb");
  const auto r = RunDogwalk({"export", script, "-o", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const tinygltf::Model m = Load(path);
  const Animation a = Animation::Load(ParseScript(ReadTextFile(script), script));
  ASSERT_TRUE(a.Turns());
  const std::vector<int> main_child = MainChildren(a.skeleton());
  std::vector<std::string> moving, want_moving;
  for (const tinygltf::AnimationChannel& c : m.animations.at(0).channels) {
    const std::string& name = m.nodes.at(c.target_node).name;
    if (c.target_path == "translation" && name != "pelvis" && name != "dogwalk_camera") {
      moving.push_back(name);
    }
  }
  for (size_t j = 1; j < a.skeleton().joints.size(); ++j) {
    if (main_child[a.skeleton().joints[j].parent] != static_cast<int>(j)) {
      want_moving.push_back(a.skeleton().joints[j].name);
    }
  }
  EXPECT_EQ(moving, want_moving);
  EXPECT_GE(moving.size(), 8u);  // hips, tail, pelvis bone, sternum, scapulae, jaw, ears

  double worst = 0;
  for (long long k = 0; k < a.FrameCount(); ++k) {
    std::vector<Vec3> pos;
    std::vector<std::array<double, 4>> rot;
    WorldOf(m, NodesAt(m, k, a.Fps()), pos, rot);
    const Pose want = a.PoseAt(k);
    for (size_t j = 0; j < a.skeleton().joints.size(); ++j) {
      worst = std::max(worst, Length(pos[j] - want.world_m[j]));
    }
  }
  std::printf("figure of eight: worst joint %.3g m from the renderer's\n", worst);
  EXPECT_LT(worst, 1e-3);  // the brief's 1 mm; 32-bit floats give micrometres
  EXPECT_LT(worst, 2e-5);

  // The body mesh skinned by the file's joints against the hull the renderer
  // poses, as BodyMeshIsTheHullSkinnedToTheJoints does for a straight script.
  const HullLayout layout = BuildHullLayout(a.skeleton(), a.hull());
  const int body = NodeNamed(m, "dogwalk_body");
  ASSERT_GE(body, 0);
  const tinygltf::Primitive& p = m.meshes.at(m.nodes[body].mesh).primitives.at(0);
  const std::vector<float> pos = Values<float>(m, p.attributes.at("POSITION"), TINYGLTF_COMPONENT_TYPE_FLOAT);
  const std::vector<uint16_t> jnt =
      Values<uint16_t>(m, p.attributes.at("JOINTS_0"), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const std::vector<float> wgt = Values<float>(m, p.attributes.at("WEIGHTS_0"), TINYGLTF_COMPONENT_TYPE_FLOAT);
  const double worst_skin =
      WorstSkinnedMeshErrorM(m, p, a, layout, {0, 60, 120, 170, 230, 290, a.FrameCount() - 1});
  std::printf("figure of eight's body mesh skinned by the file's joints: worst %.3f mm from the hull\n",
              worst_skin * 1e3);
  EXPECT_LT(worst_skin, kHullSkinningBoundM);
}

// The camera CSV for BVH users: its pose and projection put joints on the
// renderer's pixels, and an existing camera file stops the export before
// anything is written.
TEST_F(GltfExport, CameraCsvReproducesTheRenderersProjection) {
  const Animation a = Animation::Load(ParseScript(kScript, "run.txt"));
  const std::string csv = Path("cam.csv");
  auto r = RunDogwalk({"export", script_, "-o", Path("m.bvh"), "--camera-file", csv, "--camera",
                       "three-quarter", "--size", "800x600"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(testing::ReadAll(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frame,time_s,projection,x_m,y_m,z_m,qx,qy,qz,qw,yfov_deg,view_height_m,"
                  "width_px,height_px");
  const CameraTrack track(a, CameraKind::kThreeQuarter, 800, 600);
  long long rows = 0;
  double worst_px = 0;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::vector<std::string> c;
    for (std::string cell; std::getline(s, cell, ',');) c.push_back(cell);
    ASSERT_EQ(c.size(), 14u) << line;
    EXPECT_EQ(c[11], "") << line;  // view_height_m: orthographic only
    EXPECT_EQ(std::stoll(c[0]), rows);
    EXPECT_EQ(c[2], "perspective");
    CameraPose pose;
    pose.orthographic = false;
    pose.position_m = {std::stod(c[3]), std::stod(c[4]), std::stod(c[5])};
    pose.rotation_xyzw = {std::stod(c[6]), std::stod(c[7]), std::stod(c[8]), std::stod(c[9])};
    pose.yfov_rad = std::stod(c[10]) * std::numbers::pi / 180;
    pose.aspect = 800.0 / 600;
    if (rows % 25 == 0) {
      const Camera want = track.At(a.TravelM(rows));
      for (const Vec3& p : a.PoseAt(rows).world_m) {
        const Vec2 got = ProjectWithPose(pose, 800, 600, p), px = want.ToPixel(p);
        worst_px = std::max({worst_px, std::abs(got.x - px.x), std::abs(got.y - px.y)});
      }
    }
    ++rows;
  }
  EXPECT_EQ(rows, a.FrameCount());
  std::printf("camera CSV: worst pixel difference %.3g px\n", worst_px);
  EXPECT_LT(worst_px, 0.05);  // 6 decimals of metres, 9 of the quaternion

  // Existing camera file: refused, and the motion file is not written either.
  r = RunDogwalk({"export", script_, "-o", Path("n.bvh"), "--camera-file", csv});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find(csv + " already exists"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(Path("n.bvh")));
  r = RunDogwalk({"export", script_, "-o", Path("n.bvh"), "--camera-file", Path("cam.txt")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--camera-file: '" + Path("cam.txt") + "' names no camera file format"),
            std::string::npos)
      << r.err;
}

// The whole animation is held in memory: a glTF past the limit is refused
// before a single frame is evaluated or a byte written.
TEST(GltfWriter, RefusesAnAnimationTooLargeToHoldInMemory) {
  Skeleton sk;
  sk.joints.push_back({"pelvis", -1, BodySide::kCenter, {0, 0.5, 0}});
  sk.joints.push_back({"tip", 0, BodySide::kCenter, {0.3, 0, 0}});
  GltfExportInput in;
  in.skeleton = &sk;
  in.fps = 1000;
  in.frame_count = 20'000'000;
  ASSERT_GT(GltfBufferBytes(2, in.frame_count, false), kMaxGltfBufferBytes);
  long long evaluated = 0;
  in.motion = [&evaluated](long long, MotionFrame&) { ++evaluated; };
  std::ostringstream out;
  try {
    WriteGltf(in, GltfContainer::kGlb, out);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--output: a glTF of 20000000 frames needs a "),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(evaluated, 0);
  EXPECT_EQ(out.str(), "");
}

TEST(CameraPose, OrthographicAndPerspectiveCamerasMatchToPixel) {
  for (CameraKind kind : {CameraKind::kFollow, CameraKind::kFixed, CameraKind::kThreeQuarter,
                          CameraKind::kFront}) {
    Framing f;
    f.length_m = 1.2;
    f.height_m = 0.7;
    f.center_z_m = 0.05;
    const Camera cam = MakeCamera(kind, f, 3.5, 10, 1000, 500);
    const CameraPose pose = PoseOfCamera(cam, 1000, 500);
    EXPECT_EQ(pose.orthographic, kind == CameraKind::kFollow || kind == CameraKind::kFixed);
    for (const Vec3& p : {Vec3{3, 0, 0}, Vec3{4.1, 0.6, -0.2}, Vec3{2.9, 0.3, 0.25}}) {
      const Vec2 got = ProjectWithPose(pose, 1000, 500, p), want = cam.ToPixel(p);
      EXPECT_NEAR(got.x, want.x, 1e-9);
      EXPECT_NEAR(got.y, want.y, 1e-9);
    }
  }
}

}  // namespace
}  // namespace dogwalk
