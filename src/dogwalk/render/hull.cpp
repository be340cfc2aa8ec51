#include "dogwalk/render/hull.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

namespace dogwalk {
namespace {

constexpr double kNearM = 0.05;  // as the skeleton's lines: nothing nearer is drawn

Vec3 Normalized(Vec3 v, Vec3 fallback) {
  const double n = Length(v);
  return n > 1e-12 ? v * (1 / n) : fallback;
}

HullSection Round(double radius_m) { return {radius_m, radius_m, radius_m}; }

double Lerp(double a, double b, double t) { return a + (b - a) * t; }

}  // namespace

HullLayout BuildHullLayout(const Skeleton& skeleton, const HullParams& p) {
  HullLayout layout;
  layout.ring_segments = p.ring_segments;
  auto chain = [&](std::initializer_list<std::string> names, std::vector<int>& out) {
    for (const std::string& n : names) {
      const int i = skeleton.Find(n);
      if (i < 0) return false;
      out.push_back(i);
    }
    return true;
  };
  auto bone_m = [&](int child) { return Length(skeleton.joints[child].offset_m); };

  HullTube trunk;
  if (chain({"pelvis", "lumbar", "spine", "thorax", "withers"}, trunk.chain)) {
    trunk.stations = {{0, 0, -p.rump_behind_m, p.rump}, {0, 0, 0, p.croup},
                      {0, 1, 0, p.loin},                {1, 1, 0, p.ribs},
                      {2, 1, 0, p.chest},               {3, 1, 0, p.withers},
                      {3, 1, p.breast_ahead_m, p.breast}};
    layout.tubes.push_back(std::move(trunk));
  }
  // The neck rises from in front of and below the withers (the top of the
  // trunk) to the poll, its top line along the neck's joints.
  HullTube neck;
  if (chain({"withers", "neck", "neck_mid", "head"}, neck.chain)) {
    const double r0 = p.neck_radius_m[0], r1 = p.neck_radius_m[1], rm = (r0 + r1) / 2;
    neck.stations = {{0, 0, 0, {r0, 1.15 * r0, -0.2 * r0}},
                     {1, 1, 0, {rm, 1.1 * rm, 0.2 * rm}},
                     {2, 1, 0, {r1, r1, 0.7 * r1}}};
    layout.tubes.push_back(std::move(neck));
  }
  HullTube head;
  if (chain({"head", "muzzle"}, head.chain)) {
    head.stations = {{0, 0, -p.occiput_behind_m, p.occiput},
                     {0, 0, 0, p.skull},
                     {0, p.stop_along, 0, p.stop},
                     {0, 1, 0, p.nose}};
    layout.head = head.chain[0];
    layout.muzzle = head.chain[1];
    layout.tubes.push_back(std::move(head));
    layout.skull = p.skull;
    layout.ear_l = skeleton.Find("ear_l");
    layout.ear_r = skeleton.Find("ear_r");
  }
  for (const char* leg : {"LF", "RF", "LH", "RH"}) {
    HullTube t;
    const std::string n(leg);
    if (!chain({n + "_j0", n + "_j1", n + "_j2", n + "_j3"}, t.chain)) continue;
    const auto& r = leg[1] == 'F' ? p.fore_leg_radius_m : p.hind_leg_radius_m;
    // The paw's section a radius above the paw's end, so its cap meets the ground.
    const double lower_m = bone_m(t.chain[3]);
    const double paw_along = lower_m > 0 ? std::clamp(1 - r[3] / lower_m, 0.5, 1.0) : 1.0;
    // The shoulder / hip joint lies inside the trunk: the leg is slimmer
    // there and thickest a third of the way down the upper bone (the muscle).
    t.stations = {{0, 0, 0, Round(0.6 * r[0])},
                  {0, 0.35, 0, Round(r[0])},
                  {1, 0, 0, Round(r[1])},
                  {2, 0, 0, Round(r[2])},
                  {2, paw_along, 0, Round(r[3])}};
    t.side = skeleton.joints[t.chain[0]].side;
    layout.tubes.push_back(std::move(t));
  }
  HullTube tail;
  if (chain({"tail_base", "tail_1", "tail_2", "tail_3", "tail_4", "tail_tip"}, tail.chain)) {
    const int segments = static_cast<int>(tail.chain.size()) - 1;
    for (int k = 0; k <= segments; ++k) {
      const double r = Lerp(p.tail_radius_m[0], p.tail_radius_m[1],
                            static_cast<double>(k) / segments);
      tail.stations.push_back({std::min(k, segments - 1), k < segments ? 0.0 : 1.0, 0, Round(r)});
    }
    layout.tubes.push_back(std::move(tail));
  }
  layout.left_hip = skeleton.Find("LH_j0");
  layout.right_hip = skeleton.Find("RH_j0");
  return layout;
}

void HullFrame::Build(const HullLayout& layout, std::span<const Vec3> world_m,
                      const Camera& camera, int width_px, int height_px, double margin_px) {
  const int n = layout.ring_segments;
  world_.clear();
  ranges_.clear();
  first_face_.clear();
  ear_.clear();
  // The body's lateral axis, from the right hip to the left.
  Vec3 lateral{0, 0, 1};
  if (layout.left_hip >= 0 && layout.right_hip >= 0) {
    lateral = Normalized(world_m[layout.left_hip] - world_m[layout.right_hip], lateral);
  }
  auto frame_at = [&](Vec3 tangent, Vec3* side, Vec3* up) {
    *side = Normalized(lateral - tangent * Dot(lateral, tangent), Cross(tangent, {0, 1, 0}));
    *up = Cross(*side, tangent);
  };

  int faces = 0;
  std::vector<Vec3> tangents;  // per chain joint; small, reused through capacity
  for (const HullTube& tube : layout.tubes) {
    const size_t m = tube.chain.size();
    tangents.resize(m);
    for (size_t j = 0; j < m; ++j) {
      const Vec3 a = world_m[tube.chain[j > 0 ? j - 1 : 0]];
      const Vec3 b = world_m[tube.chain[j + 1 < m ? j + 1 : m - 1]];
      tangents[j] = Normalized(b - a, {1, 0, 0});
    }
    TubeRange range{static_cast<int>(world_.size()), static_cast<int>(tube.stations.size())};
    Vec3 first_center, last_center, first_t, last_t;
    double first_cap = 0, last_cap = 0;
    for (size_t s = 0; s < tube.stations.size(); ++s) {
      const HullStation& st = tube.stations[s];
      const Vec3 pa = world_m[tube.chain[st.segment]], pb = world_m[tube.chain[st.segment + 1]];
      const Vec3 t = Normalized(tangents[st.segment] * (1 - st.along) +
                                    tangents[st.segment + 1] * st.along,
                                tangents[st.segment]);
      Vec3 side, up;
      frame_at(t, &side, &up);
      const HullSection& sec = st.section;
      const Vec3 center = pa + (pb - pa) * st.along + t * st.extend_m +
                          up * (sec.top_m - sec.half_height_m);
      for (int k = 0; k < n; ++k) {
        // k = 0 at the top, then round by the right side, the bottom and the left.
        const double phi = std::numbers::pi / 2 + 2 * std::numbers::pi * k / n;
        world_.push_back(center + side * (sec.half_width_m * std::cos(phi)) +
                         up * (sec.half_height_m * std::sin(phi)));
      }
      const double cap = std::min(sec.half_width_m, sec.half_height_m);
      if (s == 0) first_center = center, first_t = t, first_cap = cap;
      last_center = center, last_t = t, last_cap = cap;
    }
    world_.push_back(first_center - first_t * first_cap);
    world_.push_back(last_center + last_t * last_cap);
    ranges_.push_back(range);
    first_face_.push_back(faces);
    faces += (range.stations + 1) * n;  // bands, then a cap at each end
  }
  if (layout.head >= 0) {
    const Vec3 poll = world_m[layout.head];
    const Vec3 t = Normalized(world_m[layout.muzzle] - poll, {1, 0, 0});
    Vec3 side, up;
    frame_at(t, &side, &up);
    const HullSection& sk = layout.skull;
    for (const auto [joint, s] : {std::pair{layout.ear_l, 1.0}, std::pair{layout.ear_r, -1.0}}) {
      if (joint < 0) continue;
      // A pricked ear: a triangle from a base on the top of the skull, as
      // broad as half the ear is long, to the skeleton's ear tip.
      const Vec3 tip = world_m[joint];
      const double ear_m = Length(tip - poll);
      if (!(ear_m > 1e-6)) continue;  // ear_m 0: no ears
      const Vec3 base = poll + up * sk.top_m + side * (s * 0.6 * sk.half_width_m);
      ear_.insert(ear_.end(), {base + t * (0.15 * ear_m), tip, base - t * (0.35 * ear_m)});
    }
  }

  // Project, and find the window the hull covers.
  px_.resize(world_.size());
  depth_.resize(world_.size());
  in_front_ = true;
  double lo_x = 1e300, lo_y = 1e300, hi_x = -1e300, hi_y = -1e300;
  for (size_t i = 0; i < world_.size(); ++i) {
    depth_[i] = static_cast<float>(camera.DepthM(world_[i]));
    if (!camera.orthographic() && depth_[i] < kNearM) {
      in_front_ = false;
      continue;
    }
    px_[i] = camera.ToPixel(world_[i]);
    lo_x = std::min(lo_x, px_[i].x), hi_x = std::max(hi_x, px_[i].x);
    lo_y = std::min(lo_y, px_[i].y), hi_y = std::max(hi_y, px_[i].y);
  }
  orthographic_ = camera.orthographic();
  ear_px_.resize(ear_.size());
  ear_depth_.resize(ear_.size());
  for (size_t i = 0; i < ear_.size(); ++i) {
    ear_depth_[i] = static_cast<float>(camera.DepthM(ear_[i]));
    ear_px_[i] = camera.ToPixel(ear_[i]);
  }
  test_ = DepthTest{};
  front_.assign(static_cast<size_t>(faces), 0);
  // A hull reaching behind the camera is not filled, and its lines are not hidden.
  if (world_.empty() || !in_front_ || !(lo_x <= hi_x)) return;
  auto clamp_to = [](double v, int hi) {
    return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(hi)));
  };
  const int x0 = clamp_to(std::floor(lo_x - margin_px), width_px);
  const int x1 = clamp_to(std::ceil(hi_x + margin_px), width_px);
  const int y0 = clamp_to(std::floor(lo_y - margin_px), height_px);
  const int y1 = clamp_to(std::ceil(hi_y + margin_px), height_px);
  if (x1 <= x0 || y1 <= y0) return;
  const size_t area = static_cast<size_t>(x1 - x0) * (y1 - y0);
  zbuf_.assign(area, kNoDepth);
  slope_.assign(area, 0.0f);
  test_.x0 = x0, test_.y0 = y0, test_.width = x1 - x0, test_.height = y1 - y0;
  test_.depth = zbuf_.data();
  test_.slope = slope_.data();

  auto fill = [&](int a, int b, int c) {
    FillDepthTriangle(px_[a], px_[b], px_[c], depth_[a], depth_[b], depth_[c], x0, y0,
                      test_.width, test_.height, zbuf_.data(), slope_.data());
  };
  auto area2 = [&](int a, int b, int c) {
    return (px_[b].x - px_[a].x) * (px_[c].y - px_[a].y) -
           (px_[b].y - px_[a].y) * (px_[c].x - px_[a].x);
  };
  for (size_t t = 0; t < ranges_.size(); ++t) {
    const TubeRange& r = ranges_[t];
    auto v = [&](int s, int k) { return r.first_vertex + s * n + (k % n); };
    const int tip0 = r.first_vertex + r.stations * n, tip1 = tip0 + 1;
    unsigned char* front = &front_[first_face_[t]];
    for (int s = 0; s + 1 < r.stations; ++s) {
      for (int k = 0; k < n; ++k) {
        const int a = v(s, k), b = v(s, k + 1), c = v(s + 1, k + 1), d = v(s + 1, k);
        // A quad's signed area from its diagonals.
        const double q = (px_[c].x - px_[a].x) * (px_[d].y - px_[b].y) -
                         (px_[c].y - px_[a].y) * (px_[d].x - px_[b].x);
        front[s * n + k] = q > 0;
        // The hull is closed, so the surface nearest the camera anywhere is
        // one facing it: faces turned away need no filling.
        if (q > 0) fill(a, b, c), fill(a, c, d);
      }
    }
    const int last = r.stations - 1;
    for (int k = 0; k < n; ++k) {
      front[last * n + k] = area2(tip0, v(0, k + 1), v(0, k)) > 0;
      front[(last + 1) * n + k] = area2(tip1, v(last, k), v(last, k + 1)) > 0;
      if (front[last * n + k]) fill(tip0, v(0, k + 1), v(0, k));
      if (front[(last + 1) * n + k]) fill(tip1, v(last, k), v(last, k + 1));
    }
  }
}

