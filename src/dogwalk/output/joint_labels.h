// Joint labels (`dogwalk render --labels`): each joint's name, from the
// skeleton, drawn beside the joint in the HUD's font, for anatomy figures.
// A label goes in the first free spot around its joint - nearest first,
// tried from the right, below and above in turn - that stays in the image
// and overlaps no other label, no joint and no bone; a label set off from its
// joint gets a thin leader line to it. Every joint is labelled: when no spot is free the nearest one
// is taken anyway.
#pragma once

#include <algorithm>
#include <span>
#include <string>
#include <vector>

#include "dogwalk/common/vec3.h"
#include "dogwalk/render/camera.h"
#include "dogwalk/render/image.h"
#include "dogwalk/skeleton/skeleton.h"

namespace dogwalk {

struct JointLabel {
  int joint = 0;          // index in the skeleton
  std::string text;       // the joint's name
  Vec2 anchor_px;         // where the joint lands (Camera::ToPixel)
  int x_px = 0, y_px = 0; // DrawText's pen start (baseline)
  // The text's pixels: columns [box_x0, box_x1), rows [box_y0, box_y1).
  int box_x0 = 0, box_x1 = 0, box_y0 = 0, box_y1 = 0;
  bool leader = false;    // drawn with a line from the anchor to the box
};

// The labels' text size for an image height: 12 px at 720, at least 9.
inline int JointLabelSizePx(int height_px) { return std::max(9, height_px / 60); }

// Labels in skeleton order; joints behind a perspective camera get none.
// Throws OutputError if the font cannot be loaded.
std::vector<JointLabel> PlaceJointLabels(const Skeleton& skeleton,
                                         std::span<const Vec3> world_m, const Camera& camera,
                                         int width_px, int height_px, int size_px);

// Draws labels (text and leaders) over image. line_px: the leaders' width.
void DrawJointLabels(Image& image, std::span<const JointLabel> labels, int size_px, Rgba color,
                     double line_px);

}  // namespace dogwalk
