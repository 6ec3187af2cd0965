// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/place_mocap_clip.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/errors.h"

namespace morphkit {

SkeletonSequence place_mocap_clip(const std::vector<Skeleton>& raw, double frame_time,
                                  const Eigen::Vector3d& forward, const MocapPlacement& o) {
  if (raw.empty()) throw InvalidInput("a mocap clip needs at least one frame");
  if (!(frame_time > 0) || !std::isfinite(frame_time)) {
    throw InvalidInput("a mocap clip needs a positive frame time");
  }
  if (!(o.rate > 0) || !std::isfinite(o.rate)) {
    throw InvalidInput("a mocap clip needs a positive output rate");
  }
  Eigen::Vector3d f = forward;
  if (f.isZero()) {
    const Skeleton& s = raw[0];
    // Left minus right of the hips (12, 16) and shoulders (4, 8); left x up = forward (y up).
    const Eigen::Vector3d left = (s.row(4) - s.row(8) + s.row(12) - s.row(16)).transpose();
    f = left.cross(Eigen::Vector3d::UnitY());
  }
  f.y() = 0;
  if (!(f.norm() > 1e-12)) throw InvalidInput("the clip's forward direction is not horizontal");
  f.normalize();
  const double frames = static_cast<double>(raw.size());
  // The rotation about y taking f to -z: x' = -(fz x - fx z), z' = -(fx x + fz z). For the BVH
  // convention f = +z this is x' = -x, z' = -z exactly.
  const double lowest = raw[0].col(1).minCoeff();
  SkeletonSequence seq;
  const double duration = (frames - 1) * frame_time;
  for (int i = 0; i * (1 / o.rate) <= duration + 1e-9; ++i) {
    const double t = i / o.rate, u = std::min(t / frame_time, frames - 1);
    const int a = std::min(static_cast<int>(std::floor(u)), static_cast<int>(frames) - 1);
    const int b = std::min(a + 1, static_cast<int>(frames) - 1);
    const double w = u - a;
    Skeleton s = (1 - w) * raw[a] + w * raw[b];
    for (int k = 0; k < kJointCount; ++k) {
      const Eigen::RowVector3d q = s.row(k);
      const double dx = q.x() - raw[0](0, 0), dz = q.z() - raw[0](0, 2);
      s.row(k) << -(f.z() * dx - f.x() * dz), q.y() - lowest + o.floor_y,
          o.distance - (f.x() * dx + f.z() * dz);
    }
    seq.frames.push_back(i);
    seq.times.push_back(t);
    seq.skeletons.push_back(s);
  }
  return seq;
}

}  // namespace morphkit
