// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-triangulate/shape_pair.h"

#include <algorithm>

#include "core/errors.h"
#include "core/geometry/polygon.h"
#include "core/triangulation/match_parts.h"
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

std::vector<PolygonWithHoles> parts_of(const PolygonInput& in) {
  std::vector<PolygonWithHoles> parts{{in.polygon, in.holes}};
  parts.insert(parts.end(), in.more_parts.begin(), in.more_parts.end());
  return parts;
}

std::string count(std::size_t n, const char* what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

ShapePair read_shape_pair(const Args& a, const Log& log) {
  ShapePair s;
  s.source = read_shape(a.source, a, log);
  s.target = read_shape(a.target, a, log);
  const std::vector<PolygonWithHoles> P = parts_of(s.source), Q = parts_of(s.target);
  // Topology first: a mismatch is refused before any resampling work.
  if (P.size() != Q.size()) {
    throw InvalidInput(a.source + " has " + count(P.size(), "part") + " but " + a.target + " has " +
                       count(Q.size(), "part") +
                       ": shapes of different topology cannot be triangulated compatibly");
  }
  if (P.size() == 1) {
    HoleCorrespondence holes = correspond_holes(P[0], Q[0], a.source, a.target);
    s.outer = correspond(s.source.polygon, s.target.polygon, a);
    s.P = {{s.outer.source, std::move(holes.source)}};
    s.Q = {{s.outer.target, std::move(holes.target)}};
    for (std::string& line : holes.lines) s.lines.push_back("holes: " + line);
    return s;
  }
  if (!a.anchors.empty()) {
    throw InvalidInput(a.anchors + ": --anchors pin one outer loop; the shapes have " +
                       count(P.size(), "part"));
  }
  const std::vector<int> perm = match_parts(P, Q);
  for (std::size_t k = 0; k < P.size(); ++k) {
    const PolygonWithHoles& Qk = Q[static_cast<std::size_t>(perm[k])];
    if (P[k].holes.size() != Qk.holes.size()) {
      throw InvalidInput(a.source + " part " + std::to_string(k) + " has " +
                         count(P[k].holes.size(), "hole") + " but its match in " + a.target +
                         ", part " + std::to_string(perm[k]) + ", has " +
                         count(Qk.holes.size(), "hole") +
                         ": shapes of different topology cannot be triangulated compatibly");
    }
  }
  for (std::size_t k = 0; k < P.size(); ++k) {
    const PolygonWithHoles& Qk = Q[static_cast<std::size_t>(perm[k])];
    const std::string part = "part " + std::to_string(k);
    HoleCorrespondence holes = correspond_holes(P[k], Qk, a.source + " " + part,
                                                a.target + " part " + std::to_string(perm[k]));
    const Correspondence c = correspond(P[k].outer, Qk.outer, a);
    if (k == 0) s.outer = c;
    s.P.push_back({c.source, std::move(holes.source)});
    s.Q.push_back({c.target, std::move(holes.target)});
    s.lines.push_back("parts: source " + part + " -> target part " + std::to_string(perm[k]) +
                      " (" + c.method + ", " + std::to_string(c.source.rows()) + " vertices" +
                      (c.target_reversed ? ", target reversed" : "") + ")");
    for (std::string& line : holes.lines) s.lines.push_back("holes: " + part + ": " + line);
  }
  return s;
}

}  // namespace morphkit::tools::ct_triangulate
