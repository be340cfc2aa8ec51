// Draws one frame of the dog: background, a ground line (side views) or grid
// (perspective) fixed in the world so it scrolls past a following camera, a soft
// shadow under the body, then the dog in its style: the body hull as a
// wireframe with hidden lines (render/hull.h), and/or the skeleton - far side,
// centre, near side - as lines (bones) and dots (joints). The far side is mixed
// halfway to the background so a side view reads at a glance. Over a transparent
// background (alpha 0) the image is premultiplied RGBA: the shadow and a
// perspective grid are semi-transparent layers, and the far side mixes towards
// the default background colour (docs/render.md, "Background and alpha").
#pragma once

#include <span>
#include <vector>

#include "dogwalk/common/vocabulary.h"
#include "dogwalk/dog/raw_dog.h"
#include "dogwalk/render/camera.h"
#include "dogwalk/render/hull.h"
#include "dogwalk/render/image.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

struct FrameStyle {
  DrawStyle draw = DrawStyle::kHull;
  float hidden_opacity = 0;       // hull style: lines behind the body, 0 hidden (else dimmed)
  double line_width_px = 3;       // bones; the hull's outline (its rings: half)
  double joint_radius_px = 2.7;   // joint dots
  Rgba background{0.83f, 0.81f, 0.76f, 1};  // {0, 0, 0, 0}: transparent
  Rgba ground{0.30f, 0.29f, 0.27f, 1};
  Rgba center{0.035f, 0.025f, 0.02f, 1};  // spine, head, tail
  Rgba near_side{0.20f, 0.06f, 0.015f, 1};
  float far_mix = 0.5f;           // far side: this far from its colour towards the background
  float shadow_opacity = 0.35f;
  // Spacing of ground marks (a longer one every metre; the grid's cell in
  // perspective). Under half the distance a fast dog covers per frame the
  // marks would seem to crawl backwards, so not finer than 0.5 m.
  double ground_tick_m = 0.5;
};

// The opacity of hidden lines drawn dimmed (`render --hidden-lines dim`).
inline constexpr float kDimmedHiddenOpacity = 0.2f;

// The style for an image height: lines 3 px at 720 px, never under 1.25 px.
FrameStyle DefaultStyle(int height_px);

// Paints frames of one skeleton and hull; one per render thread (it keeps the
// hull's buffers between frames).
class FramePainter {
 public:
  FramePainter(const Skeleton& skeleton, const HullParams& hull);
  // Draws the dog posed by world_m (one point per joint) into image, which
  // must already have its size; clears it first.
  void Paint(std::span<const Vec3> world_m, const Camera& camera, const FrameStyle& style,
             Image& image);
  // A turning dog's ground track (world points on y = 0), drawn on the ground
  // of perspective views; empty (the default): none.
  void SetGroundTrack(std::vector<Vec3> track_m) { track_m_ = std::move(track_m); }

 private:
  const Skeleton* skeleton_;
  HullLayout layout_;
  HullFrame hull_;
  std::vector<Vec3> track_m_;
};

}  // namespace dogwalk
