#include "dogwalk/output/joint_labels.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "dogwalk/common/check.h"
#include "dogwalk/output/text.h"
#include "dogwalk/render/raster.h"

namespace dogwalk {
namespace {

struct Box {
  double x0, x1, y0, y1;
  bool Overlaps(const Box& o, double pad) const {
    return x0 < o.x1 + pad && o.x0 < x1 + pad && y0 < o.y1 + pad && o.y0 < y1 + pad;
  }
  bool Contains(Vec2 p, double pad) const {
    return p.x > x0 - pad && p.x < x1 + pad && p.y > y0 - pad && p.y < y1 + pad;
  }
  // Whether segment a-b passes through the box grown by pad (Liang-Barsky clipping).
  bool Crosses(Vec2 a, Vec2 b, double pad) const {
    double t0 = 0, t1 = 1;
    const double d[2] = {b.x - a.x, b.y - a.y};
    const double lo[2] = {x0 - pad - a.x, y0 - pad - a.y}, hi[2] = {x1 + pad - a.x, y1 + pad - a.y};
    for (int k = 0; k < 2; ++k) {
      if (d[k] == 0) {
        if (lo[k] > 0 || hi[k] < 0) return false;
        continue;
      }
      double ta = lo[k] / d[k], tb = hi[k] / d[k];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
      if (t0 > t1) return false;
    }
    return true;
  }
  // The point of the box nearest p.
  Vec2 Nearest(Vec2 p) const { return {std::clamp(p.x, x0, x1), std::clamp(p.y, y0, y1)}; }
};

// The box of a w x h label set at distance r from the anchor in direction
// angle: the box's nearest point to the anchor lies on that ray (a box to the
// right starts r to the right, one above ends r above, ...).
Box BoxAround(Vec2 anchor, double w, double h, double r, double angle_rad) {
  const double dx = std::cos(angle_rad), dy = -std::sin(angle_rad);  // y down
  const Vec2 p{anchor.x + r * dx, anchor.y + r * dy};
  // Where along the box's edges p sits: left edge for dx > 0, right for dx < 0,
  // centred when the ray is vertical; likewise in y.
  const double fx = dx > 0.3 ? 0 : dx < -0.3 ? 1 : 0.5 - dx / 0.6;
  const double fy = dy > 0.3 ? 0 : dy < -0.3 ? 1 : 0.5 - dy / 0.6;
  const double x0 = p.x - fx * w, y0 = p.y - fy * h;
  return {x0, x0 + w, y0, y0 + h};
}

}  // namespace

std::vector<JointLabel> PlaceJointLabels(const Skeleton& skeleton,
                                         std::span<const Vec3> world_m, const Camera& camera,
                                         int width_px, int height_px, int size_px) {
  DOGWALK_CHECK_EQ(skeleton.joints.size(), world_m.size());
  std::vector<Vec2> anchors(world_m.size());
  std::vector<bool> visible(world_m.size());
  for (size_t i = 0; i < world_m.size(); ++i) {
    visible[i] = camera.orthographic() || camera.DepthM(world_m[i]) > 0.05;
    anchors[i] = visible[i] ? camera.ToPixel(world_m[i]) : Vec2{};
  }
  const double gap = std::max(2.0, size_px * 0.35);  // anchor to a label beside it
  const double pad = std::max(1.0, size_px * 0.12);  // between labels
  const double step = size_px * 0.9;                 // each ring of spots this much farther
  constexpr int kRings = 14, kDirections = 16;
  std::vector<Box> placed;
  std::vector<JointLabel> labels;
  for (size_t i = 0; i < world_m.size(); ++i) {
    if (!visible[i]) continue;
    JointLabel label;
    label.joint = static_cast<int>(i);
    label.text = skeleton.joints[i].name;
    label.anchor_px = anchors[i];
    const TextBox text = MeasureText(label.text, size_px);
    const double w = text.width(), h = text.height();
    std::optional<Box> chosen;
    const Box fallback = BoxAround(anchors[i], w, h, gap, 0);
    for (int ring = 0; ring < kRings && !chosen; ++ring) {
      const double r = gap + ring * step;
      for (int d = 0; d < kDirections && !chosen; ++d) {
        // Right, then alternately below and above it, ending at the left.
        const int k = (d + 1) / 2;
        const double angle = (d % 2 == 1 ? -1 : 1) * k * 2 * std::numbers::pi / kDirections;
        const Box b = BoxAround(anchors[i], w, h, r, angle);
        if (b.x0 < 0 || b.y0 < 0 || b.x1 > width_px || b.y1 > height_px) continue;
        bool free = true;
        for (const Box& o : placed) free = free && !b.Overlaps(o, pad);
        for (size_t j = 0; j < anchors.size() && free; ++j) {
          free = !visible[j] || !b.Contains(anchors[j], pad);
          const int parent = skeleton.joints[j].parent;
          if (free && visible[j] && parent >= 0 && visible[parent]) {
            free = !b.Crosses(anchors[parent], anchors[j], pad);
          }
        }
        if (free) chosen = b;
      }
    }
    const Box b = chosen.value_or(fallback);
    placed.push_back(b);
    label.box_x0 = static_cast<int>(std::lround(b.x0));
    label.box_y0 = static_cast<int>(std::lround(b.y0));
    label.box_x1 = label.box_x0 + text.width();
    label.box_y1 = label.box_y0 + text.height();
    label.x_px = label.box_x0 - text.x0;
    label.y_px = label.box_y0 - text.y0;
    // From the box as drawn (whole pixels), which DrawJointLabels also uses.
    const Box drawn{static_cast<double>(label.box_x0), static_cast<double>(label.box_x1),
                    static_cast<double>(label.box_y0), static_cast<double>(label.box_y1)};
    const Vec2 near = drawn.Nearest(anchors[i]);
    label.leader = std::hypot(near.x - anchors[i].x, near.y - anchors[i].y) > gap * 1.5;
    labels.push_back(std::move(label));
  }
  return labels;
}

void DrawJointLabels(Image& image, std::span<const JointLabel> labels, int size_px, Rgba color,
                     double line_px) {
  Rgba leader = color;
  leader.a *= 0.6f;
  for (const JointLabel& l : labels) {
    if (!l.leader) continue;
    const Box b{static_cast<double>(l.box_x0), static_cast<double>(l.box_x1),
                static_cast<double>(l.box_y0), static_cast<double>(l.box_y1)};
    DrawLine(image, l.anchor_px, b.Nearest(l.anchor_px), line_px, leader, kNoDepth, kNoDepth);
  }
  for (const JointLabel& l : labels) DrawText(image, l.x_px, l.y_px, l.text, size_px, color);
}

}  // namespace dogwalk
