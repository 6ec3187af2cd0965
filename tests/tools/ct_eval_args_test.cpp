// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-eval/args.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "tools/ct-eval/requirements.h"
#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::ct_eval::add_args;
using morphkit::tools::ct_eval::Args;
using morphkit::tools::ct_eval::failed_requirements;
using morphkit::tools::ct_eval::parse_requirement;
using morphkit::tools::ct_eval::Requirement;

const std::string kMesh = MORPHKIT_TESTDATA_DIR "/ct-refine/l_notched.json";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("ct-eval", std::move(args), add_args);
}

// "" when `ct-eval args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("ct-eval", std::move(args), add_args), "ct-eval",
                             says);
}

}  // namespace

TEST_CASE("ct-eval args: defaults match the library defaults") {
  const Args a = parse({kMesh});
  CHECK(a.input == kMesh);
  CHECK(a.output == "-");
  CHECK(a.require.empty());
  CHECK(a.color_by == "angle");
  CHECK(a.evaluation.histogram_bins == morphkit::MeshEvaluationOptions{}.histogram_bins);
  CHECK(a.evaluation.histogram_max == morphkit::MeshEvaluationOptions{}.histogram_max);
  CHECK_FALSE(a.per_triangle);
  CHECK_FALSE(a.modulus_bound);
  CHECK(parse({}).input == "-");
}

TEST_CASE("ct-eval args: every option binds to its field") {
  const Args a =
      parse({kMesh,        "-o",          "e.json",         "--require",       "min_angle>=15",
             "--require",  "steiner<=40", "--picture",      "p.png",           "--color-by",
             "distortion", "--histogram", "h.png",          "--bins",          "7",
             "--e-max",    "2.5",         "--per-triangle", "--modulus-bound", "-v"});
  CHECK(a.output == "e.json");
  CHECK(a.require == std::vector<std::string>{"min_angle>=15", "steiner<=40"});
  CHECK(a.picture == "p.png");
  CHECK(a.color_by == "distortion");
  CHECK(a.histogram == "h.png");
  CHECK(a.evaluation.histogram_bins == 7);
  CHECK(a.evaluation.histogram_max == 2.5);
  CHECK(a.per_triangle);
  CHECK(a.modulus_bound);
  CHECK(a.verbosity == 1);
}

TEST_CASE("ct-eval args: usage errors exit 2 with one line naming the option") {
  CHECK(usage({kMesh, "--color-by", "area"}, "--color-by") == "");
  CHECK(usage({kMesh, "--require", "min_angle=15"}, "use == for equality") == "");
  CHECK(usage({kMesh, "--require", "sharpness>=1"}, "unknown key 'sharpness'") == "");
  CHECK(usage({kMesh, "--require", "min_angle>=fifteen"}, "is not a number") == "");
  CHECK(usage({kMesh, "--bins", "0"}, "--bins") == "");
  CHECK(usage({kMesh, "--histogram", "-"}, "-o, --picture, --histogram: at most one") == "");
}

TEST_CASE("ct-eval requirements: parsed with spaces, steiner as steiner_points") {
  Requirement r;
  REQUIRE(parse_requirement(" min_angle >= 15 ", r).empty());
  CHECK(r.text == "min_angle>=15");
  CHECK(r.key == "min_angle");
  CHECK(r.op == ">=");
  CHECK(r.value == 15);
  REQUIRE(parse_requirement("steiner<3", r).empty());
  CHECK(r.key == "steiner_points");
  CHECK(r.op == "<");
  CHECK(r.value == 3);
  CHECK_FALSE(parse_requirement(">=3", r).empty());
  CHECK_FALSE(parse_requirement("min_angle", r).empty());
}

TEST_CASE("ct-eval requirements: each operator fails exactly when its comparison is false") {
  const std::vector<std::pair<std::string, double>> metrics = {{"min_angle", 12.5}};
  const std::vector<std::pair<std::string, bool>> cases = {
      {"min_angle>=12.5", true}, {"min_angle>12.5", false}, {"min_angle<=12.5", true},
      {"min_angle<12.5", false}, {"min_angle==12.5", true}, {"min_angle>=13", false},
      {"min_angle<13", true}};
  for (const auto& [text, holds] : cases) {
    INFO(text);
    Requirement r;
    REQUIRE(parse_requirement(text, r).empty());
    const std::vector<std::string> failed = failed_requirements({r}, metrics);
    CHECK(failed.empty() == holds);
    if (!holds) CHECK(failed[0] == text + " (min_angle is 12.5)");
  }
}
