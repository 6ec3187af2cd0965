// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_polygon.h"

#include <cmath>
#include <iterator>
#include <string>

#include "core/errors.h"
#include "formats/format_number.h"
#include "formats/json_checker.h"

namespace morphkit {

namespace {

constexpr int kPolygonVersion = 2;

void write_points(std::ostream& out, const Points2& P, const char* indent) {
  out << "[";
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    out << (i ? ",\n" : "\n") << indent << "  [" << format_number(P(i, 0)) << ", "
        << format_number(P(i, 1)) << "]";
  }
  out << (P.rows() ? std::string("\n") + indent + "]" : std::string("]"));
}

}  // namespace

Points2 read_polygon_json(std::istream& in, const std::string& name, std::vector<Points2>* holes) {
  const JsonChecker check(name);
  const JsonChecker::Json root = check.parse(in, kMaxPolygonJsonBytes);
  check.object(root, "");
  const int version = check.version(root, false, kPolygonVersion);
  const JsonChecker::Json& polygon = check.member(root, "", "polygon");
  std::size_t vertices = polygon.is_array() ? polygon.size() : 0;
  const auto check_limit = [&](const std::string& at) {
    if (vertices > kMaxPolygonVertices) {
      check.fail(at, std::to_string(vertices) + " vertices, over the limit of " +
                         std::to_string(kMaxPolygonVertices));
    }
  };
  check_limit("polygon");
  Points2 P = check.points(polygon, "polygon");
  if (const JsonChecker::Json* h = check.optional_member(root, "holes")) {
    check.array(*h, "holes");
    if (!h->empty() && root.contains("version") && version < 2) {
      check.fail("holes", "holes need \"version\": 2");
    }
    if (!h->empty() && !holes) {
      check.fail("holes", "this reader takes a polygon without holes");
    }
    for (std::size_t k = 0; k < h->size(); ++k) {
      const std::string at = JsonChecker::index("holes", k);
      if ((*h)[k].is_array()) vertices += (*h)[k].size();
      check_limit(at);
      holes->push_back(check.points((*h)[k], at));
    }
  }
  return P;
}

void write_polygon_json(std::ostream& out, const Points2& P, const std::vector<Points2>& holes) {
  bool finite = P.array().isFinite().all();
  for (const Points2& h : holes) finite = finite && h.array().isFinite().all();
  if (!finite) throw InvalidInput("write_polygon_json: non-finite vertex coordinate");
  out << "{\n  \"version\": " << (holes.empty() ? 1 : 2) << ",\n  \"polygon\": ";
  write_points(out, P, "  ");
  if (!holes.empty()) {
    out << ",\n  \"holes\": [";
    for (std::size_t k = 0; k < holes.size(); ++k) {
      out << (k ? ",\n    " : "\n    ");
      write_points(out, holes[k], "    ");
    }
    out << "\n  ]";
  }
  out << "\n}\n";
}

}  // namespace morphkit
