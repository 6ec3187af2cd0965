// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_layers.h"

#include <catch2/catch.hpp>
#include <limits>
#include <string>

#include "core/errors.h"

using namespace morphkit;

namespace {

std::string problem(const TriangleLayers& layers, long triangles) {
  try {
    check_triangle_layers(layers, triangles);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TriangleLayers full(int n) {
  TriangleLayers l;
  l.depth = Eigen::VectorXd::LinSpaced(n, -1, 1);
  l.part = Eigen::VectorXi::Zero(n);
  l.part[n - 1] = 1;
  l.part_names = {"torso", "head"};
  return l;
}

}  // namespace

TEST_CASE("triangle layers: empty and complete layers pass", "[geometry]") {
  CHECK(TriangleLayers{}.empty());
  CHECK(problem(TriangleLayers{}, 7).empty());
  CHECK_FALSE(full(4).empty());
  CHECK(problem(full(4), 4).empty());
  TriangleLayers depth_only;
  depth_only.depth = Eigen::VectorXd::Zero(3);
  CHECK(problem(depth_only, 3).empty());
}

TEST_CASE("triangle layers: each problem is named", "[geometry]") {
  CHECK(problem(full(3), 4) == "depth: 3 values for 4 triangles");
  TriangleLayers parts = full(4);
  parts.part.resize(2);
  parts.part << 0, 1;
  CHECK(problem(parts, 4) == "parts: 2 values for 4 triangles");
  TriangleLayers nan = full(4);
  nan.depth[2] = std::numeric_limits<double>::quiet_NaN();
  CHECK(problem(nan, 4) == "depth: a value is not finite");
  TriangleLayers names;
  names.part_names = {"torso"};
  CHECK(problem(names, 2) == "part_names given without parts");
  TriangleLayers unnamed = full(4);
  unnamed.part[1] = 2;
  CHECK(problem(unnamed, 4) == "parts[1]: part 2 has no name in part_names");
  unnamed.part[1] = -1;
  CHECK(problem(unnamed, 4) == "parts[1]: part -1 has no name in part_names");
  TriangleLayers blank = full(4);
  blank.part_names[1] = "";
  CHECK(problem(blank, 4) == "part_names: an empty name");
}
