// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_mesh_evaluation.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

namespace morphkit {
namespace {

using Json = nlohmann::ordered_json;

// Through decimal text, so the printed value is exactly the 10-digit text (as in Report).
double rounded(double value) {
  if (!std::isfinite(value)) return value;
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value, std::chars_format::general, 10);
  double r = value;
  std::from_chars(text, end.ptr, r);
  return r == 0.0 ? 0.0 : r;
}

void add_side(std::vector<std::pair<std::string, double>>& m, const std::string& name,
              const MeshSideEvaluation& s) {
  m.emplace_back(name + ".min_angle", s.angles.min_angle);
  m.emplace_back(name + ".mean_angle", s.angles.mean_angle);
  m.emplace_back(name + ".pct_le_10", s.angles.pct_le_10);
  m.emplace_back(name + ".pct_le_15", s.angles.pct_le_15);
  m.emplace_back(name + ".pct_le_20", s.angles.pct_le_20);
  m.emplace_back(name + ".corner_limit", s.corner_limit);
  m.emplace_back(name + ".degenerate_triangles", s.angles.degenerate_triangles);
  m.emplace_back(name + ".adjacent_area_ratio_p95", s.adjacent_area_ratio_p95);
}

void add_distribution(std::vector<std::pair<std::string, double>>& m, const std::string& name,
                      const Distribution& d) {
  for (const auto& [key, value] : {std::pair{"mean", d.mean},
                                   {"min", d.min},
                                   {"max", d.max},
                                   {"p50", d.p50},
                                   {"p90", d.p90},
                                   {"p99", d.p99}})
    m.emplace_back(name + "." + key, value);
}

Json histogram(const Distribution& d) {
  Json h = Json::object();
  h["bin_width"] = rounded(d.bin_width);
  h["counts"] = d.counts;
  return h;
}

// The JSON node at a dotted key, creating objects on the way.
Json& node(Json& root, const std::string& key) {
  Json* n = &root;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    n = &(*n)[key.substr(start, dot == std::string::npos ? std::string::npos : dot - start)];
    if (dot == std::string::npos) return *n;
    start = dot + 1;
  }
}

}  // namespace

std::vector<std::pair<std::string, double>> mesh_evaluation_metrics(const MeshEvaluation& e) {
  std::vector<std::pair<std::string, double>> m;
  m.emplace_back("vertices", e.vertices);
  m.emplace_back("steiner_points", e.steiner_points);
  m.emplace_back("boundary_steiner_points", e.boundary_steiner_points);
  m.emplace_back("triangles", e.triangles);
  m.emplace_back("min_angle", std::min(e.source.angles.min_angle, e.target.angles.min_angle));
  m.emplace_back("pct_le_10", std::max(e.source.angles.pct_le_10, e.target.angles.pct_le_10));
  m.emplace_back("pct_le_15", std::max(e.source.angles.pct_le_15, e.target.angles.pct_le_15));
  m.emplace_back("pct_le_20", std::max(e.source.angles.pct_le_20, e.target.angles.pct_le_20));
  add_side(m, "source", e.source);
  add_side(m, "target", e.target);
  add_distribution(m, "edge_deformation", e.edge_deformation_stats);
  add_distribution(m, "area_ratio", e.area_ratio);
  add_distribution(m, "angle_change", e.angle_change);
  return m;
}

void write_mesh_evaluation_json(std::ostream& out, const MeshEvaluation& e,
                                const std::string& input_file, bool per_triangle) {
  Json root = Json::object();
  root["type"] = "mesh_evaluation";
  root["version"] = 1;
  root["input"] = input_file;
  for (const auto& [key, value] : mesh_evaluation_metrics(e)) {
    const bool integer = key == "vertices" || key == "steiner_points" ||
                         key == "boundary_steiner_points" || key == "triangles";
    if (integer)
      node(root, key) = static_cast<long long>(value);
    else
      node(root, key) = rounded(value);
  }
  root["edge_deformation"]["histogram"] = histogram(e.edge_deformation_stats);
  root["area_ratio"]["histogram"] = histogram(e.area_ratio);
  root["angle_change"]["histogram"] = histogram(e.angle_change);
  if (e.modulus_bound) {
    Json& b = root["modulus_bound"];
    b["distortion"] = rounded(e.modulus_bound->distortion);
    b["vertices"] = e.modulus_bound->vertices;
    b["angle"] = rounded(e.modulus_bound->angle_deg);
  }
  if (per_triangle) {
    Json list = Json::array();
    for (const double v : e.edge_deformation) list.push_back(rounded(v));
    root["edge_deformation"]["per_triangle"] = std::move(list);
  }
  out << root.dump(2) << '\n';
}

}  // namespace morphkit
