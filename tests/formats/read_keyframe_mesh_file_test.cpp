// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_keyframe_mesh_file.h"

#include <catch2/catch.hpp>
#include <string>

#include "formats/format_error.h"
#include "formats/read_compatible_mesh_file.h"

using namespace morphkit;

namespace {

const std::string kData = MORPHKIT_TESTDATA_DIR;

}  // namespace

TEST_CASE("read_keyframe_mesh_file: a pair as read_compatible_mesh_file, K = 3 as its shapes",
          "[formats][keyframe]") {
  const std::string pair_file = kData + "/arap-interp/human_airplane.json";
  MeshProvenance p;
  const KeyframeMesh two = read_keyframe_mesh_file(pair_file, &p);
  const CompatibleMesh pair = read_compatible_mesh_file(pair_file);
  REQUIRE(two.shapes.size() == 2);
  CHECK(two.shapes[0] == pair.source);
  CHECK(two.shapes[1] == pair.target);
  CHECK(two.triangles == pair.triangles);

  const KeyframeMesh three = read_keyframe_mesh_file(kData + "/ct-triangulate/keyframes_3.json");
  CHECK(three.shapes.size() == 3);
  CHECK_THROWS_AS(read_keyframe_mesh_file(kData + "/arap-interp/bad_flipped.json"), FormatError);
}