void HullFrame::DrawLines(const HullLayout& layout, const HullLineStyle& style,
                          Image& image) const {
  const int n = layout.ring_segments;
  DepthTest test = test_;
  test.hidden_opacity = style.hidden_opacity;
  const DepthTest* tested = test.depth != nullptr ? &test : nullptr;
  const bool dimmed = style.hidden_opacity > 0 || tested == nullptr;
  auto drawable = [&](int i) { return orthographic_ || depth_[i] >= kNearM; };
  auto line = [&](int a, int b, double width, Rgba color) {
    if (!drawable(a) || !drawable(b)) return;
    DrawLine(image, px_[a], px_[b], width, color, depth_[a], depth_[b], tested);
  };
  // Two passes, the detail lines under the outlines.
  for (int pass = 0; pass < 2; ++pass) {
    const bool outline = pass == 1;
    const double width = outline ? style.outline_px : style.detail_px;
    for (size_t t = 0; t < ranges_.size(); ++t) {
      const TubeRange& r = ranges_[t];
      const HullTube& tube = layout.tubes[t];
      const Rgba color = tube.side == BodySide::kCenter ? style.center
                         : tube.side == style.near      ? style.near_side
                                                        : style.far_side;
      auto v = [&](int s, int k) { return r.first_vertex + s * n + ((k + n) % n); };
      const unsigned char* front = &front_[first_face_[t]];
      const int last = r.stations - 1;
      auto quad = [&](int s, int k) { return front[s * n + (k + n) % n]; };
      auto cap0 = [&](int k) { return front[last * n + (k + n) % n]; };
      auto cap1 = [&](int k) { return front[(last + 1) * n + (k + n) % n]; };
      const int tip0 = r.first_vertex + r.stations * n, tip1 = tip0 + 1;
      for (int k = 0; k < n; ++k) {
        // Rings, each edge an outline where the faces either side turn. An
        // edge between two faces turned away lies behind the tube's own front
        // (the hull is closed): hidden, so not drawn unless hidden lines are dimmed.
        for (int s = 0; s <= last; ++s) {
          const bool before = s == 0 ? cap0(k) : quad(s - 1, k);
          const bool after = s == last ? cap1(k) : quad(s, k);
          if (!before && !after && !dimmed) continue;
          if ((before != after) == outline) line(v(s, k), v(s, k + 1), width, color);
        }
        // Long edges: the top, the sides and the bottom, and the outline.
        for (int s = 0; s < last; ++s) {
          const bool silhouette = quad(s, k - 1) != quad(s, k);
          if (!quad(s, k - 1) && !quad(s, k) && !dimmed) continue;
          if (outline ? silhouette : !silhouette && k % (n / 4) == 0) {
            line(v(s, k), v(s + 1, k), width, color);
          }
        }
        // The caps' spokes only on the outline.
        if (outline && cap0(k - 1) != cap0(k)) line(tip0, v(0, k), width, color);
        if (outline && cap1(k - 1) != cap1(k)) line(tip1, v(last, k), width, color);
      }
    }
  }
  // Ears: a triangle each, drawn with the detail lines' width.
  for (size_t e = 0; e + 2 < ear_px_.size(); e += 3) {
    for (size_t k = 0; k < 3; ++k) {
      const size_t a = e + k, b = e + (k + 1) % 3;
      if (!orthographic_ && (ear_depth_[a] < kNearM || ear_depth_[b] < kNearM)) continue;
      DrawLine(image, ear_px_[a], ear_px_[b], k == 2 ? style.detail_px : style.outline_px * 0.75,
               style.center, ear_depth_[a], ear_depth_[b], tested);
    }
  }
}

