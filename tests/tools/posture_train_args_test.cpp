// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/posture-train/args.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::posture_train::add_args;
using morphkit::tools::posture_train::Args;

const std::string kKinect = MORPHKIT_TESTDATA_DIR "/posture/walk_kinect.csv";
const std::string kMocap = MORPHKIT_TESTDATA_DIR "/posture/walk_mocap.csv";
const std::string kList = MORPHKIT_TESTDATA_DIR "/posture/pairs.txt";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("posture-train", std::move(args), add_args);
}

// "" when `posture-train args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("posture-train", std::move(args), add_args),
                             "posture-train", says);
}

}  // namespace

TEST_CASE("posture-train args: defaults match the library defaults") {
  const Args a = parse({"--pair", kKinect, kMocap, "-o", "m.json"});
  const morphkit::PostureModelOptions library;
  CHECK(a.pairs == std::vector<std::string>{kKinect, kMocap});
  CHECK(a.output == "m.json");
  CHECK(a.model.mixture.regions == library.mixture.regions);
  CHECK(a.model.mixture.samples == library.mixture.samples);
  CHECK(a.model.mixture.nearest == library.mixture.nearest);
  CHECK(a.model.mixture.budget_kl == library.mixture.budget_kl);
  CHECK(a.model.mixture.seed == library.mixture.seed);
  CHECK(a.model.full == library.full);
}

TEST_CASE("posture-train args: options bind, pairs repeat, --seed reaches the mixture") {
  const Args a = parse({"--pair",    kKinect, kMocap,      "--pair",   "-",         kMocap,
                        "--list",    kList,   "-o",        "-",        "--regions", "4",
                        "--samples", "10",    "--nearest", "2",        "--budget",  "0.5",
                        "--seed",    "11",    "--full",    "--report", "r.json"});
  CHECK(a.pairs == std::vector<std::string>{kKinect, kMocap, "-", kMocap});
  CHECK(a.list == kList);
  CHECK(a.output == "-");
  CHECK(a.model.mixture.regions == 4);
  CHECK(a.model.mixture.samples == 10);
  CHECK(a.model.mixture.nearest == 2);
  CHECK(a.model.mixture.budget_kl == 0.5);
  CHECK(a.model.mixture.seed == 11);
  CHECK(a.model.full);
  CHECK(a.report == "r.json");
}

TEST_CASE("posture-train args: usage errors exit 2 with one line naming the option") {
  CHECK(usage({"-o", "m.json"}, "give at least one --pair or a --list") == "");
  CHECK(usage({"--pair", kKinect, kMocap}, "--output") == "");
  CHECK(usage({"--pair", "-", "-", "-o", "m.json"}, "--pair, --list: at most one of them") == "");
  CHECK(usage({"--pair", kKinect, kMocap, "--list", "-", "--pair", "-", kMocap, "-o", "m.json"},
              "(stdin)") == "");
  CHECK(usage({"--pair", kKinect, kMocap, "-o", "-", "--report", "-"},
              "-o, --report: at most one of them can be - (stdout)") == "");
  CHECK(usage({"--pair", kKinect, kMocap, "-o", "m.json", "--regions", "0"}, "--regions") == "");
}
