// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-triangulate/shape_pair.h"

#include <algorithm>

#include "core/errors.h"
#include "core/geometry/polygon.h"
#include "formats/json_anchors.h"
#include "tools/common/input_context.h"
#include "tools/ct-triangulate/hole_correspondence.h"
#include "tools/ct-triangulate/read_shape.h"

namespace morphkit::tools::ct_triangulate {
namespace {

Correspondence correspond(const Points2& P, const Points2& Q, const Args& a) {
  const int n = a.vertices > 0 ? a.vertices : static_cast<int>(std::max(P.rows(), Q.rows()));
  if (!a.anchors.empty()) {
    const std::vector<AnchorPair> anchors = read_anchors(a.anchors, P, Q);
    return with_input_context(a.anchors, [&] { return resample_with_anchors(P, Q, anchors, n); });
  }
  if (P.rows() != Q.rows() || a.vertices > 0) {
    return with_input_context(
        a.source + " -> " + a.target,
        [&] {
          return a.match == "features" ? feature_correspondence(P, Q, n)
                                       : automatic_correspondence(P, Q, n);
        },
        "try a larger --vertices");
  }
  if ((signed_area2(P) > 0) != (signed_area2(Q) > 0)) {
    throw InvalidInput(a.target + ": its orientation is opposite to that of " + a.source +
                       " (hint: reverse one vertex order, or pass --vertices N to match "
                       "the boundaries automatically)");
  }
  return Correspondence{P, Q, "identity"};
}

}  // namespace

ShapePair read_shape_pair(const Args& a, const Log& log) {
  ShapePair s;
  s.source = read_shape(a.source, a, log);
  s.target = read_shape(a.target, a, log);
  const PolygonWithHoles P{s.source.polygon, s.source.holes};
  const PolygonWithHoles Q{s.target.polygon, s.target.holes};
  // Topology first: a mismatch is refused before any resampling work.
  HoleCorrespondence holes = correspond_holes(P, Q, a.source, a.target);
  s.outer = correspond(s.source.polygon, s.target.polygon, a);
  s.P = {s.outer.source, std::move(holes.source)};
  s.Q = {s.outer.target, std::move(holes.target)};
  s.hole_lines = std::move(holes.lines);
  return s;
}

}  // namespace morphkit::tools::ct_triangulate
