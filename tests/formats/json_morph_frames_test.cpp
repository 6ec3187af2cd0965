// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_morph_frames.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/errors.h"
#include "formats/format_test_support.h"
#include "formats/gltf_morph.h"
#include "formats/obj_sequence.h"
#include "formats/rotation_picture.h"

using namespace morphkit;

namespace {

MorphFrames random_morph(unsigned seed, bool optional_fields) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  MorphFrames m;
  const int n = 6;
  m.source.resize(n, 2);
  m.target.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    m.source.row(i) << u(rng), u(rng) * 1e-9;
    m.target.row(i) << u(rng) / 3, -0.0;
  }
  m.triangles.resize(4, 3);
  m.triangles << 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5;
  for (double t : {0.0, 0.1, 1.0 / 3, 1.0}) {
    MorphFrame f{t, (1 - t) * m.source + t * m.target, {}};
    if (optional_fields) f.rotations = Eigen::VectorXd::Constant(4, t * 4.1);
    m.frames.push_back(f);
  }
  if (optional_fields) m.layers.depth = Eigen::VectorXd::LinSpaced(4, 0, 1);
  return m;
}

std::string written(const MorphFrames& m) {
  std::ostringstream out;
  write_morph_frames_json(out, m);
  return out.str();
}

MorphFrames reread(const std::string& text) {
  std::istringstream in(text);
  return read_morph_frames_json(in, "frames.json");
}

}  // namespace

TEST_CASE("json_morph_frames: round trip is exact, with and without the optional fields") {
  for (unsigned seed = 0; seed < 20; ++seed) {
    for (bool optional_fields : {false, true}) {
      const MorphFrames m = random_morph(seed, optional_fields);
      const std::string text = written(m);
      const MorphFrames back = reread(text);
      CHECK(back.triangles == m.triangles);
      CHECK(back.source == m.source);
      CHECK(back.target == m.target);
      CHECK(back.layers.depth == m.layers.depth);
      REQUIRE(back.frames.size() == m.frames.size());
      for (std::size_t i = 0; i < m.frames.size(); ++i) {
        CHECK(back.frames[i].t == m.frames[i].t);
        CHECK(back.frames[i].vertices == m.frames[i].vertices);
        CHECK(back.frames[i].rotations == m.frames[i].rotations);
      }
      CHECK(written(back) == text);  // deterministic bytes
    }
  }
}

TEST_CASE("json_morph_frames: fixed field names and order") {
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(written(random_morph(1, true)));
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"type", "version", "triangles", "depth", "source",
                                         "target", "frames"});
  CHECK(j["type"] == "morph_frames");
  CHECK(j["version"] == 1);
  CHECK(j["frames"][1].contains("rotations"));
  const nlohmann::json plain = nlohmann::json::parse(written(random_morph(1, false)));
  CHECK_FALSE(plain.contains("depth"));
  CHECK_FALSE(plain["frames"][0].contains("rotations"));
}

TEST_CASE("json_morph_frames: the reader names the JSON path of the problem") {
  const std::string good = written(random_morph(2, true));
  nlohmann::json j = nlohmann::json::parse(good);
  const auto message = [](const nlohmann::json& bad) {
    return test::format_error_message([&] { reread(bad.dump()); });
  };
  nlohmann::json bad = j;
  bad["frames"][2]["vertices"].erase(0);
  CHECK_THAT(message(bad), Catch::Contains("frames[2].vertices: 5 vertices"));
  bad = j;
  bad["frames"][1]["t"] = 1.5;
  CHECK_THAT(message(bad), Catch::Contains("frames[1].t"));
  bad = j;
  bad["type"] = "compatible_mesh";
  CHECK_THAT(message(bad), Catch::Contains("type"));
  bad = j;
  bad["triangles"][0][1] = 6;
  CHECK_THAT(message(bad), Catch::Contains("triangles[0][1]"));
  bad = j;
  bad["depth"].erase(0);
  CHECK_THAT(message(bad), Catch::Contains("depth"));
  bad = j;
  bad["frames"][0]["rotations"] = {1, 2};
  CHECK_THAT(message(bad), Catch::Contains("frames[0].rotations"));
  CHECK_THAT(test::format_error_message([&] { reread("{"); }), Catch::Contains("frames.json"));
}

TEST_CASE("json_morph_frames: the writer refuses what the reader would refuse") {
  MorphFrames m = random_morph(3, false);
  m.frames[1].t = -0.5;
  std::ostringstream out;
  CHECK_THROWS_AS(write_morph_frames_json(out, m), InvalidInput);
  m = random_morph(3, false);
  m.frames[0].vertices(0, 0) = NAN;
  CHECK_THROWS_AS(write_morph_frames_json(out, m), InvalidInput);
  m = random_morph(3, true);
  m.frames[0].rotations.resize(2);
  CHECK_THROWS_AS(write_morph_frames_json(out, m), InvalidInput);
}

TEST_CASE("write_obj_sequence: one numbered OBJ per frame, folder created") {
  test::ScratchDir dir;
  const MorphFrames m = random_morph(4, false);
  write_obj_sequence(dir.path("seq/deeper"), m);
  const std::string first = test::read_file(dir.path("seq/deeper/frame_0000.obj"));
  CHECK_THAT(first, Catch::StartsWith("# morphkit: 6 vertices, 4 triangles"));
  CHECK_FALSE(test::read_file(dir.path("seq/deeper/frame_0003.obj")).empty());
  CHECK(test::read_file(dir.path("seq/deeper/frame_0004.obj")).empty());
}

TEST_CASE("write_gltf_morph: .gltf is JSON with an embedded buffer, .glb is binary") {
  test::ScratchDir dir;
  const MorphFrames m = random_morph(5, false);
  write_gltf_morph(dir.path("m.gltf"), m);
  const nlohmann::json j = nlohmann::json::parse(test::read_file(dir.path("m.gltf")));
  CHECK(j["asset"]["version"] == "2.0");
  CHECK(j["meshes"][0]["primitives"][0]["targets"].size() == m.frames.size());
  CHECK(j["meshes"][0]["primitives"][0]["attributes"].contains("TEXCOORD_0"));
  CHECK(j["animations"][0]["channels"][0]["target"]["path"] == "weights");
  CHECK_THAT(j["buffers"][0]["uri"].get<std::string>(),
             Catch::StartsWith("data:application/octet-stream;base64,"));
  write_gltf_morph(dir.path("m.glb"), m);
  CHECK(test::read_file(dir.path("m.glb")).substr(0, 4) == "glTF");
  MorphFrames empty = m;
  empty.frames.clear();
  CHECK_THROWS_AS(write_gltf_morph(dir.path("e.glb"), empty), InvalidInput);
}

TEST_CASE("write_rotation_picture: a PNG strip, bad options refused") {
  test::ScratchDir dir;
  const MorphFrames m = random_morph(6, true);
  write_rotation_picture(dir.path("r.png"), m);
  CHECK(test::read_file(dir.path("r.png")).substr(1, 3) == "PNG");
  RotationPictureOptions o;
  o.panels = 1;
  CHECK_THROWS_AS(write_rotation_picture(dir.path("bad.png"), m, o), InvalidInput);
  MorphFrames empty = m;
  empty.frames.clear();
  CHECK_THROWS_AS(write_rotation_picture(dir.path("bad.png"), empty), InvalidInput);
  CHECK(dir.entries() == std::vector<std::string>{"r.png"});
}
