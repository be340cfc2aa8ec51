# Run by tests/blender/blender_roundtrip_test.cpp inside headless Blender:
#   blender -b --factory-startup --python-exit-code 1 --python roundtrip.py -- \
#       DOG.glb DOG.bvh CAMERA.py TRACE.csv EXPECTED.json TURN.glb TURN.bvh TURN.csv
# Imports the glTF and the BVH as a user would (docs/interchange.md), and
# checks joint positions against the trace, the fps and frame count, and that
# the imported glTF camera and the camera script put joints on the
# renderer's pixels (the glTF's perspective camera, the script's orthographic
# one); then a turning script's glTF and BVH (full joint rotations, side
# branches that move) against its trace. Prints one line of figures; any
# failure raises.
import builtins
import csv
import json
import sys

import bpy
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

(glb, bvh, camera_py, trace_csv, expected_json, turn_glb, turn_bvh,
 turn_csv) = sys.argv[sys.argv.index('--') + 1:]
expected = json.load(open(expected_json))
fps, frames = expected['fps'], expected['frames']
width, height = expected['width'], expected['height']
with open(trace_csv, newline='') as f:
    trace = list(csv.DictReader(f))
with open(turn_csv, newline='') as f:
    turn_trace = list(csv.DictReader(f))
assert len(trace) == frames, (len(trace), frames)
check_frames = expected['check_frames']


def blender_point(row, name):
    # dogwalk / glTF / BVH y-up (x, y, z) -> Blender z-up (x, -z, y)
    x, y, z = (float(row[name + '_' + c]) for c in 'xyz')
    return Vector((x, -z, y))


def armature():
    arms = [o for o in bpy.context.scene.objects if o.type == 'ARMATURE']
    assert len(arms) == 1, [o.name for o in bpy.context.scene.objects]
    return arms[0]


def worst_paw_gap(body, rows, frames, offset):
    """The farthest any trace paw is from the skinned body mesh at these frames."""
    gap = 0.0
    for k in frames:
        scene.frame_set(k + offset)
        posed = body.evaluated_get(bpy.context.evaluated_depsgraph_get()).to_mesh()
        points = [body.matrix_world @ v.co for v in posed.vertices]
        for leg in ('LF', 'RF', 'LH', 'RH'):
            paw = blender_point(rows[k], leg + '_j3')
            gap = max(gap, min((p - paw).length for p in points))
    return gap


def worst_joint_error(arm, frame_offset, rows=None, frames_to_check=None):
    rows = trace if rows is None else rows
    worst = 0.0
    names = [b.name for b in arm.pose.bones]
    for k in check_frames if frames_to_check is None else frames_to_check:
        bpy.context.scene.frame_set(k + frame_offset)
        for name in expected['joints']:
            assert name in names, (name, names)
            got = arm.matrix_world @ arm.pose.bones[name].head
            worst = max(worst, (got - blender_point(rows[k], name)).length)
    return worst


def import_bvh(path):
    # Blender 3.4 on Python 3.11 (docs/interchange.md): its importer opens
    # files with mode 'rU', which Python 3.11 refuses.
    real_open = builtins.open
    builtins.open = lambda file, mode='r', *a, **k: real_open(file, mode.replace('U', ''), *a, **k)
    try:
        bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True)
    finally:
        builtins.open = real_open


def worst_pixel_error(cam, pixels):
    scene = bpy.context.scene
    worst = 0.0
    for k, name, px, py in pixels:
        scene.frame_set(k + offset_for_camera)
        uv = world_to_camera_view(scene, cam, blender_point(trace[k], name))
        got = (uv.x * width, (1 - uv.y) * height)
        worst = max(worst, abs(got[0] - px), abs(got[1] - py))
    return worst


scene = bpy.context.scene
# glTF: the importer turns times into frames at the scene's fps, so set it first.
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = round(fps), round(fps) / fps
scene.render.resolution_x, scene.render.resolution_y = width, height
scene.render.resolution_percentage = 100
# Blender 3.4's mesh import uses np.bool, which Debian 12's numpy 1.24 removed.
import numpy
if not hasattr(numpy, 'bool'):
    numpy.bool = bool
