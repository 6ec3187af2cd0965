// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_triangle_layers.h"

#include <catch2/catch.hpp>
#include <random>
#include <sstream>

#include "formats/format_test_support.h"

using namespace morphkit;
using Catch::Contains;

namespace {

using Json = JsonChecker::Json;

// The fields as write_triangle_layers() puts them, inside an object.
std::string written(const TriangleLayers& layers) {
  std::ostringstream out;
  write_triangle_layers(out, layers);
  return out.str();
}

TriangleLayers reread(const std::string& object, long triangles) {
  const JsonChecker check("mesh.json");
  return read_triangle_layers(check, check.parse(object), triangles);
}

TriangleLayers round_trip(const TriangleLayers& layers, long triangles) {
  return reread("{\n" + written(layers) + "  \"end\": 0\n}", triangles);
}

std::string error_of(const Json& root, long triangles) {
  return test::format_error_message([&] { reread(root.dump(), triangles); });
}

TriangleLayers random_layers(unsigned seed, long triangles) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  TriangleLayers layers;
  if (seed % 3 != 1) {
    layers.depth.resize(triangles);
    for (long f = 0; f < triangles; ++f) layers.depth[f] = u(rng) * (f % 2 ? 1e-12 : 1);
  }
  if (seed % 3 != 0) {
    layers.part_names = {"torso", "left arm", "r\xC3\xA9gion \"x\"\\"};
    std::uniform_int_distribution<int> part(0, 2);
    layers.part.resize(triangles);
    for (long f = 0; f < triangles; ++f) layers.part[f] = part(rng);
  }
  return layers;
}

}  // namespace

TEST_CASE("json triangle layers: write then read is exact", "[formats]") {
  for (unsigned seed = 0; seed < 12; ++seed) {
    const long triangles = 1 + static_cast<long>(seed) * 7;
    const TriangleLayers layers = random_layers(seed, triangles);
    INFO("seed " << seed);
    const TriangleLayers back = round_trip(layers, triangles);
    CHECK(back.depth == layers.depth);
    CHECK(back.part == layers.part);
    CHECK(back.part_names == layers.part_names);
    CHECK(written(back) == written(layers));
  }
}

TEST_CASE("json triangle layers: one line per field, nothing for empty layers", "[formats]") {
  CHECK(written(TriangleLayers{}).empty());
  CHECK(round_trip(TriangleLayers{}, 4).empty());
  TriangleLayers layers;
  layers.depth.resize(2);
  layers.depth << 0.5, -0.0;
  layers.part.resize(2);
  layers.part << 1, 0;
  layers.part_names = {"a", "b"};
  CHECK(written(layers) ==
        "  \"depth\": [0.5, 0],\n  \"parts\": [1, 0],\n  \"part_names\": [\"a\", \"b\"],\n");
  // A name that is not UTF-8 is written with U+FFFD instead of failing.
  layers.part_names = {"a", "\xFF"};
  CHECK(round_trip(layers, 2).part_names == std::vector<std::string>{"a", "\xEF\xBF\xBD"});
}

TEST_CASE("json triangle layers: wrong counts, types and part indices name the JSON path",
          "[formats]") {
  const Json good = Json::parse("{" + written(random_layers(2, 4)) + "\"end\": 0}");
  REQUIRE(good.contains("depth"));
  REQUIRE(good.contains("parts"));
  Json bad = good;
  bad["depth"].erase(0);
  CHECK_THAT(error_of(bad, 4), Contains("mesh.json: depth: expected 4 elements, got 3"));
  bad = good;
  bad["depth"][2] = "deep";
  CHECK_THAT(error_of(bad, 4), Contains("mesh.json: depth[2]: expected a number"));
  bad = good;
  bad.erase("part_names");
  CHECK_THAT(error_of(bad, 4),
             Contains("mesh.json: parts: \"parts\" and \"part_names\" go together"));
  bad = good;
  bad.erase("parts");
  CHECK_THAT(error_of(bad, 4),
             Contains("mesh.json: part_names: \"parts\" and \"part_names\" go together"));
  bad = good;
  bad["part_names"] = Json::array();
  CHECK_THAT(error_of(bad, 4), Contains("mesh.json: part_names: no names"));
  bad = good;
  bad["part_names"][1] = "";
  CHECK_THAT(error_of(bad, 4), Contains("mesh.json: part_names[1]: empty name"));
  bad = good;
  bad["part_names"][0] = 7;
  CHECK_THAT(error_of(bad, 4), Contains("mesh.json: part_names[0]: expected a string"));
  bad = good;
  bad["parts"][3] = 3;
  CHECK_THAT(error_of(bad, 4), Contains("mesh.json: parts[3]: integer 3 out of range [0, 2]"));
  bad["parts"][3] = -1;
  CHECK_THAT(error_of(bad, 4), Contains("mesh.json: parts[3]: integer -1 out of range [0, 2]"));
  bad["parts"][3] = 1.5;
  CHECK_THAT(error_of(bad, 4), Contains("mesh.json: parts[3]: expected an integer"));
  CHECK_THAT(error_of(good, 5), Contains("mesh.json: depth: expected 5 elements, got 4"));
  bad = good;
  bad["parts"] = 0;
  CHECK_THAT(error_of(bad, 4), Contains("mesh.json: parts: expected an array"));
}
