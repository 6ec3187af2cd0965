// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-refine/args.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::ct_refine::add_args;
using morphkit::tools::ct_refine::Args;

const std::string kMesh = MORPHKIT_TESTDATA_DIR "/ct-refine/l_notched.json";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("ct-refine", std::move(args), add_args);
}

// "" when `ct-refine args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("ct-refine", std::move(args), add_args),
                             "ct-refine", says);
}

}  // namespace

TEST_CASE("ct-refine args: defaults match the library defaults") {
  const Args a = parse({kMesh});
  const morphkit::CompatibleRefinementOptions library;
  CHECK(a.input == kMesh);
  CHECK(a.output == "-");
  CHECK(a.report.empty());
  CHECK(a.picture.empty());
  CHECK(a.refine.min_angle_deg == library.min_angle_deg);
  CHECK(a.refine.max_steiner == library.max_steiner);
  CHECK(a.refine.max_edge == library.max_edge);
  CHECK(a.refine.max_iterations == library.max_iterations);
  CHECK(a.refine.keep_boundary == library.keep_boundary);
  CHECK(a.refine.remesh == library.remesh);
  CHECK(a.refine.subdivisions == library.subdivisions);
}

TEST_CASE("ct-refine args: every option binds to its field") {
  const Args a = parse({kMesh,         "-o",
                        "r.json",      "--min-angle",
                        "25",          "--max-steiner",
                        "7",           "--max-edge",
                        "0.5",         "--max-iterations",
                        "9",           "--keep-boundary",
                        "--no-remesh", "--subdivisions",
                        "3",           "--report",
                        "-",           "--picture",
                        "p.png",       "-vv"});
  CHECK(a.output == "r.json");
  CHECK(a.refine.min_angle_deg == 25);
  CHECK(a.refine.max_steiner == 7);
  CHECK(a.refine.max_edge == 0.5);
  CHECK(a.refine.max_iterations == 9);
  CHECK(a.refine.keep_boundary);
  CHECK_FALSE(a.refine.remesh);
  CHECK(a.refine.subdivisions == 3);
  CHECK(a.report == "-");
  CHECK(a.picture == "p.png");
  CHECK(a.verbosity == 2);
}

TEST_CASE("ct-refine args: usage errors exit 2 with one line naming the option") {
  CHECK(usage({kMesh, "--min-angle", "75"}, "--min-angle") == "");
  CHECK(usage({kMesh, "--max-steiner", "-1"}, "--max-steiner") == "");
  CHECK(usage({kMesh, "--subdivisions", "9"}, "--subdivisions") == "");
  CHECK(usage({kMesh, "--frobnicate"}, "--frobnicate") == "");
  CHECK(usage({kMesh, "--report", "-"}, "-o, --report, --picture: at most one") == "");
  CHECK(usage({kMesh, "-o", "m.json", "--report", "-", "--picture", "-"}, "(stdout)") == "");
}
