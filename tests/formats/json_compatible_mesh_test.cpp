// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_compatible_mesh.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "core/errors.h"
#include "formats/format_test_support.h"

using namespace morphkit;

namespace {

// A fan around a centre Steiner point: n boundary vertices on a circle, one interior vertex.
CompatibleMesh fan_mesh(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(0.5, 1.5);
  CompatibleMesh mesh;
  mesh.num_input_vertices = n;
  mesh.source.resize(n + 1, 2);
  mesh.target.resize(n + 1, 2);
  mesh.triangles.resize(n, 3);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    mesh.source.row(i) << std::cos(a) * jitter(rng), std::sin(a) * jitter(rng);
    mesh.target.row(i) << 100 * std::cos(a) + 0.1, 37.25 * std::sin(a) / 3;
    mesh.triangles.row(i) << i, (i + 1) % n, n;
    mesh.boundary.push_back(i);
  }
  mesh.source.row(n) << 0, 0;
  mesh.target.row(n) << 1e-7, -0.0;
  return mesh;
}

std::string written(const CompatibleMesh& mesh, const MeshProvenance& provenance = {}) {
  std::ostringstream out;
  write_compatible_mesh_json(out, mesh, provenance);
  return out.str();
}

CompatibleMesh read_text(const std::string& text, MeshProvenance* provenance = nullptr) {
  std::istringstream in(text);
  return read_compatible_mesh_json(in, "mesh.json", provenance);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("write_compatible_mesh_json: round trip is exact and re-writing is byte-identical") {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const CompatibleMesh mesh = fan_mesh(3 + static_cast<int>(seed) * 7, seed);
    const std::string text = written(mesh);
    const CompatibleMesh back = read_text(text);
    CHECK(back.num_input_vertices == mesh.num_input_vertices);
    CHECK(back.source == mesh.source);
    CHECK(back.target == mesh.target);
    CHECK(back.triangles == mesh.triangles);
    CHECK(back.boundary == mesh.boundary);
    CHECK(written(back) == text);
  }
}

TEST_CASE("write_compatible_mesh_json: provenance fields round-trip and are omitted when empty") {
  const CompatibleMesh mesh = fan_mesh(5, 1);
  MeshProvenance p;
  p.source_file = "shapes/a \"quoted\".png";
  p.source_image = "shapes/a \"quoted\".png";
  p.source_image_width = 128;
  p.source_image_height = 96;
  p.target_file = "b.json";
  const std::string text = written(mesh, p);
  MeshProvenance back;
  read_text(text, &back);
  CHECK(back.source_file == p.source_file);
  CHECK(back.source_image == p.source_image);
  CHECK(back.source_image_width == 128);
  CHECK(back.source_image_height == 96);
  CHECK(back.target_file == "b.json");
  CHECK(back.target_image.empty());
  CHECK(back.target_image_width == 0);
  CHECK(written(read_text(text), back) == text);
  CHECK(written(mesh).find("\"file\"") == std::string::npos);
}

TEST_CASE("write_compatible_mesh_json: fixed key order and layout") {
  CompatibleMesh mesh;
  mesh.num_input_vertices = 3;
  mesh.source.resize(3, 2);
  mesh.source << 0, 0, 1, 0, 0, 1;
  mesh.target = 2 * mesh.source;
  mesh.triangles.resize(1, 3);
  mesh.triangles << 0, 1, 2;
  mesh.boundary = {0, 1, 2};
  CHECK(written(mesh) == R"({
  "type": "compatible_mesh",
  "version": 1,
  "num_input_vertices": 3,
  "source": {
    "vertices": [
      [0, 0],
      [1, 0],
      [0, 1]
    ]
  },
  "target": {
    "vertices": [
      [0, 0],
      [2, 0],
      [0, 2]
    ]
  },
  "triangles": [
    [0, 1, 2]
  ],
  "boundary": [
    0, 1, 2
  ]
}
)");
}