bpy.ops.import_scene.gltf(filepath=glb)
arm = armature()
# The body: one mesh, deformed by the armature through vertex groups named as
# the joints, every vertex in a group; skinned, its paws stay at the paws.
body = bpy.data.objects['dogwalk_body']
assert body.type == 'MESH' and body.find_armature() == arm, (body.type, body.find_armature())
assert len(body.data.vertices) == expected['mesh_vertices'], len(body.data.vertices)
assert {g.name for g in body.vertex_groups} <= set(expected['joints'])
assert all(any(g.weight > 0 for g in v.groups) for v in body.data.vertices)
action = arm.animation_data.action
first, last = action.frame_range
gltf_offset = round(first)
assert round(last) - round(first) == frames - 1, (first, last, frames)
gltf_error = worst_joint_error(arm, gltf_offset)
paw_gap = worst_paw_gap(body, trace, check_frames, gltf_offset)
cam = bpy.data.objects['dogwalk_camera']
offset_for_camera = gltf_offset
assert cam.data.type == 'PERSP', cam.data.type
gltf_px = worst_pixel_error(cam, expected['gltf_pixels'])

# BVH, with the workaround for Blender 3.4 on Python 3.11.
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
import_bvh(bvh)
assert abs(scene.render.fps / scene.render.fps_base - fps) < 1e-6, (scene.render.fps, fps)
arm = armature()
# BVH frame 0 lands on Blender frame 1. (update_scene_duration only lengthens
# the scene: a short BVH leaves its 250 frames.)
bvh_range = tuple(round(f) for f in arm.animation_data.action.frame_range)
assert bvh_range == (1, frames), (bvh_range, frames)
assert scene.frame_end >= frames, scene.frame_end
bvh_error = worst_joint_error(arm, 1)  # BVH frame 0 is Blender frame 1
# No stub bones: Blender points a bone at the average of its children's
# heads, so each branching joint's bone must end where its children start
# (all at one point), a real bone length away.
for name in expected['branching']:
    bone = arm.data.bones[name]
    assert len(bone.children) >= 2, (name, [c.name for c in bone.children])
    for child in bone.children:
        assert (child.head_local - bone.tail_local).length < 1e-5, (name, child.name)
    assert bone.length > 0.01, (name, bone.length)
# The camera script for BVH users (FRAME_OFFSET 1, as the BVH import), orthographic.
exec(compile(open(camera_py).read(), camera_py, 'exec'), {'__name__': 'dogwalk_camera'})
assert (scene.render.resolution_x, scene.render.resolution_y) == (width, height)
offset_for_camera = 1
cam = bpy.data.objects['dogwalk_camera']
assert cam.data.type == 'ORTHO', cam.data.type
script_px = worst_pixel_error(cam, expected['script_pixels'])

# A turning script: the glTF and the BVH carry every joint's full rotation
# and the side branches' moves; both must land on its trace.
turn_frames = expected['turn_check_frames']
bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps, scene.render.fps_base = round(fps), round(fps) / fps
bpy.ops.import_scene.gltf(filepath=turn_glb)
arm = armature()
turn_gltf_offset = round(arm.animation_data.action.frame_range[0])
turn_gltf_error = worst_joint_error(arm, turn_gltf_offset, turn_trace, turn_frames)
body = bpy.data.objects['dogwalk_body']
turn_paw_gap = worst_paw_gap(body, turn_trace, turn_frames, turn_gltf_offset)
bpy.ops.wm.read_factory_settings(use_empty=True)
import_bvh(turn_bvh)
turn_bvh_error = worst_joint_error(armature(), 1, turn_trace, turn_frames)

print('ROUNDTRIP gltf_m=%.3g gltf_px=%.3g bvh_m=%.3g camera_script_px=%.3g gltf_first_frame=%d '
      'mesh_paw_gap_m=%.3g turn_gltf_m=%.3g turn_bvh_m=%.3g turn_mesh_paw_gap_m=%.3g'
      % (gltf_error, gltf_px, bvh_error, script_px, gltf_offset, paw_gap, turn_gltf_error,
         turn_bvh_error, turn_paw_gap))
assert turn_gltf_error < 1e-4, turn_gltf_error
assert turn_bvh_error < 1e-4, turn_bvh_error
assert turn_paw_gap < 0.03, turn_paw_gap
assert paw_gap < 0.03, paw_gap  # a paw's cap is a paw radius (15 mm) from its joint
assert gltf_error < 1e-4, gltf_error
assert bvh_error < 1e-4, bvh_error
assert gltf_px < 0.05, gltf_px
assert script_px < 0.05, script_px
