// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A pair of corresponding sub-polygons as the decomposition of compatible_triangulation() sees
/// it (internal to the triangulation code).
#include <algorithm>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/geometry/vec2.h"
#include "core/triangulation/polygon_visibility.h"

namespace morphkit {

/// Two counter-clockwise simple polygons with corresponding vertices (local index i in both), the
/// global id of each vertex (ties between chords are broken by ids, so that a plan does not depend
/// on which vertex comes first), their interior angles, and each polygon's visibility structure and
/// sight lines, both computed on first use.
class SubPolygonPair {
public:
  /// @param[in] p, q  #n counter-clockwise simple polygons, no repeated vertex, n >= 3
  /// @param[in] ids   #n distinct global vertex ids
  SubPolygonPair(std::vector<Vec2> p, std::vector<Vec2> q, std::vector<int> ids);

  int size() const { return static_cast<int>(ids_.size()); }
  /// Polygon s: 0 the source, 1 the target.
  const std::vector<Vec2>& polygon(int s) const { return poly_[s]; }
  const std::vector<int>& ids() const { return ids_; }
  /// The chord a-b as (smaller id, larger id): the same whichever end is named first.
  std::pair<int, int> chord_key(int a, int b) const { return std::minmax(ids_[a], ids_[b]); }
  /// Interior angle (radians) at vertex i of polygon s.
  double angle(int s, int i) const { return angle_[s][i]; }
  bool is_reflex(int s, int i) const;
  int reflex_count(int s) const;
  /// Vertices reflex in either polygon, increasing.
  const std::vector<int>& candidates() const { return candidates_; }
  /// The visibility structure of polygon s, built on the first call.
  /// @throws InvalidInput if polygon s cannot be triangulated (not simple).
  const PolygonVisibility& visibility(int s) const;
  /// The vertices that vertex i sees in polygon s, increasing
  /// (PolygonVisibility::visible_vertices): those given to set_sight_lines(), else computed on the
  /// first call.
  const std::vector<int>& sight_lines(int s, int i) const;
  /// Supplies sight lines known from elsewhere (an enclosing pair). @param seen  increasing.
  void set_sight_lines(int s, int i, std::vector<int> seen);

private:
  std::vector<Vec2> poly_[2];
  std::vector<int> ids_;
  std::vector<double> angle_[2];
  std::vector<int> candidates_;
  mutable std::unique_ptr<PolygonVisibility> visibility_[2];
  mutable std::vector<std::optional<std::vector<int>>> seen_[2];
};

}  // namespace morphkit
