// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_compatible_mesh_file.h"

#include <catch2/catch.hpp>
#include <sstream>
#include <string>

#include "formats/format_test_support.h"

using namespace morphkit;

namespace {

const std::string kData = std::string(MORPHKIT_TESTDATA_DIR) + "/ct-refine/";

}  // namespace

TEST_CASE("read_compatible_mesh_file: reads a valid mesh") {
  const auto mesh = read_compatible_mesh_file(kData + "l_notched.json");
  CHECK(mesh.num_input_vertices == 6);
  CHECK(mesh.triangles.rows() == 4);
  CHECK(mesh.source.rows() == mesh.target.rows());
}

TEST_CASE("read_compatible_mesh_file: write then read gives the mesh and its provenance") {
  test::ScratchDir dir;
  const CompatibleMesh mesh = read_compatible_mesh_file(kData + "comb_star.json");
  MeshProvenance provenance;
  provenance.source_file = "a.json", provenance.target_image = "b.png";
  provenance.target_image_width = 640, provenance.target_image_height = 480;
  std::ostringstream out;
  write_compatible_mesh_json(out, mesh, provenance);
  test::write_file(dir.path("m.json"), out.str());
  MeshProvenance back;
  const CompatibleMesh again = read_compatible_mesh_file(dir.path("m.json"), &back);
  CHECK(again.source == mesh.source);
  CHECK(again.target == mesh.target);
  CHECK(again.triangles == mesh.triangles);
  CHECK(again.boundary == mesh.boundary);
  CHECK(again.num_input_vertices == mesh.num_input_vertices);
  CHECK(back.source_file == "a.json");
  CHECK(back.target_image == "b.png");
  CHECK(back.target_image_width == 640);
  CHECK(back.target_image_height == 480);
}

TEST_CASE("read_compatible_mesh_file: refuses an invalid mesh naming the file") {
  for (const char* bad :
       {"flipped_triangle", "not_a_disk", "index_out_of_range", "mismatched_counts", "malformed"}) {
    const std::string file = kData + bad + ".json";
    INFO(file);
    CHECK_THAT(test::format_error_message([&] { read_compatible_mesh_file(file); }),
               Catch::StartsWith(file + ": "));
  }
  // Geometric problems carry the prefix; the reader's own (JSON structure) do not.
  CHECK_THAT(test::format_error_message(
                 [&] { read_compatible_mesh_file(kData + "flipped_triangle.json"); }),
             Catch::StartsWith(kData + "flipped_triangle.json: not a valid compatible mesh: "));
  CHECK_THAT(
      test::format_error_message([&] { read_compatible_mesh_file(kData + "not_a_disk.json"); }),
      Catch::StartsWith(kData + "not_a_disk.json: not a valid compatible mesh: "));
  CHECK_THAT(
      test::format_error_message([&] { read_compatible_mesh_file(kData + "malformed.json"); }),
      !Catch::Contains("not a valid compatible mesh"));
}

TEST_CASE("read_compatible_mesh_file: a missing or empty file is a FormatError naming it") {
  test::ScratchDir dir;
  CHECK_THAT(test::format_error_message([&] { read_compatible_mesh_file(dir.path("none.json")); }),
             Catch::StartsWith(dir.path("none.json") + ": cannot open"));
  test::write_file(dir.path("empty.json"), "");
  CHECK_THAT(test::format_error_message([&] { read_compatible_mesh_file(dir.path("empty.json")); }),
             Catch::StartsWith(dir.path("empty.json") + ": "));
}