TEST_CASE("write_compatible_mesh_json: refuses meshes it could not read back") {
  CompatibleMesh mesh = fan_mesh(4, 2);
  mesh.target(1, 1) = NAN;
  CHECK_THROWS_AS(written(mesh), InvalidInput);
  mesh = fan_mesh(4, 2);
  mesh.triangles(0, 2) = 5;
  CHECK_THROWS_AS(written(mesh), InvalidInput);
  mesh = fan_mesh(4, 2);
  mesh.target.conservativeResize(4, 2);
  CHECK_THROWS_AS(written(mesh), InvalidInput);
}

TEST_CASE("read_compatible_mesh_json: malformed input gives FormatError with the JSON path") {
  const std::string good = written(fan_mesh(4, 3));
  REQUIRE_NOTHROW(read_text(good));
  const std::string cases[][3] = {
      {"\"type\": \"compatible_mesh\"", "\"type\": \"polygon\"",
       "type: expected \"compatible_mesh\", got \"polygon\""},
      {"\"type\": \"compatible_mesh\",", "", "missing field \"type\""},
      {"\"version\": 1", "\"version\": 5", "version: unsupported version 5"},
      {"\"version\": 1,", "", "missing field \"version\""},
      {"\"num_input_vertices\": 4", "\"num_input_vertices\": 9",
       "num_input_vertices: 9 exceeds the number of vertices (5)"},
      {"\"num_input_vertices\": 4", "\"num_input_vertices\": 2.5",
       "num_input_vertices: expected an integer"},
      {"[0, 1, 4]", "[0, 1, 5]", "triangles[0][2]: integer 5 out of range [0, 4]"},
      {"[0, 1, 4]", "[0, -1, 4]", "triangles[0][1]: integer -1 out of range [0, 4]"},
      {"[0, 1, 4]", "[0, 1]", "triangles[0]: expected 3 elements, got 2"},
      {"\"triangles\"", "\"triangle\"", "missing field \"triangles\""},
      {"0, 1, 2, 3\n", "0, 1\n", "boundary: fewer than 3 vertices"},
      {"0, 1, 2, 3\n", "0, 1, 2, 7\n", "boundary[3]: integer 7 out of range [0, 4]"},
      {"\"source\": {", "\"source\": {\"image_size\": [0, 3],",
       "source.image_size[0]: integer 0 out of range"},
      {"\"target\": {\n    \"vertices\": [\n      [",
       "\"target\": {\n    \"vertices\": [\n      [0, \"1\"],\n      [",
       "target.vertices[0][1]: expected a number, got string"},
      {"\"target\": {\n    \"vertices\": [\n      [",
       "\"target\": {\n    \"vertices\": [\n      [0, 1],\n      [",
       "target.vertices: 6 vertices, but source.vertices has 5"},
      {"{", "[", "not valid JSON"},
  };
  for (const auto& [from, to, expected] : cases) {
    INFO(to);
    const std::string text = replaced(good, from, to);
    CHECK_THAT(test::format_error_message([&] { read_text(text); }),
               Catch::StartsWith("mesh.json: " + expected));
  }
}

TEST_CASE("compatible-mesh JSON with holes: version 2, exact round trip; version 1 without") {
  CompatibleMesh mesh = fan_mesh(20, 3);
  CHECK(written(mesh).find("\"version\": 1,") != std::string::npos);
  CHECK(written(mesh).find("\"holes\"") == std::string::npos);
  // The reader checks structure, not geometry: any in-range loops do for the round trip.
  mesh.holes = {{1, 2, 3}, {4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20}};
  const std::string text = written(mesh);
  CHECK(text.find("\"version\": 2,") != std::string::npos);
  CHECK(text.find("  \"holes\": [\n    [\n      1, 2, 3\n    ],\n    [\n      4, 5,") !=
        std::string::npos);
  const CompatibleMesh back = read_text(text);
  CHECK(back.holes == mesh.holes);
  CHECK(back.boundary == mesh.boundary);
  CHECK(written(back) == text);
}

