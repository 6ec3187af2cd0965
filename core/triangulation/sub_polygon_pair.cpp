// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/sub_polygon_pair.h"

#include "core/geometry/polygon_angles.h"

namespace morphkit {

SubPolygonPair::SubPolygonPair(std::vector<Vec2> p, std::vector<Vec2> q, std::vector<int> ids)
    : poly_{std::move(p), std::move(q)}, ids_(std::move(ids)) {
  const int n = size();
  for (int s = 0; s < 2; ++s) {
    for (int i = 0; i < n; ++i) angle_[s].push_back(interior_angle(poly_[s], i));
    seen_[s].resize(n);
  }
  for (int i = 0; i < n; ++i)
    if (is_reflex(0, i) || is_reflex(1, i)) candidates_.push_back(i);
}

bool SubPolygonPair::is_reflex(int s, int i) const { return is_reflex_angle(angle_[s][i]); }

int SubPolygonPair::reflex_count(int s) const {
  int count = 0;
  for (int i = 0; i < size(); ++i) count += is_reflex(s, i);
  return count;
}

const PolygonVisibility& SubPolygonPair::visibility(int s) const {
  if (!visibility_[s]) visibility_[s] = std::make_unique<PolygonVisibility>(poly_[s]);
  return *visibility_[s];
}

const std::vector<int>& SubPolygonPair::sight_lines(int s, int i) const {
  if (!seen_[s][i]) seen_[s][i] = visibility(s).visible_vertices(i);
  return *seen_[s][i];
}

void SubPolygonPair::set_sight_lines(int s, int i, std::vector<int> seen) {
  seen_[s][i] = std::move(seen);
}

}  // namespace morphkit
