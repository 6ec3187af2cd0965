// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/capsule_silhouette.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/deform/body_part.h"
#include "core/errors.h"
#include "core/geometry/segment_distance.h"
#include "core/geometry/vec2.h"

namespace morphkit {
namespace {

// A point set within `radius` of a convex or simple polygon (a single point or segment for the
// discs and capsules), with the depth and part it is drawn with.
struct Shape {
  std::vector<Vec2> polygon;
  double radius = 0;
  double depth = 0;
  int part = -1;

  bool contains(const Vec2& p) const {
    const std::size_t n = polygon.size();
    if (n == 1) return (p - polygon[0]).norm() <= radius;
    double distance = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (std::size_t i = 0, k = n - 1; i < n; k = i++) {
      const Vec2 &a = polygon[k], &b = polygon[i];
      distance = std::min(distance, segment_distance(p, a, b));
      if (n > 2 && (a.y() > p.y()) != (b.y() > p.y()) &&
          p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
        inside = !inside;
      }
    }
    return inside || distance <= radius;
  }
};

}  // namespace

SilhouetteMask render_capsule_silhouette(const Joints2& joints, int width, int height,
                                         const CapsuleFigure& figure,
                                         const Eigen::Matrix<double, kJointCount, 1>* joint_depth) {
  if (width <= 0 || height <= 0) {
    throw InvalidInput("silhouette size " + std::to_string(width) + " x " + std::to_string(height) +
                       " must be positive");
  }
  if (!(figure.limb_radius > 0) || !(figure.head_radius > 0) || !(figure.torso_half_width >= 0) ||
      !std::isfinite(figure.limb_radius) || !std::isfinite(figure.head_radius) ||
      !std::isfinite(figure.torso_half_width)) {
    throw InvalidInput("capsule figure radii must be positive and finite (torso half width >= 0)");
  }
  if (!joints.allFinite() || (joint_depth && !joint_depth->allFinite())) {
    throw InvalidInput("capsule silhouette: joints or depths are not finite");
  }
  auto joint = [&](int j) { return Vec2(joints.row(j).transpose()); };
  auto depth = [&](std::initializer_list<int> js) {
    if (!joint_depth) return 0.0;
    double sum = 0;
    for (int j : js) sum += (*joint_depth)[j];
    return sum / static_cast<double>(js.size());
  };

  std::vector<Shape> shapes;
  {
    Shape torso;
    const int sl = joint_index("ShoulderLeft"), sr = joint_index("ShoulderRight");
    const int hl = joint_index("HipLeft"), hr = joint_index("HipRight");
    const int sc = joint_index("ShoulderCenter"), hc = joint_index("HipCenter");
    if (figure.torso_half_width > 0) {
      const Vec2 axis = joint(sc) - joint(hc);
      const double len = axis.norm();
      const Vec2 side = len > 0 ? Vec2(-axis.y() / len, axis.x() / len) : Vec2(1, 0);
      const Vec2 w = figure.torso_half_width * side;
      torso.polygon = {joint(sc) + w, joint(sc) - w, joint(hc) - w, joint(hc) + w};
    } else {
      torso.polygon = {joint(sl), joint(sr), joint(hr), joint(hl)};
    }
    torso.radius = figure.limb_radius;
    torso.depth = depth({sl, sr, hl, hr, sc, hc, joint_index("Spine")});
    torso.part = body_part::torso;
    shapes.push_back(torso);
  }
  for (const char* limb :
       {"Head", "ElbowLeft", "WristLeft", "HandLeft", "ElbowRight", "WristRight", "HandRight",
        "KneeLeft", "AnkleLeft", "FootLeft", "KneeRight", "AnkleRight", "FootRight"}) {
    const int j = joint_index(limb), p = kJointParent[j];
    shapes.push_back(
        {{joint(p), joint(j)}, figure.limb_radius, depth({p, j}), body_part_of_bone(j)});
  }
  const int head = joint_index("Head");
  shapes.push_back({{joint(head)}, figure.head_radius, depth({head}), body_part::head});

  SilhouetteMask mask;
  mask.width = width;
  mask.height = height;
  mask.pixels.assign(static_cast<std::size_t>(width) * height, 0);
  Eigen::VectorXd front;
  if (joint_depth) {
    mask.part = Eigen::VectorXi::Constant(static_cast<Eigen::Index>(width) * height, -1);
    front = Eigen::VectorXd::Constant(mask.part.size(), -std::numeric_limits<double>::infinity());
  }
  for (const Shape& shape : shapes) {
    // Only the pixels of the shape's bounding box are tested.
    double x0 = shape.polygon[0].x(), x1 = x0, y0 = shape.polygon[0].y(), y1 = y0;
    for (const Vec2& v : shape.polygon) {
      x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x());
      y0 = std::min(y0, v.y()), y1 = std::max(y1, v.y());
    }
    const int c0 = std::max(0, static_cast<int>(std::floor(x0 - shape.radius)));
    const int c1 = std::min(width - 1, static_cast<int>(std::ceil(x1 + shape.radius)));
    const int r0 = std::max(0, static_cast<int>(std::floor(y0 - shape.radius)));
    const int r1 = std::min(height - 1, static_cast<int>(std::ceil(y1 + shape.radius)));
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        if (!shape.contains(Vec2(c, r))) continue;
        const std::size_t i = static_cast<std::size_t>(r) * width + c;
        mask.pixels[i] = 255;
        // Later shapes win ties, so a limb drawn at its torso's depth stays visible.
        if (joint_depth && shape.depth >= front[static_cast<Eigen::Index>(i)]) {
          front[static_cast<Eigen::Index>(i)] = shape.depth;
          mask.part[static_cast<Eigen::Index>(i)] = shape.part;
        }
      }
    }
  }
  return mask;
}

}  // namespace morphkit
