// SPDX-License-Identifier: GPL-3.0-or-later
// posture-eval's outputs: the evaluation JSON and the line chart PNG.
#include <catch2/catch.hpp>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "formats/format_test_support.h"
#include "formats/json_posture_evaluation.h"
#include "formats/line_chart_picture.h"

using namespace morphkit;

TEST_CASE("posture evaluation json: cm values in a fixed layout", "[formats][posture]") {
  std::vector<Skeleton> a(3, Skeleton::Zero()), b(3, Skeleton::Zero());
  b[1].row(4) << 0.2, 0, 0;  // 20 cm on one joint of one frame
  const std::vector<EvaluatedPostures> inputs = {{"a.csv", posture_error_profile(a, b)},
                                                 {"b.csv", posture_error_profile(b, b)}};
  std::ostringstream o;
  write_posture_evaluation_json(o, "truth.csv", inputs);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(o.str());
  CHECK(j["type"] == "posture_evaluation");
  CHECK(j["frames"] == 3);
  CHECK(j["inputs"][0]["error_cm"] == Approx(20.0 / 60).margin(1e-4));
  CHECK(j["inputs"][0]["joints_cm"]["ShoulderLeft"] == Approx(20.0 / 3).margin(1e-4));
  CHECK(j["inputs"][0]["frames_cm"][1] == 1.0);
  CHECK(j["inputs"][1]["error_cm"] == 0);
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"type", "version", "truth", "frames", "inputs"});
  std::ostringstream again;
  write_posture_evaluation_json(again, "truth.csv", inputs);
  CHECK(again.str() == o.str());
}

TEST_CASE("line chart picture: a PNG of the requested size, bad series refused",
          "[formats][posture]") {
  test::ScratchDir scratch;
  const std::string path = scratch.path("chart.png");
  LineChartOptions o;
  o.width = 500, o.height = 300, o.title = "error";
  write_line_chart_picture(path, {{"a", {1, 2, 3}}, {"truth", {2, 2, 2}, true}}, o);
  const std::string png = test::read_file(path);
  REQUIRE(png.size() > 24);
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  const auto u32 = [&](std::size_t at) {
    int v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(png[at + k]);
    return v;
  };
  CHECK(u32(16) == 500);
  CHECK(u32(20) == 300);
  CHECK_THROWS_AS(write_line_chart_picture(path, {}), InvalidInput);
  CHECK_THROWS_AS(write_line_chart_picture(path, {{"empty", {}}}), InvalidInput);
  CHECK_THROWS_AS(write_line_chart_picture(path, {{"nan", {1, NAN}}}), InvalidInput);
  o.width = 10;
  CHECK_THROWS_AS(write_line_chart_picture(path, {{"a", {1}}}, o), InvalidInput);
}
