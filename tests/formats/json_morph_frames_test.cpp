// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_morph_frames.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/errors.h"
#include "formats/format_test_support.h"
#include "formats/random_morph.h"

using namespace morphkit;
using test::random_morph;

namespace {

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

TEST_CASE("json_morph_frames: keyframes round trip, absent without them, checked on reading") {
  MorphFrames m = random_morph(3, false);
  const std::string plain = written(m);
  CHECK(plain.find("keyframes") == std::string::npos);
  m.keyframes = {{0.0, m.source, {}}, {0.5, m.frames.front().vertices, {}}, {1.0, m.target, {}}};
  const std::string text = written(m);
  const MorphFrames back = reread(text);
  REQUIRE(back.keyframes.size() == 3);
  for (std::size_t j = 0; j < 3; ++j) {
    CHECK(back.keyframes[j].t == m.keyframes[j].t);
    CHECK(back.keyframes[j].vertices == m.keyframes[j].vertices);
  }
  CHECK(written(back) == text);
  nlohmann::json j = nlohmann::json::parse(text);
  j["keyframes"][1]["t"] = 1.5;
  CHECK_THROWS_WITH(reread(j.dump()), Catch::Contains("keyframes[1].t"));
  m.keyframes[1].t = -1;
  CHECK_THROWS_AS(written(m), InvalidInput);
}
