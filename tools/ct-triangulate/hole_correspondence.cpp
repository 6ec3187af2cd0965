// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-triangulate/hole_correspondence.h"

#include <algorithm>

#include "core/errors.h"
#include "core/triangulation/correspondence.h"
#include "core/triangulation/match_holes.h"

namespace morphkit::tools::ct_triangulate {

HoleCorrespondence correspond_holes(const PolygonWithHoles& P, const PolygonWithHoles& Q,
                                    const std::string& source_name,
                                    const std::string& target_name) {
  const auto count = [](std::size_t n) {
    return std::to_string(n) + (n == 1 ? " hole" : " holes");
  };
  if (P.holes.size() != Q.holes.size()) {
    throw InvalidInput(source_name + " has " + count(P.holes.size()) + " but " + target_name +
                       " has " + count(Q.holes.size()) +
                       ": shapes of different topology cannot be triangulated compatibly");
  }
  HoleCorrespondence out;
  const std::vector<int> perm = match_holes(P, Q);
  for (std::size_t k = 0; k < perm.size(); ++k) {
    const Points2& A = P.holes[k];
    const Points2& B = Q.holes[static_cast<std::size_t>(perm[k])];
    std::string how;
    if (A.rows() == B.rows() && (signed_area2(A) > 0) == (signed_area2(B) > 0)) {
      out.source.push_back(A);
      out.target.push_back(B);
      how = "identity, " + std::to_string(A.rows()) + " vertices";
    } else {
      const int n = static_cast<int>(std::max(A.rows(), B.rows()));
      const Correspondence c = automatic_correspondence(A, B, n);
      out.source.push_back(c.source);
      out.target.push_back(c.target);
      how = "resampled to " + std::to_string(n) + " vertices by arc length, target shift " +
            std::to_string(c.target_shift) + (c.target_reversed ? ", target reversed" : "");
    }
    out.lines.push_back("source hole " + std::to_string(k) + " -> target hole " +
                        std::to_string(perm[k]) + " (" + how + ")");
  }
  return out;
}

}  // namespace morphkit::tools::ct_triangulate
