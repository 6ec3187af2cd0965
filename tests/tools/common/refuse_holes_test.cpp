// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/refuse_holes.h"

#include <catch2/catch.hpp>

#include "formats/format_error.h"

namespace {

using morphkit::CompatibleMesh;
using morphkit::tools::refuse_holes;

TEST_CASE("refuse_holes: a mesh with holes is refused with one line naming file and tool") {
  CompatibleMesh mesh;
  CHECK_NOTHROW(refuse_holes(mesh, "m.json", "ct-refine"));
  mesh.holes = {{4, 5, 6}};
  CHECK_THROWS_WITH(refuse_holes(mesh, "m.json", "ct-refine"),
                    "m.json: the mesh has 1 hole: holes are not supported by ct-refine yet");
  mesh.holes.push_back({7, 8, 9});
  CHECK_THROWS_AS(refuse_holes(mesh, "m.json", "ct-eval"), morphkit::FormatError);
  CHECK_THROWS_WITH(refuse_holes(mesh, "m.json", "ct-eval"),
                    Catch::Contains("the mesh has 2 holes: holes are not supported by ct-eval"));
}

}  // namespace
