// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_mesh_evaluation.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "formats/read_compatible_mesh_file.h"

using namespace morphkit;

namespace {

const std::string kData = std::string(MORPHKIT_TESTDATA_DIR) + "/ct-refine/";

// Every field set to a distinct value; 10 significant digits are exact in decimal.
MeshEvaluation hand_made() {
  MeshEvaluation e;
  e.vertices = 12, e.steiner_points = 3, e.boundary_steiner_points = 1, e.triangles = 14;
  e.source.angles = {21.5, 60, 0, 1.5, 7.25};
  e.source.corner_limit = 45;
  e.target.angles = {12.125, 60, 2, 1, 9.5};
  e.target.corner_limit = 30;
  e.edge_deformation = {0.1, 0.25, -0.0};
  e.edge_deformation_stats = {0.5, 0.01, 0.9, 0.4, 0.8, 0.875, 0.05, {1, 2, 0, 4}};
  e.area_ratio = {1, 0.5, 2, 1, 1.5, 1.75, 0.25, {3}};
  e.angle_change = {3, 0, 9, 2.5, 7, 8.5, 1, {}};
  return e;
}

nlohmann::ordered_json written(const MeshEvaluation& e, bool per_triangle = false) {
  std::ostringstream out;
  write_mesh_evaluation_json(out, e, "in.json", per_triangle);
  return nlohmann::ordered_json::parse(out.str());
}

}  // namespace

TEST_CASE("json_mesh_evaluation: keys in order, deterministic, histogram included") {
  const auto e = evaluate_mesh(read_compatible_mesh_file(kData + "comb_star.json"));
  std::ostringstream a, b;
  write_mesh_evaluation_json(a, e, "comb_star.json");
  write_mesh_evaluation_json(b, e, "comb_star.json");
  CHECK(a.str() == b.str());
  const std::string text = a.str();
  CHECK(text.find("\"type\": \"mesh_evaluation\"") < text.find("\"vertices\""));
  CHECK(text.find("\"counts\"") != std::string::npos);
  const auto metrics = mesh_evaluation_metrics(e);
  CHECK(metrics.front().first == "vertices");
  bool found = false;
  for (const auto& [key, value] : metrics)
    if (key == "min_angle") {
      found = true;
      CHECK(value == std::min(e.source.angles.min_angle, e.target.angles.min_angle));
    }
  CHECK(found);
}

TEST_CASE("json_mesh_evaluation: the metrics, their order and the two-mesh shorthands") {
  const auto metrics = mesh_evaluation_metrics(hand_made());
  std::vector<std::string> keys;
  for (const auto& m : metrics) keys.push_back(m.first);
  const std::vector<std::string> expected = {"vertices",
                                             "steiner_points",
                                             "boundary_steiner_points",
                                             "triangles",
                                             "min_angle",
                                             "pct_le_10",
                                             "pct_le_15",
                                             "pct_le_20",
                                             "source.min_angle",
                                             "source.mean_angle",
                                             "source.pct_le_10",
                                             "source.pct_le_15",
                                             "source.pct_le_20",
                                             "source.corner_limit",
                                             "source.degenerate_triangles",
                                             "source.adjacent_area_ratio_p95",
                                             "target.min_angle",
                                             "target.mean_angle",
                                             "target.pct_le_10",
                                             "target.pct_le_15",
                                             "target.pct_le_20",
                                             "target.corner_limit",
                                             "target.degenerate_triangles",
                                             "target.adjacent_area_ratio_p95",
                                             "edge_deformation.mean",
                                             "edge_deformation.min",
                                             "edge_deformation.max",
                                             "edge_deformation.p50",
                                             "edge_deformation.p90",
                                             "edge_deformation.p99",
                                             "area_ratio.mean",
                                             "area_ratio.min",
                                             "area_ratio.max",
                                             "area_ratio.p50",
                                             "area_ratio.p90",
                                             "area_ratio.p99",
                                             "angle_change.mean",
                                             "angle_change.min",
                                             "angle_change.max",
                                             "angle_change.p50",
                                             "angle_change.p90",
                                             "angle_change.p99"};
  CHECK(keys == expected);
  const auto value = [&](const std::string& key) {
    for (const auto& m : metrics)
      if (m.first == key) return m.second;
    FAIL("no metric " << key);
    return 0.0;
  };
  CHECK(value("min_angle") == 12.125);  // the smaller of the two meshes
  CHECK(value("pct_le_10") == 2);       // the larger
  CHECK(value("pct_le_15") == 1.5);
  CHECK(value("pct_le_20") == 9.5);
  CHECK(value("target.corner_limit") == 30);
  CHECK(value("area_ratio.p99") == 1.75);
}

TEST_CASE("json_mesh_evaluation: the JSON nests the metrics by their dots, with each histogram") {
  const MeshEvaluation e = hand_made();
  const nlohmann::ordered_json j = written(e);
  std::vector<std::string> top;
  for (const auto& item : j.items()) top.push_back(item.key());
  CHECK(top == std::vector<std::string>{"type", "version", "input", "vertices", "steiner_points",
                                        "boundary_steiner_points", "triangles", "min_angle",
                                        "pct_le_10", "pct_le_15", "pct_le_20", "source", "target",
                                        "edge_deformation", "area_ratio", "angle_change"});
  CHECK(j["type"] == "mesh_evaluation");
  CHECK(j["version"] == 1);
  CHECK(j["input"] == "in.json");
  CHECK(j["vertices"].is_number_integer());
  CHECK(j["triangles"] == 14);
  for (const auto& [key, v] : mesh_evaluation_metrics(e)) {
    std::string pointer = "/" + key;
    std::replace(pointer.begin(), pointer.end(), '.', '/');
    INFO(key);
    CHECK(j.at(nlohmann::ordered_json::json_pointer(pointer)).get<double>() == v);
  }
  CHECK(j["edge_deformation"]["histogram"]["bin_width"] == 0.05);
  CHECK(j["edge_deformation"]["histogram"]["counts"] ==
        nlohmann::ordered_json::array({1, 2, 0, 4}));
  CHECK(j["angle_change"]["histogram"]["counts"] == nlohmann::ordered_json::array());
  CHECK_FALSE(j.contains("modulus_bound"));
  CHECK_FALSE(j["edge_deformation"].contains("per_triangle"));
}

TEST_CASE("json_mesh_evaluation: 10 significant digits, negative zero as 0, optional fields") {
  MeshEvaluation e = hand_made();
  e.source.angles.min_angle = 1.0 / 3;
  e.edge_deformation_stats.p50 = -0.0;
  e.area_ratio.mean = 123456789.0123;
  e.modulus_bound = ModulusAngleBound{};
  e.modulus_bound->distortion = 2.0 / 3;
  e.modulus_bound->vertices = {0, 2, 5, 7};
  e.modulus_bound->angle_deg = 33.33333333333333;
  std::ostringstream out;
  write_mesh_evaluation_json(out, e, "in.json", true);
  const std::string text = out.str();
  CHECK(text.find("\"min_angle\": 0.3333333333") != std::string::npos);
  CHECK(text.find("\"mean\": 123456789.0") != std::string::npos);
  CHECK(text.find("-0") == std::string::npos);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  CHECK(j["modulus_bound"]["distortion"] == 0.6666666667);
  CHECK(j["modulus_bound"]["vertices"] == nlohmann::ordered_json::array({0, 2, 5, 7}));
  CHECK(j["modulus_bound"]["angle"] == 33.33333333);
  CHECK(j["edge_deformation"]["per_triangle"] == nlohmann::ordered_json::array({0.1, 0.25, 0}));
}
