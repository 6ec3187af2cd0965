// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_gp_model.h"

#include <sstream>

#include "core/posture/kinect_simulator.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/train_posture_model.h"
#include "formats/format_test_support.h"
#include "formats/small_posture_model.h"

using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

const PostureModel& small_model() { return test::small_posture_model(); }

std::string json(const PostureModel& m) { return test::gp_model_json(m); }

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("gp model: write -> read -> write is byte-identical", "[formats][posture]") {
  ScratchDir dir;
  const std::string text = json(small_model());
  test::write_file(dir.path("m.json"), text);
  const PostureModel back = read_gp_model_json(dir.path("m.json"));
  CHECK(json(back) == text);
  CHECK(back.reference == small_model().reference);
  const Skeleton k = small_model().reference;
  const JointStates s = JointStates::Constant(2);
  CHECK(back.correct_in_model_space(k, s) == small_model().correct_in_model_space(k, s));
}

TEST_CASE("gp model: the reader validates every shape", "[formats][posture]") {
  ScratchDir dir;
  const std::string text = json(small_model());
  const auto error = [&](const std::string& bad) {
    test::write_file(dir.path("m.json"), bad);
    return format_error_message([&] { read_gp_model_json(dir.path("m.json")); });
  };
  CHECK_THAT(error(replace(text, "\"posture_model\"", "\"mesh\"")),
             Catch::Contains("m.json: type"));
  CHECK_THAT(error(replace(text, "\"version\": 2", "\"version\": 3")),
             Catch::Contains("m.json: version: unsupported version 3"));
  CHECK_THAT(error(replace(text, "\"version\": 2", "\"version\": 1")),
             Catch::Contains("train it again with posture-train"));
  CHECK_THAT(error(replace(text, "\"regions\": 3", "\"regions\": 4")),
             Catch::Contains("models[0].regions"));
  CHECK_THAT(error(replace(text, "\"feature_dimension\": 14", "\"feature_dimension\": 12")),
             Catch::Contains("models[0].feature_dimension"));
  CHECK_THAT(error(replace(text, "\"theta0\": ", "\"theta0\": -")),
             Catch::Contains("theta0: must be > 0"));
  CHECK_THAT(error(replace(text, "\"Spine\", \"ShoulderCenter\"", "\"ShoulderCenter\", \"Spine\"")),
             Catch::Contains("joints[1]"));
  const std::size_t alpha = text.find("\"alpha\": [\n");
  const std::size_t row = text.find('[', alpha + 10), end = text.find(']', row);
  CHECK_THAT(error(text.substr(0, row) + "[1, 2" + text.substr(end)), Catch::Contains(".alpha[0]"));
  const std::size_t chol = text.find("\"cholesky\": [\n");
  const std::size_t crow = text.find('[', chol + 13), cend = text.find(']', crow);
  CHECK_THAT(error(text.substr(0, crow) + "[1, 2" + text.substr(cend)),
             Catch::Contains(".cholesky[0]"));
  CHECK_THAT(error("{"), Catch::Contains("not valid JSON"));
}
