// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/posture-eval/args.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::posture_eval::add_args;
using morphkit::tools::posture_eval::Args;

const std::string kKinect = MORPHKIT_TESTDATA_DIR "/posture/walk_kinect.csv";
const std::string kMocap = MORPHKIT_TESTDATA_DIR "/posture/walk_mocap.csv";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("posture-eval", std::move(args), add_args);
}

// "" when `posture-eval args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("posture-eval", std::move(args), add_args),
                             "posture-eval", says);
}

}  // namespace

TEST_CASE("posture-eval args: files, then the truth; options bind") {
  const Args a = parse({kKinect, "-", kMocap, "--report", "r.json", "--plot", "p.png",
                        "--trajectory", "HandRight", "t.png", "-v"});
  CHECK(a.files == std::vector<std::string>{kKinect, "-", kMocap});
  CHECK(a.report == "r.json");
  CHECK(a.plot == "p.png");
  CHECK(a.trajectory == std::vector<std::string>{"HandRight", "t.png"});
  CHECK_FALSE(a.no_truth);
  CHECK(a.verbosity == 1);
  const Args b = parse({kKinect, "--no-truth"});
  CHECK(b.no_truth);
  CHECK(b.files == std::vector<std::string>{kKinect});
}

TEST_CASE("posture-eval args: usage errors exit 2 with one line naming the option") {
  CHECK(usage({kMocap}, "needs an input and the truth") == "");
  CHECK(usage({}, "FILES") == "");
  CHECK(usage({kKinect, "--no-truth", "--plot", "p.png"}, "--no-truth") == "");
  CHECK(usage({kKinect, kMocap, "--trajectory", "Tail", "t.png"}, "unknown joint 'Tail'") == "");
  CHECK(usage({"-", "-", kMocap}, "FILES: at most one of them can be - (stdin)") == "");
  CHECK(usage({kKinect, kMocap, "--report", "-"}, "stdout holds the table") == "");
  CHECK(usage({kKinect, kMocap, "--trajectory", "HandRight", "-"}, "stdout holds the table") == "");
}