TEST_CASE("compatible-mesh JSON with holes: malformed holes name the JSON path") {
  CompatibleMesh mesh = fan_mesh(8, 2);
  mesh.holes = {{5, 3, 1}};
  const std::string text = written(mesh);
  CHECK_THAT(test::format_error_message(
                 [&] { read_text(replaced(text, "\"version\": 2", "\"version\": 1")); }),
             Catch::Contains("holes: holes need \"version\": 2"));
  CHECK_THAT(test::format_error_message([&] { read_text(replaced(text, "5, 3, 1", "5, 3")); }),
             Catch::Contains("holes[0]: fewer than 3 vertices"));
  CHECK_THAT(test::format_error_message([&] { read_text(replaced(text, "5, 3, 1", "5, 3, 99")); }),
             Catch::Contains("holes[0][2]: integer 99 out of range"));
  mesh.holes = {{1, 2, 99}};
  CHECK_THROWS_AS(written(mesh), InvalidInput);
}

namespace {

KeyframeMesh three_shape_fan(int n) {
  const CompatibleMesh pair = fan_mesh(n, 5);
  KeyframeMesh k = KeyframeMesh::from_pair(pair);
  k.shapes.push_back(pair.target * 0.5);
  return k;
}

std::string written_keyframes(const KeyframeMesh& mesh,
                              const std::vector<ShapeProvenance>& provenance = {}) {
  std::ostringstream out;
  write_keyframe_mesh_json(out, mesh, provenance);
  return out.str();
}

KeyframeMesh read_keyframes(const std::string& text,
                            std::vector<ShapeProvenance>* provenance = nullptr) {
  std::istringstream in(text);
  return read_keyframe_mesh_json(in, "seq.json", provenance);
}

}  // namespace

TEST_CASE("keyframe mesh JSON: two shapes are written exactly as write_compatible_mesh_json") {
  const CompatibleMesh pair = fan_mesh(7, 3);
  const MeshProvenance p{"a.json", "b.png", "", "b.png", 0, 0, 64, 32};
  const std::vector<ShapeProvenance> sp = {{"a.json", "", 0, 0}, {"b.png", "b.png", 64, 32}};
  CHECK(written_keyframes(KeyframeMesh::from_pair(pair), sp) == written(pair, p));
  std::vector<ShapeProvenance> back;
  const KeyframeMesh k = read_keyframes(written(pair, p), &back);
  REQUIRE(k.shapes.size() == 2);
  CHECK(k.shapes[0] == pair.source);
  CHECK(k.shapes[1] == pair.target);
  REQUIRE(back.size() == 2);
  CHECK(back[1].image == "b.png");
  CHECK(back[1].image_width == 64);
}

TEST_CASE("keyframe mesh JSON: version 3, exact round trip and byte-identical re-writing") {
  const KeyframeMesh k = three_shape_fan(9);
  const std::vector<ShapeProvenance> sp = {{"a.json", "", 0, 0}, {}, {"c.png", "c.png", 8, 9}};
  const std::string text = written_keyframes(k, sp);
  CHECK(text.find("\"version\": 3") != std::string::npos);
  CHECK(text.find("\"source\"") == std::string::npos);
  std::vector<ShapeProvenance> back;
  const KeyframeMesh r = read_keyframes(text, &back);
  REQUIRE(r.shapes.size() == 3);
  for (std::size_t s = 0; s < 3; ++s) CHECK(r.shapes[s] == k.shapes[s]);
  CHECK(r.triangles == k.triangles);
  CHECK(r.boundary == k.boundary);
  CHECK(r.num_input_vertices == k.num_input_vertices);
  REQUIRE(back.size() == 3);
  CHECK(back[0].file == "a.json");
  CHECK(back[2].image_height == 9);
  CHECK(written_keyframes(r, back) == text);
}

