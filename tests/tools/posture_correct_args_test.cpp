// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/posture-correct/args.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::posture_correct::add_args;
using morphkit::tools::posture_correct::Args;
using morphkit::tools::posture_correct::Filter;

const std::string kModel = MORPHKIT_TESTDATA_DIR "/posture/walk_model.json";
const std::string kKinect = MORPHKIT_TESTDATA_DIR "/posture/walk_kinect.csv";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("posture-correct", std::move(args), add_args);
}

// "" when `posture-correct args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("posture-correct", std::move(args), add_args),
                             "posture-correct", says);
}

}  // namespace

TEST_CASE("posture-correct args: defaults match the library defaults") {
  const Args a = parse({kModel});
  const morphkit::PostureCorrectorOptions library;
  CHECK(a.model == kModel);
  CHECK(a.kinect == "-");
  CHECK(a.output == "-");
  CHECK(a.filter == Filter::kNone);
  CHECK(a.corrector.spatial == morphkit::SpatialPredictor::kGp);
  CHECK(a.corrector.weights.spatial == library.weights.spatial);
  CHECK(a.corrector.weights.temporal == library.weights.temporal);
  CHECK(a.corrector.weights.reliability == library.weights.reliability);
  CHECK(a.corrector.nearest == library.nearest);
  CHECK(a.corrector.temporal_damping == library.temporal_damping);
  CHECK(a.corrector.mixture_weights == library.mixture_weights);
  CHECK(a.corrector.precision_weights == library.precision_weights);
  CHECK(a.corrector.rigid_bones == library.rigid_bones);
  CHECK(a.corrector.subject_lengths == library.subject_lengths);
  CHECK(a.corrector.incremental == library.incremental);
  CHECK(a.corrector.fallback_novelty == library.fallback_novelty);
  CHECK_FALSE(a.streaming);
}

TEST_CASE("posture-correct args: --fallback-novelty and --streaming bind") {
  const Args a = parse({kModel, kKinect, "--fallback-novelty", "64", "--streaming"});
  CHECK(a.corrector.fallback_novelty == 64);
  CHECK(a.streaming);
  CHECK(usage({kModel, kKinect, "--fallback-novelty", "-1"}, "--fallback-novelty") == "");
}

TEST_CASE("posture-correct args: options bind, the flags invert their fields") {
  const Args a = parse({kModel, kKinect, "-o", "c.csv", "--method", "KNN", "--neighbours", "7",
                        "--thesis-weights", "--fixed-weights", "--stretchy-bones",
                        "--reference-output", "--incremental", "--save-model", "m.mkgp", "--report",
                        "r.json", "--with-reliability"});
  CHECK(a.kinect == kKinect);
  CHECK(a.output == "c.csv");
  CHECK(a.corrector.spatial == morphkit::SpatialPredictor::kNearestNeighbours);
  CHECK(a.corrector.neighbours == 7);
  CHECK(a.corrector.mixture_weights == morphkit::MixtureWeights::kSimilarity);
  CHECK_FALSE(a.corrector.precision_weights);
  CHECK_FALSE(a.corrector.rigid_bones);
  CHECK_FALSE(a.corrector.subject_lengths);
  CHECK(a.corrector.incremental);
  CHECK(a.save_model == "m.mkgp");
  CHECK(a.with_reliability);
}

TEST_CASE("posture-correct args: with a filter the one positional is the Kinect CSV") {
  const Args holt = parse({"--method", "holt", kKinect});
  CHECK(holt.filter == Filter::kHolt);
  CHECK(holt.model.empty());
  CHECK(holt.kinect == kKinect);
  const Args euro = parse({"--method", "one-euro", "--beta", "0.5"});
  CHECK(euro.filter == Filter::kOneEuro);
  CHECK(euro.kinect == "-");
  CHECK(euro.one_euro.beta == 0.5);
  CHECK(euro.corrector.output_filter.beta == 0.5);
}

TEST_CASE("posture-correct args: usage errors exit 2 with one line naming the option") {
  CHECK(usage({}, "MODEL: is required") == "");
  CHECK(usage({kModel, kKinect, "--method", "forest"}, "--method") == "");
  CHECK(usage({"-", "-"}, "MODEL, KINECT: at most one of them can be - (stdin)") == "");
  CHECK(usage({"--method", "holt", kModel, kKinect}, "takes no model") == "");
  CHECK(usage({"--method", "one-euro", kKinect, "--incremental"}, "--incremental") == "");
  CHECK(usage({kModel, kKinect, "--report", "-"}, "-o, --report, --save-model: at most") == "");
  CHECK(usage({kModel, kKinect, "--w-temporal", "-1"}, "--w-temporal") == "");
  CHECK(usage({kModel, kKinect, "--temporal-damping", "2"}, "--temporal-damping") == "");
}
