// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-triangulate/args.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "formats/format_error.h"
#include "tools/tool_test_argv.h"

namespace {

using morphkit::tools::ct_triangulate::add_args;
using morphkit::tools::ct_triangulate::Args;

const std::string kSquare = MORPHKIT_TESTDATA_DIR "/polygons/square.json";
const std::string kQuad = MORPHKIT_TESTDATA_DIR "/polygons/quad.json";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("ct-triangulate", std::move(args), add_args);
}

// "" when `ct-triangulate args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("ct-triangulate", std::move(args), add_args),
                             "ct-triangulate", says);
}

}  // namespace

TEST_CASE("ct-triangulate args: defaults match the library defaults") {
  const Args a = parse({kSquare, kQuad});
  CHECK(a.source == kSquare);
  CHECK(a.target == kQuad);
  CHECK(a.output == "-");
  CHECK(a.vertices == 0);
  CHECK(a.silhouette.simplify_tolerance == morphkit::SilhouetteOptions{}.simplify_tolerance);
  CHECK(a.silhouette.threshold == morphkit::SilhouetteOptions{}.threshold);
  CHECK(a.silhouette.min_area == morphkit::SilhouetteOptions{}.min_area);
  CHECK_FALSE(a.check);
  CHECK(a.verbosity == 0);
}

TEST_CASE("ct-triangulate args: every option binds to its field") {
  const Args a = parse({kSquare,     kQuad,         "-o",         "m.json",    "--obj",
                        "p",         "--report",    "r.json",     "--picture", "m.png",
                        "--anchors", kSquare,       "--vertices", "64",        "--simplify",
                        "0.5",       "--threshold", "100",        "--check",   "-vv"});
  CHECK(a.output == "m.json");
  CHECK(a.obj_prefix == "p");
  CHECK(a.report == "r.json");
  CHECK(a.picture == "m.png");
  CHECK(a.anchors == kSquare);
  CHECK(a.vertices == 64);
  CHECK(a.silhouette.simplify_tolerance == 0.5);
  CHECK(a.silhouette.threshold == 100);
  CHECK(a.check);
  CHECK(a.verbosity == 2);
}

TEST_CASE("ct-triangulate args: --min-area binds, negative is a usage error") {
  CHECK(parse({kSquare, kQuad, "--min-area", "2.5"}).silhouette.min_area == 2.5);
  CHECK(parse({kSquare, kQuad, "--min-area", "0"}).silhouette.min_area == 0.0);
  CHECK_THROWS_AS(parse({kSquare, kQuad, "--min-area", "-1"}), CLI::ValidationError);
}

TEST_CASE("ct-triangulate args: one input may be stdin, not both") {
  CHECK(parse({"-", kQuad}).source == "-");
  CHECK_THROWS_AS(parse({"-", "-"}), CLI::ValidationError);
}

TEST_CASE("ct-triangulate args: ranges are usage errors") {
  CHECK_THROWS_AS(parse({kSquare, kQuad, "--vertices", "2"}), CLI::ValidationError);
  CHECK_THROWS_AS(parse({kSquare, kQuad, "--threshold", "256"}), CLI::ValidationError);
  CHECK_THROWS_AS(parse({kSquare, kQuad, "--simplify", "-1"}), CLI::ValidationError);
  CHECK_THROWS_AS(parse({kSquare}), CLI::RequiredError);
}

TEST_CASE("ct-triangulate args: a missing input file is an input error") {
  CHECK_THROWS_AS(parse({kSquare, "/no/such/file.json"}), morphkit::FormatError);
}

TEST_CASE("ct-triangulate args: usage errors exit 2 with one line naming the options") {
  CHECK(usage({"-", "-"},
              "SOURCE, TARGET, --anchors, --source-image, --target-image: at most one of them "
              "can be - (stdin)") == "");
  CHECK(usage({kSquare, "-", "--anchors", "-"}, "(stdin)") == "");
  CHECK(usage({kSquare, kQuad, "--report", "-"}, "-o, --report, --picture: at most one") == "");
  CHECK(usage({kSquare, kQuad, "--match", "nearest"}, "--match") == "");
  CHECK(usage({kSquare}, "TARGET") == "");
}

TEST_CASE("ct-triangulate args: OBJ frame and textures") {
  const std::string s = MORPHKIT_TESTDATA_DIR "/silhouettes/";
  CHECK_FALSE(parse({kSquare, kQuad}).pixel_frame);
  const Args a = parse({kSquare, kQuad, "--obj", "out/", "--pixel-frame", "--source-image",
                        s + "human_texture.png", "--image-frame", "128x128"});
  CHECK(a.pixel_frame);
  CHECK(a.source_image == s + "human_texture.png");
  CHECK(a.target_image.empty());
  CHECK(a.image_frame == "128x128");
  CHECK(usage({kSquare, kQuad, "--target-image", s + "airplane_texture.png"}, "needs --obj") == "");
}

TEST_CASE("ct-triangulate args: MORE shapes make a keyframe sequence; pair-only outputs refused") {
  const Args a = parse({kSquare, kQuad, kSquare, kQuad});
  CHECK(a.more == std::vector<std::string>{kSquare, kQuad});
  CHECK(parse({kSquare, kQuad}).more.empty());
  CHECK(usage({kSquare, kQuad, kSquare, "--obj", "out/m"}, "--obj: needs exactly two shapes") ==
        "");
  CHECK(usage({kSquare, kQuad, kSquare, "--picture", "m.png"}, "--picture") == "");
  CHECK(usage({"-", kQuad, "-"}, "-") == "");
}
