// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/warn_degenerate_triangles.h"

#include <string>

namespace morphkit::tools {

bool warn_degenerate_triangles(const Log& log, const MeshQuality& quality) {
  const int s = quality.source.degenerate_triangles, t = quality.target.degenerate_triangles;
  if (s == 0 && t == 0) return false;
  log.warn(std::to_string(s) + " source and " + std::to_string(t) +
           " target triangles are numerically degenerate (height at most 1e-10 of the mesh's "
           "size: positive only in exact arithmetic, they may flip in programs computing in "
           "doubles)");
  return true;
}

}  // namespace morphkit::tools
