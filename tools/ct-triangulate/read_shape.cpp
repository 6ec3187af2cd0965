// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-triangulate/read_shape.h"

#include "core/errors.h"
#include "core/geometry/parts_problem.h"
#include "core/geometry/polygon_with_holes_problem.h"
#include "core/geometry/validate_polygon.h"

namespace morphkit::tools::ct_triangulate {

PolygonInput read_shape(const std::string& file, const Args& a, const Log& log) {
  PolygonInput in = read_polygon(file, a.silhouette);
  for (const std::string& note : in.notes) log.warn(file + ": " + note);
  if (!in.more_parts.empty()) {
    std::vector<PolygonWithHoles> parts{{in.polygon, in.holes}};
    parts.insert(parts.end(), in.more_parts.begin(), in.more_parts.end());
    if (const auto problem = parts_problem(parts)) throw InvalidInput(file + ": " + *problem);
  } else if (in.holes.empty()) {
    validate_polygon(in.polygon, file);
  } else if (const auto problem = polygon_with_holes_problem({in.polygon, in.holes})) {
    throw InvalidInput(file + ": " + *problem);
  }
  return in;
}

}  // namespace morphkit::tools::ct_triangulate