HullMesh BuildHullMesh(const HullLayout& layout, const Skeleton& skeleton) {
  HullMesh mesh;
  if (layout.empty()) return mesh;
  const size_t joint_count = skeleton.joints.size();
  std::vector<Vec3> rest(joint_count);
  for (size_t i = 0; i < joint_count; ++i) {
    const Joint& j = skeleton.joints[i];
    rest[i] = j.parent < 0 ? j.offset_m : rest[j.parent] + j.offset_m;
  }
  // The positions are Build's own, on an empty image so nothing is filled.
  HullFrame frame;
  frame.Build(layout, rest, Camera::Orthographic({0, 0, 0}, {0, 0}, 1, 1), 0, 0, 0);
  mesh.positions_m.assign(frame.world().begin(), frame.world().end());

  const int n = layout.ring_segments;
  int first = 0;
  for (const HullTube& tube : layout.tubes) {
    const int m = static_cast<int>(tube.chain.size());
    // Bone b runs from chain[b] to chain[b + 1] and moves with chain[b + 1]'s parent.
    auto carrier = [&](int b) { return skeleton.joints[tube.chain[b + 1]].parent; };
    auto bone_m = [&](int b) { return Length(rest[tube.chain[b + 1]] - rest[tube.chain[b]]); };
    // Build's tangent at chain joint j spans its neighbours: the bones either
    // side in proportion to their lengths (one bone at the ends).
    struct Share {
      int bone;
      double weight;
    };
    auto tangent_bones = [&](int j, Share out[2]) {
      if (j == 0) return out[0] = {0, 1}, 1;
      if (j == m - 1) return out[0] = {m - 2, 1}, 1;
      const double a = bone_m(j - 1), b = bone_m(j);
      const double u = a + b > 0 ? a / (a + b) : 0.5;
      out[0] = {j - 1, u}, out[1] = {j, 1 - u};
      return 2;
    };
    const int stations = static_cast<int>(tube.stations.size());
    for (int s = 0; s < stations; ++s) {
      const HullStation& st = tube.stations[s];
      std::array<int, 4> joints{};
      std::array<double, 4> weights{};
      int used = 0;  // at most 2: its bone, and the one beyond the joint it sits at
      auto add = [&](int joint, double w) {
        if (w <= 0) return;
        for (int i = 0; i < used; ++i) {
          if (joints[i] == joint) return void(weights[i] += w);
        }
        joints[used] = joint, weights[used] = w, ++used;
      };
      // At a joint, the ring turns as Build's tangent there, with the bones
      // either side; between joints LBS would also drag the ring's centre off
      // its bone, costing more than the ring's small turn, so it moves with its bone.
      double others = 0;
      for (int end = 0; end < 2; ++end) {
        if (st.along != (end == 0 ? 0.0 : 1.0)) continue;
        Share shares[2];
        const int count = tangent_bones(st.segment + end, shares);
        for (int i = 0; i < count; ++i) {
          if (shares[i].bone == st.segment) continue;
          add(carrier(shares[i].bone), shares[i].weight);
          others += shares[i].weight;
        }
      }
      add(carrier(st.segment), 1 - others);
      // Heaviest first (ties by joint), then exactly 1 in sum.
      for (int i = 1; i < used; ++i) {
        for (int k = i; k > 0 && (weights[k] > weights[k - 1] ||
                                  (weights[k] == weights[k - 1] && joints[k] < joints[k - 1]));
             --k) {
          std::swap(weights[k], weights[k - 1]);
          std::swap(joints[k], joints[k - 1]);
        }
      }
      double sum = 0;
      for (int i = 1; i < used; ++i) sum += weights[i];
      weights[0] = 1 - sum;
      for (int k = 0; k < n; ++k) mesh.joints.push_back(joints), mesh.weights.push_back(weights);
    }
    // The cap tips after the rings, weighted as the first and the last ring.
    for (int end : {0, stations - 1}) {
      mesh.joints.push_back(mesh.joints[first + end * n]);
      mesh.weights.push_back(mesh.weights[first + end * n]);
    }
    // Build's faces, turned to be counter-clockwise seen from outside.
    auto v = [&](int s, int k) { return first + s * n + k % n; };
    const int tip0 = first + stations * n, tip1 = tip0 + 1, last = stations - 1;
    for (int s = 0; s + 1 < stations; ++s) {
      for (int k = 0; k < n; ++k) {
        const int a = v(s, k), b = v(s, k + 1), c = v(s + 1, k + 1), d = v(s + 1, k);
        mesh.triangles.push_back({a, c, b});
        mesh.triangles.push_back({a, d, c});
      }
    }
    for (int k = 0; k < n; ++k) {
      mesh.triangles.push_back({tip0, v(0, k), v(0, k + 1)});
      mesh.triangles.push_back({tip1, v(last, k + 1), v(last, k)});
    }
    first = tip1 + 1;
  }
  // (Build's vertex order is the one counted here: tests/render/hull_test.cpp.)

  // Smooth normals: each vertex's faces, weighted by area.
  mesh.normals.assign(mesh.positions_m.size(), Vec3{});
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.positions_m[t[0]];
    const Vec3 area2 = Cross(mesh.positions_m[t[1]] - a, mesh.positions_m[t[2]] - a);
    for (int i : t) mesh.normals[i] = mesh.normals[i] + area2;
  }
  for (Vec3& nrm : mesh.normals) nrm = Normalized(nrm, {0, 1, 0});
  return mesh;
}

}  // namespace dogwalk
