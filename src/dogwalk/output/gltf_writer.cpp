#include "dogwalk/output/gltf_writer.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "dogwalk/common/check.h"
#include "dogwalk/common/diagnostic.h"

// Debian's libtinygltf-dev, compiled here without its image support: the
// export writes no images, and this is the only file that includes it.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

namespace dogwalk {
namespace {

// One buffer view and accessor per array (floats, or the mesh's unsigned
// integers), appended to the buffer. Every element is a multiple of 4 bytes
// long, so every view starts aligned for its components.
class Arrays {
 public:
  explicit Arrays(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  // `type` is TINYGLTF_TYPE_*, `components` its value count; min/max are
  // written when asked (sampler inputs and POSITION must have them); `target`
  // is the view's TINYGLTF_TARGET_* (0 for animation data, which has none).
  template <typename T>
  int Add(const std::vector<T>& values, int type, int components, bool min_max, int target = 0) {
    std::vector<unsigned char>& bytes = model_.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    bytes.resize(bytes.size() + view.byteLength);
    std::memcpy(bytes.data() + view.byteOffset, values.data(), view.byteLength);
    model_.bufferViews.push_back(view);

    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    a.byteOffset = 0;
    a.componentType = std::is_same_v<T, float>          ? TINYGLTF_COMPONENT_TYPE_FLOAT
                      : std::is_same_v<T, uint16_t>     ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT
                                                        : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, uint16_t> ||
                  std::is_same_v<T, uint32_t>);
    a.type = type;
    a.count = values.size() / components;
    if (min_max) {
      a.minValues.assign(components, std::numeric_limits<double>::infinity());
      a.maxValues.assign(components, -std::numeric_limits<double>::infinity());
      for (size_t i = 0; i < values.size(); ++i) {
        const size_t c = i % components;
        a.minValues[c] = std::min<double>(a.minValues[c], values[i]);
        a.maxValues[c] = std::max<double>(a.maxValues[c], values[i]);
      }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

// Appends q (x, y, z, w) in the hemisphere of the previous one, so LINEAR
// (slerp) interpolation between frames takes the short way.
void AppendQuaternion(std::vector<float>& out, std::array<double, 4> q) {
  if (out.size() >= 4) {
    const float* p = out.data() + out.size() - 4;
    if (p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0) {
      for (double& c : q) c = -c;
    }
  }
  for (double c : q) out.push_back(static_cast<float>(c));
}

void Append(std::vector<float>& out, const Vec3& v) {
  out.push_back(static_cast<float>(v.x));
  out.push_back(static_cast<float>(v.y));
  out.push_back(static_cast<float>(v.z));
}

// Adds a LINEAR sampler and its channel to the animation.
void AddChannel(tinygltf::Animation& anim, int input, int output, int node, const char* path) {
  tinygltf::AnimationSampler s;
  s.input = input;
  s.output = output;
  s.interpolation = "LINEAR";
  anim.samplers.push_back(s);
  tinygltf::AnimationChannel c;
  c.sampler = static_cast<int>(anim.samplers.size()) - 1;
  c.target_node = node;
  c.target_path = path;
  anim.channels.push_back(c);
}

// The hull as a skinned mesh in the skin's bind pose, with a plain material,
// on a root node of its own (glTF ignores a skinned mesh node's transform).
void AddBodyMesh(const HullMesh& hull, Arrays& arrays, tinygltf::Model& model,
                 tinygltf::Scene& scene) {
  std::vector<float> positions, normals, weights;
  std::vector<uint16_t> joints;
  std::vector<uint32_t> indices;
  for (size_t v = 0; v < hull.positions_m.size(); ++v) {
    Append(positions, hull.positions_m[v]);
    Append(normals, hull.normals[v]);
    // Weights in float that still sum to 1: the heaviest takes the rounding.
    std::array<float, 4> w{};
    for (int i = 1; i < 4; ++i) w[i] = static_cast<float>(hull.weights[v][i]);
    w[0] = 1.0f - (w[1] + w[2] + w[3]);
    weights.insert(weights.end(), w.begin(), w.end());
    for (int j : hull.joints[v]) joints.push_back(static_cast<uint16_t>(j));
  }
  for (const auto& t : hull.triangles) {
    for (int i : t) indices.push_back(static_cast<uint32_t>(i));
  }
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.attributes["POSITION"] =
      arrays.Add(positions, TINYGLTF_TYPE_VEC3, 3, true, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["NORMAL"] =
      arrays.Add(normals, TINYGLTF_TYPE_VEC3, 3, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["JOINTS_0"] =
      arrays.Add(joints, TINYGLTF_TYPE_VEC4, 4, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.attributes["WEIGHTS_0"] =
      arrays.Add(weights, TINYGLTF_TYPE_VEC4, 4, false, TINYGLTF_TARGET_ARRAY_BUFFER);
  prim.indices =
      arrays.Add(indices, TINYGLTF_TYPE_SCALAR, 1, false, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  prim.material = static_cast<int>(model.materials.size());

  tinygltf::Material coat;
  coat.name = "dogwalk_coat";
  coat.pbrMetallicRoughness.baseColorFactor = {0.55, 0.42, 0.30, 1.0};  // a tan coat
  coat.pbrMetallicRoughness.metallicFactor = 0;
  coat.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(coat);

  tinygltf::Mesh mesh;
  mesh.name = "dogwalk_body";
  mesh.primitives.push_back(prim);
  model.meshes.push_back(mesh);
  tinygltf::Node node;
  node.name = "dogwalk_body";
  node.mesh = static_cast<int>(model.meshes.size()) - 1;
  node.skin = 0;
  scene.nodes.push_back(static_cast<int>(model.nodes.size()));
  model.nodes.push_back(node);
}

}  // namespace

uint64_t GltfBufferBytes(int joint_count, long long frame_count, bool with_camera,
                         const HullMesh* mesh, int moving_joints) {
  const uint64_t per_frame =
      4 + 12 + 16ull * joint_count + 12ull * moving_joints + (with_camera ? 12 + 16 : 0);
  // Per vertex a position, a normal, 4 joints (uint16) and 4 weights; per triangle 3 uint32.
  const uint64_t mesh_bytes =
      mesh == nullptr ? 0 : (12 + 12 + 8 + 16) * mesh->positions_m.size() + 12 * mesh->triangles.size();
  return per_frame * static_cast<uint64_t>(frame_count) + 64ull * joint_count + mesh_bytes;
}

void WriteGltf(const GltfExportInput& input, GltfContainer container, std::ostream& out) {
  const bool turning = static_cast<bool>(input.joint_frames);
  DOGWALK_CHECK(input.skeleton != nullptr && (input.motion || turning));
  const Skeleton& sk = *input.skeleton;
  const int n = static_cast<int>(sk.joints.size());
  DOGWALK_CHECK(n > 0 && sk.joints[0].parent < 0);
  const bool with_camera = static_cast<bool>(input.camera);
  const HullMesh* mesh = input.mesh != nullptr && !input.mesh->empty() ? input.mesh : nullptr;
  // A turning script's side branches: every child but its parent's main one.
  std::vector<int> moving;
  if (turning) {
    const std::vector<int> main_child = MainChildren(sk);
    for (int j = 1; j < n; ++j) {
      if (main_child[sk.joints[j].parent] != j) moving.push_back(j);
    }
  }
  const uint64_t bytes = GltfBufferBytes(n, input.frame_count, with_camera, mesh,
                                         static_cast<int>(moving.size()));
  if (bytes > kMaxGltfBufferBytes) {
    throw InputError(FileLoc{"--output"},
                     fmt::format("a glTF of {} frames needs a {} MiB buffer in memory, more than "
                                 "the {} MiB glTF exports allow; export a shorter script or "
                                 "fewer fps, or write BVH, which streams any length",
                                 input.frame_count, (bytes + (1 << 20) - 1) >> 20,
                                 kMaxGltfBufferBytes >> 20));
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "dogwalk " DOGWALK_VERSION;
  Arrays arrays(model);

  // Nodes 0..n-1: the joints at rest (offsets, no rotation), as the BVH OFFSETs.
  std::vector<Vec3> rest_world(n);
  for (int j = 0; j < n; ++j) {
    const Joint& joint = sk.joints[j];
    tinygltf::Node node;
    node.name = joint.name;
    node.translation = {joint.offset_m.x, joint.offset_m.y, joint.offset_m.z};
    rest_world[j] = joint.parent < 0 ? joint.offset_m : rest_world[joint.parent] + joint.offset_m;
    if (joint.parent >= 0) model.nodes[joint.parent].children.push_back(j);
    model.nodes.push_back(node);
  }

  // Sample every frame.
  const long long frames = input.frame_count;
  std::vector<float> times, root_t, camera_t, camera_r;
  std::vector<std::vector<float>> rotations(n), translations(moving.size());
  times.reserve(frames);
  root_t.reserve(3 * frames);
  for (auto& r : rotations) r.reserve(4 * frames);
  MotionFrame motion;
  JointFrames joints;
  for (long long k = 0; k < frames; ++k) {
    const float t = static_cast<float>(static_cast<double>(k) / input.fps);
    if (!times.empty() && !(t > times.back())) {
      throw InputError(FileLoc{"--output"},
                       fmt::format("frame {} at {} fps is too late for glTF's 32-bit float "
                                   "times; export a shorter script or write BVH",
                                   k, input.fps));
    }
    times.push_back(t);
    if (turning) {
      input.joint_frames(k, joints);
      Append(root_t, joints.world_m[0]);
      for (int j = 0; j < n; ++j) {
        const int parent = sk.joints[j].parent;
        const Basis& r = joints.rotation[j];
        AppendQuaternion(rotations[j], QuaternionOf(parent < 0 ? r : joints.rotation[parent].Inverse(r)));
      }
      for (size_t i = 0; i < moving.size(); ++i) {
        const int j = moving[i], parent = sk.joints[j].parent;
        Append(translations[i],
               joints.rotation[parent].Inverse(joints.world_m[j] - joints.world_m[parent]));
      }
    } else {
      input.motion(k, motion);
      Append(root_t, motion.root_m);
      for (int j = 0; j < n; ++j) {
        const double half = motion.local_angle_rad[j] / 2;
        AppendQuaternion(rotations[j], {0, 0, std::sin(half), std::cos(half)});
      }
    }
    if (with_camera) {
      const CameraPose pose = input.camera(k);
      Append(camera_t, pose.position_m);
      AppendQuaternion(camera_r, pose.rotation_xyzw);
    }
  }

  tinygltf::Animation anim;
  anim.name = "dogwalk";
  if (frames > 0) {
    const int time_acc = arrays.Add(times, TINYGLTF_TYPE_SCALAR, 1, true);
    AddChannel(anim, time_acc, arrays.Add(root_t, TINYGLTF_TYPE_VEC3, 3, false), 0, "translation");
    for (int j = 0; j < n; ++j) {
      AddChannel(anim, time_acc, arrays.Add(rotations[j], TINYGLTF_TYPE_VEC4, 4, false), j,
                 "rotation");
    }
    for (size_t i = 0; i < moving.size(); ++i) {
      AddChannel(anim, time_acc, arrays.Add(translations[i], TINYGLTF_TYPE_VEC3, 3, false),
                 moving[i], "translation");
    }
    if (with_camera) {
      AddChannel(anim, time_acc, arrays.Add(camera_t, TINYGLTF_TYPE_VEC3, 3, false), n,
                 "translation");
      AddChannel(anim, time_acc, arrays.Add(camera_r, TINYGLTF_TYPE_VEC4, 4, false), n,
                 "rotation");
    }
  }

  // The skin: every joint, bound at rest (inverse bind = translation by
  // minus the joint's rest position, column-major).
  std::vector<float> ibm;
  for (int j = 0; j < n; ++j) {
    const float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0,
                         static_cast<float>(-rest_world[j].x), static_cast<float>(-rest_world[j].y),
                         static_cast<float>(-rest_world[j].z), 1};
    ibm.insert(ibm.end(), m, m + 16);
  }
  tinygltf::Skin skin;
  skin.name = "dogwalk_skeleton";
  skin.skeleton = 0;
  skin.inverseBindMatrices = arrays.Add(ibm, TINYGLTF_TYPE_MAT4, 16, false);
  for (int j = 0; j < n; ++j) skin.joints.push_back(j);
  model.skins.push_back(skin);

  tinygltf::Scene scene;
  scene.name = "dogwalk";
  scene.nodes.push_back(0);
  if (with_camera) {
    const CameraPose first = input.camera(0);
    tinygltf::Camera cam;
    cam.name = "dogwalk_camera";
    if (first.orthographic) {
      cam.type = "orthographic";
      cam.orthographic.xmag = first.xmag_m;
      cam.orthographic.ymag = first.ymag_m;
      cam.orthographic.znear = kCameraZNearM;
      cam.orthographic.zfar = kCameraZFarM;
    } else {
      cam.type = "perspective";
      cam.perspective.yfov = first.yfov_rad;
      cam.perspective.aspectRatio = first.aspect;
      cam.perspective.znear = kCameraZNearM;
      cam.perspective.zfar = kCameraZFarM;
    }
    model.cameras.push_back(cam);
    tinygltf::Node node;
    node.name = "dogwalk_camera";
    node.camera = 0;
    const std::array<double, 4>& q = first.rotation_xyzw;
    node.translation = {first.position_m.x, first.position_m.y, first.position_m.z};
    node.rotation = {q[0], q[1], q[2], q[3]};
    model.nodes.push_back(node);
    scene.nodes.push_back(n);
  }
  if (mesh != nullptr) AddBodyMesh(*mesh, arrays, model, scene);
  if (!anim.channels.empty()) model.animations.push_back(anim);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.buffers[0].name = "dogwalk";

  tinygltf::TinyGLTF writer;
  const bool binary = container == GltfContainer::kGlb;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary) || !out) {
    throw OutputError("could not write the glTF (disk full?)");
  }
  out.flush();
  if (!out) throw OutputError("could not write the glTF (disk full?)");
}

}  // namespace dogwalk
