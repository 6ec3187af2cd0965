// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/mesh_file_frame.h"

#include <catch2/catch.hpp>

using namespace morphkit;

TEST_CASE("mesh_file_frame: silhouette meshes stand y up unless pixels are kept") {
  const MeshFileFrame up = mesh_file_frame(true);
  CHECK(up.flip_y);
  CHECK(up.y(3.5) == -3.5);
  CHECK(up.corners() == std::array<int, 3>{0, 2, 1});
  for (const MeshFileFrame& same : {mesh_file_frame(true, true), mesh_file_frame(false),
                                    mesh_file_frame(false, true), MeshFileFrame{}}) {
    CHECK_FALSE(same.flip_y);
    CHECK(same.y(3.5) == 3.5);
    CHECK(same.corners() == std::array<int, 3>{0, 1, 2});
  }
}

TEST_CASE("mesh_file_frame: a flipped counter-clockwise triangle stays counter-clockwise") {
  const double p[3][2] = {{0, 0}, {4, 1}, {1, 3}};  // counter-clockwise as stored
  const MeshFileFrame f = mesh_file_frame(true);
  const auto corner = [&](int k) {
    const int c = f.corners()[k];
    return std::array<double, 2>{p[c][0], f.y(p[c][1])};
  };
  const auto a = corner(0), b = corner(1), c = corner(2);
  CHECK((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) > 0);
}
