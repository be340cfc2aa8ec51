// The body hull: cross-section rings lofted along the skeleton's spine, neck,
// head, legs and tail (sizes from the dog file's [hull], dog/raw_dog.h), posed
// each frame from the joints' world positions, so it bends with them and never
// tears at a joint (neighbouring bones share the ring there). Drawn as a
// wireframe with hidden lines: the hull's triangles are filled into a depth
// buffer in the same software renderer, and its rings, four long lines and
// silhouette edges are drawn against it (raster.h's DepthTest), so lines
// behind the body are hidden (or dimmed) from every camera. docs/render.md.
//
// raw HullParams -> built HullLayout (once per render) -> HullFrame (one per
// render thread, reused: it allocates only while its buffers grow).
#pragma once

#include <span>
#include <vector>

#include "dogwalk/common/uninitialized.h"
#include "dogwalk/common/vec3.h"
#include "dogwalk/dog/raw_dog.h"
#include "dogwalk/render/camera.h"
#include "dogwalk/render/image.h"
#include "dogwalk/render/raster.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

// One cross-section of a tube: where it sits along the tube's joint chain and
// its size. The ring lies across the chain's tangent there; "up" is across the
// tangent and the body's lateral axis (hip to hip).
struct HullStation {
  int segment = 0;      // between chain[segment] and chain[segment + 1]
  double along = 0;     // 0..1 along that segment
  double extend_m = 0;  // then this far along the tangent (the rump, breast, occiput)
  HullSection section;  // half width, half height, top above the chain line
};

struct HullTube {
  std::vector<int> chain;             // joint indices, at least 2
  std::vector<HullStation> stations;  // tail to head / body to paw, at least 2
  BodySide side = BodySide::kCenter;  // legs: the side they are drawn in
};

struct HullLayout {
  std::vector<HullTube> tubes;
  int ring_segments = 16;
  int left_hip = -1, right_hip = -1;  // the lateral axis; +z without them
  int head = -1, muzzle = -1;         // the ears sit on the skull there
  int ear_l = -1, ear_r = -1;         // the ears' tips (-1: no ears)
  HullSection skull;
  bool empty() const { return tubes.empty(); }
};

// The hull of a skeleton with dog_skeleton.h's joint names. A part whose
// joints the skeleton lacks is left out (a stick figure gets no hull).
HullLayout BuildHullLayout(const Skeleton& skeleton, const HullParams& params);

// Colours and widths of the hull's lines.
struct HullLineStyle {
  Rgba center, near_side, far_side;  // trunk, neck, head, tail; legs by side
  BodySide near = BodySide::kLeft;
  double outline_px = 3;             // silhouette edges
  double detail_px = 1.5;            // rings, long lines, ears
  float hidden_opacity = 0;          // lines behind the surface: 0 hidden, else dimmed
};

// One frame of the hull.
class HullFrame {
 public:
  // Poses the layout on world_m (one point per joint), projects it through
  // camera and fills the depth of its surface over the part of a
  // width_px x height_px image it covers (plus margin_px).
  void Build(const HullLayout& layout, std::span<const Vec3> world_m, const Camera& camera,
             int width_px, int height_px, double margin_px);
  // The surface's depth test for anything drawn after Build (the ground, the lines).
  const DepthTest& depth_test() const { return test_; }
  // Draws the hull's silhouette, rings, long lines and ears into image,
  // hidden where the surface covers them.
  void DrawLines(const HullLayout& layout, const HullLineStyle& style, Image& image) const;

  // Vertices of the last Build (tests): world positions, pixels, depths.
  std::span<const Vec3> world() const { return world_; }

 private:
  struct TubeRange {
    int first_vertex = 0;  // stations * ring_segments ring vertices, then 2 cap tips
    int stations = 0;
  };
  std::vector<TubeRange> ranges_;
  std::vector<Vec3> world_;
  std::vector<Vec2> px_;
  std::vector<float> depth_;
  std::vector<unsigned char> front_;  // per face: 1 when it faces the camera
  std::vector<int> first_face_;       // per tube
  std::vector<Vec3> ear_;             // 3 points per ear: front base, tip, back base
  std::vector<Vec2> ear_px_;
  std::vector<float> ear_depth_;
  UninitializedVector<float> zbuf_, slope_;  // the frame's window: assigned each Build
  DepthTest test_;
  bool in_front_ = true;              // every vertex in front of the camera
  bool orthographic_ = true;
};

// The hull as a mesh for export (glTF, docs/interchange.md): the vertices
// HullFrame::Build poses, in the skeleton's rest pose (every offset summed, no
// rotation: the bind pose of the glTF skin), with outward triangles and skin
// weights. Ears are lines only and are not part of it.
struct HullMesh {
  std::vector<Vec3> positions_m;                   // HullFrame::world()'s order
  std::vector<Vec3> normals;                       // unit, outward (area-weighted)
  std::vector<std::array<int, 3>> triangles;       // counter-clockwise seen from outside
  // Per vertex up to 4 joints (skeleton indices) and weights summing to 1,
  // heaviest first; unused slots joint 0, weight 0.
  std::vector<std::array<int, 4>> joints;
  std::vector<std::array<double, 4>> weights;
  bool empty() const { return positions_m.empty(); }
};

// A ring turns with its tube's tangent, which Build blends at each chain joint
// from the bones either side, so a ring at a joint is weighted on the joints
// that carry those bones, in the same proportions (bone lengths); a ring
// between joints moves with its bone; a cap tip is weighted as its ring.
// Linear blend skinning then follows Build exactly except where a ring's
// tangent leans between bones (tests/render/hull_mesh_test.cpp measures it).
// An empty layout gives an empty mesh. The chain's bones must be parent to
// child (BuildHullLayout's are).
HullMesh BuildHullMesh(const HullLayout& layout, const Skeleton& skeleton);

}  // namespace dogwalk
