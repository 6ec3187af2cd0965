// SPDX-License-Identifier: GPL-3.0-or-later
// read_compatible_mesh_file(), write_mesh_evaluation_json() and write_histogram_picture().
#include <algorithm>
#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/triangulation/mesh_evaluation.h"
#include "format_test_support.h"
#include "formats/format_error.h"
#include "formats/histogram_picture.h"
#include "formats/json_mesh_evaluation.h"
#include "formats/read_compatible_mesh_file.h"

namespace {

const std::string kData = std::string(MORPHKIT_TESTDATA_DIR) + "/ct-refine/";

TEST_CASE("read_compatible_mesh_file: reads a valid mesh") {
  const auto mesh = morphkit::read_compatible_mesh_file(kData + "l_notched.json");
  CHECK(mesh.num_input_vertices == 6);
  CHECK(mesh.triangles.rows() == 4);
}

TEST_CASE("read_compatible_mesh_file: refuses an invalid mesh naming the file") {
  for (const char* bad : {"flipped_triangle", "not_a_disk", "index_out_of_range",
                          "mismatched_counts", "malformed"}) {
    const std::string file = kData + bad + ".json";
    INFO(file);
    try {
      morphkit::read_compatible_mesh_file(file);
      FAIL("no FormatError");
    } catch (const morphkit::FormatError& e) {
      CHECK(std::string(e.what()).find(file) == 0);
    }
  }
}

TEST_CASE("json_mesh_evaluation: keys in order, deterministic, histogram included") {
  const auto e = morphkit::evaluate_mesh(morphkit::read_compatible_mesh_file(kData + "comb_star.json"));
  std::ostringstream a, b;
  morphkit::write_mesh_evaluation_json(a, e, "comb_star.json");
  morphkit::write_mesh_evaluation_json(b, e, "comb_star.json");
  CHECK(a.str() == b.str());
  const std::string text = a.str();
  CHECK(text.find("\"type\": \"mesh_evaluation\"") < text.find("\"vertices\""));
  CHECK(text.find("\"counts\"") != std::string::npos);
  const auto metrics = morphkit::mesh_evaluation_metrics(e);
  CHECK(metrics.front().first == "vertices");
  bool found = false;
  for (const auto& [key, value] : metrics)
    if (key == "min_angle") {
      found = true;
      CHECK(value == std::min(e.source.angles.min_angle, e.target.angles.min_angle));
    }
  CHECK(found);
}

TEST_CASE("histogram_picture: writes a PNG, refuses an empty histogram") {
  morphkit::test::ScratchDir dir;
  morphkit::Distribution d;
  d.bin_width = 0.1;
  d.counts = {1, 5, 3, 0, 2};
  d.mean = 0.2;
  d.p90 = 0.4;
  morphkit::write_histogram_picture(dir.path("h.png"), d);
  const std::string png = morphkit::test::read_file(dir.path("h.png"));
  CHECK(png.substr(1, 3) == "PNG");
  d.counts.clear();
  CHECK_THROWS_AS(morphkit::write_histogram_picture(dir.path("x.png"), d), morphkit::InvalidInput);
}

}  // namespace
