// dogwalk export SCRIPT -o motion.bvh|.gltf|.glb: the posed skeleton of every
// frame as BVH motion capture (docs/motion.md, "BVH export") or as glTF 2.0
// with the renderer's camera (docs/interchange.md); --camera-file adds the
// camera as a CSV or a Blender script for BVH users.
#include <algorithm>
#include <cctype>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/cli_output.h"
#include "cli/commands.h"
#include "cli/exit_codes.h"
#include "dogwalk/app/animation.h"
#include "dogwalk/app/camera_track.h"
#include "dogwalk/app/render_settings.h"
#include "dogwalk/common/atomic_file.h"
#include "dogwalk/common/interrupt.h"
#include "dogwalk/common/text_file.h"
#include "dogwalk/motion/bvh_writer.h"
#include "dogwalk/motion/joint_frames.h"
#include "dogwalk/output/camera_export.h"
#include "dogwalk/output/gltf_writer.h"
#include "dogwalk/render/hull.h"
#include "dogwalk/script/script.h"

namespace dogwalk {
namespace {

enum class ExportFormat { kBvh, kGltf, kGlb };
enum class CameraFileFormat { kCsv, kBlenderPy };

struct ExportOptions {
  std::string script_path;
  OutputArgs output;
  std::optional<std::string> format;  // bvh, gltf, glb; default from the -o extension
  std::optional<std::string> size;
  std::optional<std::string> camera;  // follow, fixed, three-quarter, front
  std::string camera_file;
  bool no_mesh = false;  // glTF: the skeleton without the body mesh
};

std::string LowerExtension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

ExportFormat FormatOf(const ExportOptions& o) {
  const std::string name = o.format ? *o.format : LowerExtension(o.output.path);
  if (name == "gltf") return ExportFormat::kGltf;
  if (name == "glb") return ExportFormat::kGlb;
  return ExportFormat::kBvh;  // .bvh, '-', any other name: as before glTF existed
}

CameraFileFormat CameraFileFormatOf(const std::string& path) {
  const std::string ext = LowerExtension(path);
  if (ext == "csv") return CameraFileFormat::kCsv;
  if (ext == "py") return CameraFileFormat::kBlenderPy;
  throw InputError(FileLoc{"--camera-file"},
                   "'" + path + "' names no camera file format; expected a name ending in "
                   ".csv (a CSV of the camera per frame) or .py (a Blender script)");
}

int RunExport(const ExportOptions& o) {
  const Script script = ParseScript(ReadTextFile(o.script_path), o.script_path);
  // The camera is the one `render` would use with the same --size and --camera.
  RenderOverrides overrides;
  overrides.size = o.size;
  if (o.camera) overrides.camera = CameraOf(*o.camera);
  const RenderSettings settings = ResolveRenderSettings(script, overrides);
  const ExportFormat format = FormatOf(o);
  if (o.no_mesh && format == ExportFormat::kBvh) {
    throw InputError(FileLoc{"--no-mesh"},
                     "a BVH holds no mesh; --no-mesh applies to glTF (.gltf, .glb) only");
  }
  std::optional<CameraFileFormat> camera_format;
  if (!o.camera_file.empty()) camera_format = CameraFileFormatOf(o.camera_file);
  const Animation a = Animation::Load(script);
  const CameraTrack track(a, settings.camera, settings.width_px, settings.height_px);
  const auto camera_at = [&a, &track](long long k) {
    return PoseOfCamera(track.At(a.PlaceAt(k)), track.width_px(), track.height_px());
  };
  const auto motion = [&a](long long k, MotionFrame& frame) {
    ThrowIfInterrupted();  // SIGINT between frames: nothing is left behind
    a.Evaluate(a.FrameTimeS(k), frame);
  };
  // A turning script's joints turn in three dimensions (docs/interchange.md,
  // "Turning scripts"): the exports carry every joint's full rotation.
  const std::vector<int> main_child = MainChildren(a.skeleton());
  const auto joint_frames = [&a, &main_child](long long k, JointFrames& frames) {
    ThrowIfInterrupted();
    a.EvaluateJointFrames(a.FrameTimeS(k), main_child, frames);
  };

  const InterruptScope interruptible;
  const OutputRules rules = RulesFor(o.output, a);
  // Both paths are checked before either is written.
  if (camera_format) {
    if (o.camera_file == o.output.path) {
      throw InputError(FileLoc{"--camera-file"}, "'" + o.camera_file +
                                                     "' is also the --output file; give "
                                                     "the camera file another name");
    }
    CheckOutputPath(o.output.path, rules);
    CheckOutputPath(o.camera_file, rules);
  }
  AtomicTextFile file(o.output.path, rules);
  if (format == ExportFormat::kBvh) {
    if (a.Turns()) {
      WriteTurningBvh(a.skeleton(), a.FrameCount(), 1.0 / a.script().fps.value, joint_frames,
                      file.stream());
    } else {
      WriteBvh(a.skeleton(), a.FrameCount(), 1.0 / a.script().fps.value, motion, file.stream());
    }
  } else {
    GltfExportInput in;
    in.skeleton = &a.skeleton();
    in.frame_count = a.FrameCount();
    in.fps = a.Fps();
    in.motion = motion;
    if (a.Turns()) in.joint_frames = joint_frames;
    const HullMesh mesh = o.no_mesh ? HullMesh{}
                                    : BuildHullMesh(BuildHullLayout(a.skeleton(), a.hull()),
                                                    a.skeleton());
    in.mesh = &mesh;
    in.camera = [&camera_at](long long k) {
      ThrowIfInterrupted();
      return camera_at(k);
    };
    WriteGltf(in, format == ExportFormat::kGlb ? GltfContainer::kGlb : GltfContainer::kGltf,
              file.stream());
  }
  if (camera_format) {
    AtomicTextFile cam(o.camera_file, rules);
    CameraFileInfo info{a.FrameCount(), a.Fps(), settings.width_px, settings.height_px,
                        [&camera_at](long long k) {
                          ThrowIfInterrupted();
                          return camera_at(k);
                        }};
    if (*camera_format == CameraFileFormat::kCsv) {
      WriteCameraCsv(info, cam.stream());
    } else {
      WriteCameraBlenderScript(info, cam.stream());
    }
    cam.Commit();
  }
  file.Commit();
  return kExitOk;
}

}  // namespace

void AddExportCommand(CLI::App& app, CommandRunner& run) {
  CLI::App* cmd = app.add_subcommand(
      "export", "Write the dog's motion as BVH or glTF (joints named as in trace), and its camera");
  auto o = std::make_shared<ExportOptions>();
  cmd->add_option("SCRIPT", o->script_path, "Speed script (format: docs/script-format.md)")
      ->required();
  AddOutputOptions(cmd, o->output, "BVH, glTF (.gltf) or binary glTF (.glb) file to write");
  cmd->add_option("--format", o->format,
                  "bvh, gltf or glb; default from the --output extension (.gltf, .glb), else bvh")
      ->check(CLI::IsMember({"bvh", "gltf", "glb"}));
  AddCameraOption(cmd, o->camera,
                  "The exported camera: follow (default), fixed, three-quarter or front, as in "
                  "render (script: camera)");
  cmd->add_flag("--no-mesh", o->no_mesh,
                "glTF: write the skeleton, animation and camera without the body mesh (for "
                "retargeting the motion onto another character)");
  cmd->add_option("--size", o->size,
                  "Image size WIDTHxHEIGHT the exported camera frames (script: size; default "
                  "1280x720)");
  cmd->add_option("--camera-file", o->camera_file,
                  "Also write the camera per frame: FILE.csv (docs/interchange.md) or FILE.py "
                  "(a Blender script that adds it); refused if it exists, unless --overwrite");
  cmd->footer(
      "BVH HIERARCHY: pelvis (root) with the legs LH/RH, tail, spine, withers, legs LF/RF,\n"
      "neck, head, muzzle; joints named as the trace's columns (X_j0..X_j3 per leg, j3 =\n"
      "paw), plus helper joints NAME_to_CHILD where a joint branches (docs/motion.md).\n"
      "Channels: root Xposition Yposition Zposition Zrotation Xrotation Yrotation, others\n"
      "Zrotation Xrotation Yrotation; metres and degrees; x forward, y up, z to the dog's left.\n"
      "A turning script's joints turn in 3D, and the joints hung from helpers also carry\n"
      "Xposition Yposition Zposition (docs/interchange.md, \"Turning scripts\").\n"
      "glTF: one node per joint (same names), a skin, one animation sampled at every frame,\n"
      "the render camera 'dogwalk_camera' and the body hull 'dogwalk_body', a mesh skinned\n"
      "to the joints (--no-mesh leaves it out) (docs/interchange.md).\n"
      "Files are written whole or not at all.\n"
      "\n"
      "Examples:\n"
      "  dogwalk export scenes/demo.txt -o out/demo.bvh --camera-file out/demo-camera.py\n"
      "  dogwalk export scenes/demo.txt -o out/demo.glb --camera three-quarter");
  cmd->callback([&run, o] { run = [o] { return RunExport(*o); }; });
}

}  // namespace dogwalk
