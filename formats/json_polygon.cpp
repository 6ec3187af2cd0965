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

constexpr int kPolygonVersion = 3;

void write_points(std::ostream& out, const Points2& P, const char* indent) {
  out << "[";
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    out << (i ? ",\n" : "\n") << indent << "  [" << format_number(P(i, 0)) << ", "
        << format_number(P(i, 1)) << "]";
  }
  out << (P.rows() ? std::string("\n") + indent + "]" : std::string("]"));
}

}  // namespace

Points2 read_polygon_json(std::istream& in, const std::string& name, std::vector<Points2>* holes,
                          std::vector<PolygonWithHoles>* more_parts) {
  const JsonChecker check(name);
  const JsonChecker::Json root = check.parse(in, kMaxPolygonJsonBytes);
  check.object(root, "");
  const int version = check.version(root, false, kPolygonVersion);
  std::size_t vertices = 0;
  // One part: "polygon" and optional "holes" of `object` (the root, or a "components" entry).
  const auto read_part = [&](const JsonChecker::Json& object, const std::string& path,
                             std::vector<Points2>* part_holes) {
    const std::string at_polygon = JsonChecker::field(path, "polygon");
    const JsonChecker::Json& polygon = check.member(object, path, "polygon");
    vertices += polygon.is_array() ? polygon.size() : 0;
    const auto check_limit = [&](const std::string& at) {
      if (vertices > kMaxPolygonVertices) {
        check.fail(at, std::to_string(vertices) + " vertices, over the limit of " +
                           std::to_string(kMaxPolygonVertices));
      }
    };
    check_limit(at_polygon);
    Points2 P = check.points(polygon, at_polygon);
    if (const JsonChecker::Json* h = check.optional_member(object, "holes")) {
      const std::string at_holes = JsonChecker::field(path, "holes");
      check.array(*h, at_holes);
      if (!h->empty() && root.contains("version") && version < 2) {
        check.fail(at_holes, "holes need \"version\": 2");
      }
      if (!h->empty() && !part_holes) {
        check.fail(at_holes, "this reader takes a polygon without holes");
      }
      for (std::size_t k = 0; k < h->size(); ++k) {
        const std::string at = JsonChecker::index(at_holes, k);
        if ((*h)[k].is_array()) vertices += (*h)[k].size();
        check_limit(at);
        part_holes->push_back(check.points((*h)[k], at));
      }
    }
    return P;
  };
  const JsonChecker::Json* components = check.optional_member(root, "components");
  if (!components) return read_part(root, "", holes);
  if (version < 3) check.fail("components", "components need \"version\": 3");
  if (check.optional_member(root, "polygon") || check.optional_member(root, "holes")) {
    check.fail("components",
               "a file with \"components\" has no top-level \"polygon\" or \"holes\"");
  }
  check.array(*components, "components");
  if (components->empty()) check.fail("components", "no part");
  if (components->size() > 1 && !more_parts) {
    check.fail("components", "this reader takes a shape of one part");
  }
  Points2 P;
  for (std::size_t k = 0; k < components->size(); ++k) {
    const std::string at = JsonChecker::index("components", k);
    const JsonChecker::Json& part = check.object((*components)[k], at);
    if (k == 0) {
      P = read_part(part, at, holes);
    } else {
      PolygonWithHoles more;
      more.outer = read_part(part, at, holes ? &more.holes : nullptr);
      more_parts->push_back(std::move(more));
    }
  }
  return P;
}

void write_polygon_json(std::ostream& out, const Points2& P, const std::vector<Points2>& holes,
                        const std::vector<PolygonWithHoles>& more_parts) {
  bool finite = P.array().isFinite().all();
  for (const Points2& h : holes) finite = finite && h.array().isFinite().all();
  for (const PolygonWithHoles& part : more_parts) {
    finite = finite && part.outer.array().isFinite().all();
    for (const Points2& h : part.holes) finite = finite && h.array().isFinite().all();
  }
  if (!finite) throw InvalidInput("write_polygon_json: non-finite vertex coordinate");
  // One part: "polygon" and "holes" at `indent`, without the enclosing braces.
  const auto write_part = [&out](const Points2& outer, const std::vector<Points2>& part_holes,
                                 const std::string& indent) {
    out << indent << "\"polygon\": ";
    write_points(out, outer, indent.c_str());
    if (!part_holes.empty()) {
      out << ",\n" << indent << "\"holes\": [";
      for (std::size_t k = 0; k < part_holes.size(); ++k) {
        out << (k ? ",\n" : "\n") << indent << "  ";
        write_points(out, part_holes[k], (indent + "  ").c_str());
      }
      out << "\n" << indent << "]";
    }
  };
  if (more_parts.empty()) {
    out << "{\n  \"version\": " << (holes.empty() ? 1 : 2) << ",\n";
    write_part(P, holes, "  ");
    out << "\n}\n";
    return;
  }
  out << "{\n  \"version\": 3,\n  \"components\": [\n    {\n";
  write_part(P, holes, "      ");
  for (const PolygonWithHoles& part : more_parts) {
    out << "\n    },\n    {\n";
    write_part(part.outer, part.holes, "      ");
  }
  out << "\n    }\n  ]\n}\n";
}

}  // namespace morphkit
