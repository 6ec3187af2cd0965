// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/morph-render/args.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "tools/morph-render/sheet_layout.h"
#include "tools/tool_test_argv.h"

namespace {

using morphkit::Rgba8;
using morphkit::tools::morph_render::add_args;
using morphkit::tools::morph_render::Args;
using morphkit::tools::morph_render::parse_color;
using morphkit::tools::morph_render::sheet_layout;

const std::string kDir = MORPHKIT_TESTDATA_DIR "/morph-render/";
const std::string kFrames = kDir + "human_airplane_frames.json";
const std::string kSource = kDir + "source_64.png", kTarget = kDir + "target_64.png";
const std::string kPoints = MORPHKIT_TESTDATA_DIR "/polygons/square.json";

Args parse(std::vector<std::string> args) {
  return morphkit::test::parse_tool_args<Args>("morph-render", std::move(args), add_args);
}

// "" when `morph-render args...` is a usage error (exit 2, one stderr line) that says `says`.
std::string usage(std::vector<std::string> args, const std::string& says) {
  using namespace morphkit::test;
  return usage_error_problem(run_tool_args<Args>("morph-render", std::move(args), add_args),
                             "morph-render", says);
}

}  // namespace

TEST_CASE("morph-render args: defaults") {
  const Args a = parse({kFrames, "--sheet", "s.png"});
  CHECK(a.frames == kFrames);
  CHECK(a.sheet == "s.png");
  CHECK(a.output.empty());
  CHECK(a.sheet_frames == 9);
  CHECK(a.sheet_columns == 0);
  CHECK(a.sheet_cell == 256);
  CHECK(a.fps == 12);
  CHECK(a.threads == 2);
  CHECK(a.png_level == 1);
  CHECK_FALSE(a.render.opaque);
  CHECK(a.warp.empty());
  CHECK(a.warp_frames == 30);
}

TEST_CASE("morph-render args: options bind, colours and the view box are parsed") {
  const Args a = parse({kFrames, "-o", "f_%04d.png", "--color-by", "rotation", "--background",
                        "#102030", "--color", "10,20,30", "--view", "0,1,2,3", "--size", "64x32",
                        "--wireframe", "-j", "3", "--png-level", "9"});
  CHECK(a.output == "f_%04d.png");
  CHECK(a.color_by == "rotation");
  CHECK(a.render.opaque);
  CHECK(a.render.background == Rgba8{16, 32, 48, 255});
  CHECK(a.render.color == Rgba8{10, 20, 30, 255});
  CHECK(a.render.view.x0 == 0);
  CHECK(a.render.view.y0 == 1);
  CHECK(a.render.view.x1 == 2);
  CHECK(a.render.view.y1 == 3);
  CHECK(a.size == "64x32");
  CHECK(a.render.wireframe);
  CHECK(a.threads == 3);
  CHECK(a.png_level == 9);
}

TEST_CASE("morph-render args: colours") {
  CHECK(parse_color("grey") == Rgba8{128, 128, 128, 255});
  CHECK(parse_color("#ff000080") == Rgba8{255, 0, 0, 128});
  CHECK(parse_color("0,255,7") == Rgba8{0, 255, 7, 255});
  for (const char* bad : {"pink", "#ff00", "256,0,0", "1,2", "#gg0000", "1,2,3,4"}) {
    INFO(bad);
    CHECK_THROWS_AS(parse_color(bad), CLI::ValidationError);
  }
}

TEST_CASE("morph-render args: usage errors exit 2 with one line naming the option") {
  CHECK(usage({kFrames}, "give at least one output") == "");
  CHECK(usage({kFrames, "-o", "-"}, "frames cannot go to stdout") == "");
  CHECK(usage({kFrames, "--sheet", "-", "--video", "-"}, "--sheet, --video: at most one") == "");
  CHECK(usage({"-", "--source-image", "-", "--sheet", "s.png"},
              "at most one of them can be - (stdin)") == "");
  CHECK(usage({kFrames, "--sheet", "s.png", "--view", "3,0,1,1"}, "--view") == "");
  CHECK(usage({kFrames, "--sheet", "s.png", "--size", "12"}, "--size") == "");
  CHECK(usage({kFrames, "--sheet", "s.png", "--background", "pink"}, "--background") == "");
  CHECK(usage({kFrames, "--sheet", "s.png", "--source-image", kSource, "--color-by", "rotation"},
              "not with --source-image") == "");
  CHECK(usage({kFrames, "--sheet", "s.png", "--points", kPoints}, "only with --warp") == "");
  CHECK(usage({"--warp", "mls-rigid", "--points", kPoints, "--sheet", "s.png"},
              "needs --source-image and --target-image") == "");
  CHECK(usage({"--warp", "beier-neely", "--source-image", kSource, "--target-image", kTarget,
               "--sheet", "s.png"},
              "needs --lines") == "");
  CHECK(usage({kFrames, "--warp", "mls-rigid", "--source-image", kSource, "--target-image", kTarget,
               "--points", kPoints, "--sheet", "s.png"},
              "FRAMES: not with --warp") == "");
}

TEST_CASE("morph-render args: --warp reads both images, even from stdin") {
  const Args a = parse({"--warp", "mls-similar", "--source-image", "-", "--target-image", kTarget,
                        "--points", kPoints, "--sheet", "s.png"});
  CHECK(a.warp_options.method == morphkit::WarpMethod::mls);
  CHECK(a.warp_options.mls.variant == morphkit::MlsVariant::similarity);
}

TEST_CASE("morph-render sheet layout: frames picked evenly, first and last included") {
  Args a;
  for (int n : {1, 2, 5, 9, 10, 48}) {
    for (int k : {1, 2, 3, 8, 9, 100}) {
      a.sheet_frames = k;
      const auto layout = sheet_layout(a, n);
      INFO("n " << n << ", k " << k);
      REQUIRE(static_cast<int>(layout.frames.size()) == std::min(k, n));
      CHECK(layout.frames.front() == 0);
      if (layout.frames.size() > 1) CHECK(layout.frames.back() == n - 1);
      for (std::size_t j = 1; j < layout.frames.size(); ++j) {
        CHECK(layout.frames[j] > layout.frames[j - 1]);
      }
      const int shown = static_cast<int>(layout.frames.size());
      CHECK(layout.columns * layout.columns >= shown);
      CHECK((layout.columns - 1) * (layout.columns - 1) < shown);
    }
  }
  a.sheet_frames = 8, a.sheet_columns = 4;
  CHECK(sheet_layout(a, 48).columns == 4);
}
