// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/skeleton-convert/args.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::skeleton_convert::add_args;
using morphkit::tools::skeleton_convert::Args;

const std::string kDir = MORPHKIT_TESTDATA_DIR "/skeleton-convert/";
const std::string kKinect2 = kDir + "kinect2.txt", kMap = kDir + "joint_map.json";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("skeleton-convert", std::move(args), add_args);
}

// "" when `skeleton-convert args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("skeleton-convert", std::move(args), add_args),
                             "skeleton-convert", says);
}

}  // namespace

TEST_CASE("skeleton-convert args: options bind to the reader's options") {
  const Args a = parse({kKinect2, "--from", "kinect2", "--joint-map", kMap, "-o", "s.csv"});
  CHECK(a.input == kKinect2);
  CHECK(a.output == "s.csv");
  CHECK(a.options.from == "kinect2");
  CHECK(a.options.joint_map == kMap);
  CHECK(a.options.rate == morphkit::KinectRecordingOptions{}.rate);
  const Args b = parse({"-", "--from", "utkinect", "--rate", "25"});
  CHECK(b.input == "-");
  CHECK(b.output == "-");
  CHECK(b.options.rate == 25);
}

TEST_CASE("skeleton-convert args: usage errors exit 2 with one line naming the option") {
  CHECK(usage({kKinect2}, "--from") == "");
  CHECK(usage({kKinect2, "--from", "kinect3"}, "--from") == "");
  CHECK(usage({kKinect2, "--from", "utkinect", "--joint-map", kMap}, "kinect2 and azure only") ==
        "");
  CHECK(usage({kKinect2, "--from", "kinect2", "--rate", "30"}, "carry their own times") == "");
  CHECK(usage({"-", "--from", "azure", "--joint-map", "-"},
              "IN, --joint-map: at most one of them can be - (stdin)") == "");
  CHECK(usage({"--from", "azure"}, "IN") == "");
}