TEST_CASE("keyframe mesh JSON: the two-shape reader refuses version 3 naming the tool") {
  const std::string text = written_keyframes(three_shape_fan(5));
  std::istringstream in(text);
  CHECK_THROWS_WITH(read_compatible_mesh_json(in, "seq.json", nullptr, "ct-eval"),
                    "seq.json: the mesh has 3 shapes: keyframe sequences are not supported by "
                    "ct-eval yet");
}

TEST_CASE("keyframe mesh JSON: malformed version 3 files name the JSON path") {
  const std::string text = written_keyframes(three_shape_fan(5));
  CHECK_THROWS_WITH(read_keyframes(replaced(text, "\"shapes\"", "\"shapez\"")),
                    Catch::Contains("missing"));
  CHECK_THROWS_WITH(read_keyframes(replaced(text, "\"version\": 3", "\"version\": 5")),
                    Catch::Contains("version"));
  // Drop the last vertex of the last shape: counts differ.
  const std::size_t last = text.rfind("\"vertices\"");
  std::string shorter = text;
  const std::size_t end = shorter.find("\n      ]", last);
  const std::size_t cut = shorter.rfind(",\n", end);
  shorter.erase(cut, end - cut);
  CHECK_THROWS_WITH(
      read_keyframes(shorter),
      Catch::Contains("shapes[2].vertices: 5 vertices, but shapes[0].vertices has 6"));
  std::ostringstream out;
  CHECK_THROWS_AS(write_keyframe_mesh_json(out, KeyframeMesh{}), InvalidInput);
  CHECK_THROWS_AS(write_keyframe_mesh_json(out, three_shape_fan(5), {{}, {}}), InvalidInput);
  CHECK(out.str().empty());
}

#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/compatible_triangulation_of_parts.h"

namespace {

// Two squares, the second with a square hole, as one mesh of two parts.
CompatibleMesh two_part_mesh() {
  Points2 a(4, 2), b(4, 2), h(4, 2);
  a << 0, 0, 1, 0, 1, 1, 0, 1;
  b << 2, 0, 5, 0, 5, 3, 2, 3;
  h << 3, 1, 3, 2, 4, 2, 4, 1;
  return morphkit::compatible_triangulation_of_parts({{a, {}}, {b, {h}}}, {{a, {}}, {b, {h}}});
}

}  // namespace

TEST_CASE("compatible-mesh JSON of several parts: version 4 components, exact round trip") {
  const CompatibleMesh mesh = two_part_mesh();
  REQUIRE(morphkit::check_compatible_mesh(mesh).ok);
  const std::string text = written(mesh);
  CHECK(text.find("\"version\": 4,") != std::string::npos);
  CHECK(text.find("\n  \"components\": [\n    {\n      \"boundary\": [") != std::string::npos);
  CHECK(text.find("\n  \"holes\"") == std::string::npos);  // part 0 has no hole
  const CompatibleMesh back = read_text(text);
  CHECK(back.boundary == mesh.boundary);
  CHECK(back.holes == mesh.holes);  // flattened: part 1's outer loop, then its hole
  CHECK(morphkit::check_compatible_mesh(back).ok);
  CHECK(written(back) == text);
}

TEST_CASE("compatible-mesh JSON of several parts: components only in version 4") {
  const std::string text = written(two_part_mesh());
  CHECK_THAT(test::format_error_message(
                 [&] { read_text(replaced(text, "\"version\": 4", "\"version\": 2")); }),
             Catch::Contains("components: components need \"version\": 4"));
  CHECK_THAT(test::format_error_message(
                 [&] { read_text(replaced(text, "\"components\"", "\"componentz\"")); }),
             Catch::Contains("missing field \"components\" (version 4)"));
  CHECK_THAT(test::format_error_message([&] {
               read_text(replaced(text, "\"components\": [\n    {\n      \"boundary\"",
                                  "\"components\": [\n    {\n      \"boundar\""));
             }),
             Catch::Contains("components[0]: missing field \"boundary\""));
}
