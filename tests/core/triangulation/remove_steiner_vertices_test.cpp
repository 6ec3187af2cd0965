// SPDX-License-Identifier: GPL-3.0-or-later
// remove_steiner_vertices(): a needless centre point goes, validity is kept, rows renumber.
#include "core/triangulation/remove_steiner_vertices.h"

#include <catch2/catch.hpp>

#include "core/triangulation/check_keyframe_mesh.h"
#include "core/triangulation/keyframe_helpers.h"

namespace {

using morphkit::KeyframeMesh;
using morphkit::Points2;

// A square fanned around a centre Steiner point (row 4), in three shapes: the square, a bigger
// square and `third` (4 corners; the centre is their mean).
KeyframeMesh fan(const Points2& third) {
  KeyframeMesh k;
  for (const Points2& corners : {morphkit::test::polygon({0, 0, 2, 0, 2, 2, 0, 2}),
                                 morphkit::test::polygon({0, 0, 4, 0, 4, 4, 0, 4}), third}) {
    Points2 V(5, 2);
    V.topRows(4) = corners;
    V.row(4) = corners.colwise().mean();
    k.shapes.push_back(V);
  }
  k.triangles.resize(4, 3);
  k.triangles << 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4;
  k.boundary = {0, 1, 2, 3};
  k.num_input_vertices = 4;
  return k;
}

}  // namespace

TEST_CASE("remove_steiner_vertices: a centre point every shape can do without is removed",
          "[keyframe]") {
  const KeyframeMesh k = fan(morphkit::test::polygon({0, 0, 3, 0, 3, 1, 0, 1}));
  REQUIRE(morphkit::check_keyframe_mesh(k).ok);
  int removed = -1;
  const KeyframeMesh r = morphkit::remove_steiner_vertices(k, &removed);
  CHECK(removed == 1);
  CHECK(r.shapes[0].rows() == 4);
  CHECK(r.triangles.rows() == 2);
  CHECK(morphkit::check_keyframe_mesh(r).ok);
  for (std::size_t s = 0; s < 3; ++s) CHECK(r.shapes[s] == k.shapes[s].topRows(4));
}

TEST_CASE("remove_steiner_vertices: a dart keeps the mesh valid; no Steiner point, no change",
          "[keyframe]") {
  // The third shape is a dart (vertex 3 pushed in past the diagonal 0-2): only the diagonal 1-3
  // could replace the centre, and only if it worsens no shape's smallest angle.
  const KeyframeMesh k = fan(morphkit::test::polygon({0, 0, 2, -3, 2, 2, 1.2, 0.9}));
  REQUIRE(morphkit::check_keyframe_mesh(k).ok);
  int removed = -1;
  const KeyframeMesh r = morphkit::remove_steiner_vertices(k, &removed);
  CHECK(morphkit::check_keyframe_mesh(r).ok);
  CHECK(r.triangles.rows() + 2 * removed == 4);
  const KeyframeMesh seq = morphkit::test::triangle_sequence();  // no Steiner point at all
  CHECK(morphkit::remove_steiner_vertices(seq, &removed).triangles == seq.triangles);
  CHECK(removed == 0);
}
