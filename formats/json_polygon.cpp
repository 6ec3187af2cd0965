// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_polygon.h"

#include <cmath>
#include <iterator>
#include <string>

#include "core/errors.h"
#include "formats/format_number.h"
#include "formats/json_checker.h"

namespace morphkit {

Points2 read_polygon_json(std::istream& in, const std::string& name) {
  const JsonChecker check(name);
  const JsonChecker::Json root = check.parse(in, kMaxPolygonJsonBytes);
  check.object(root, "");
  check.version(root, false);
  const JsonChecker::Json& polygon = check.member(root, "", "polygon");
  if (polygon.is_array() && polygon.size() > kMaxPolygonVertices) {
    check.fail("polygon", std::to_string(polygon.size()) + " vertices, over the limit of " +
                              std::to_string(kMaxPolygonVertices));
  }
  return check.points(polygon, "polygon");
}

void write_polygon_json(std::ostream& out, const Points2& P) {
  if (!P.array().isFinite().all())
    throw InvalidInput("write_polygon_json: non-finite vertex coordinate");
  out << "{\n  \"version\": 1,\n  \"polygon\": [";
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    out << (i ? ",\n    [" : "\n    [") << format_number(P(i, 0)) << ", " << format_number(P(i, 1))
        << "]";
  }
  out << (P.rows() ? "\n  ]\n}\n" : "]\n}\n");
}

}  // namespace morphkit
