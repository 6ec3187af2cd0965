// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/image_covers_mesh.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>

using morphkit::first_vertex_outside_image;
using morphkit::Points2;

TEST_CASE("first_vertex_outside_image: the image's outer pixel edges are the limit", "[render]") {
  Points2 V(4, 2);
  V << -0.5, -0.5, 9.5, 4.5, 0, 0, 3, 2;  // the outer corners of a 10 by 5 image at scale 1
  CHECK(first_vertex_outside_image(V, 10, 5, 1, 1) == -1);
  V(2, 0) = -0.5 - 1e-3;
  CHECK(first_vertex_outside_image(V, 10, 5, 1, 1) == 2);
  V(1, 1) = 4.5 + 1e-3;  // an earlier vertex outside is the one reported
  CHECK(first_vertex_outside_image(V, 10, 5, 1, 1) == 1);
  V(1, 1) = 4.5 + 1e-7;  // within the rounding slack
  CHECK(first_vertex_outside_image(V, 10, 5, 1, 1) == 2);
}

TEST_CASE("first_vertex_outside_image: a mesh of a half-size silhouette on a full-size texture",
          "[render]") {
  // Mesh point x is image point (x + 0.5) * 2 - 0.5: the mesh's outer pixel edge -0.5 .. 49.5
  // becomes the texture's -0.5 .. 99.5.
  Points2 V(2, 2);
  V << -0.5, -0.5, 49.5, 24.5;
  CHECK(first_vertex_outside_image(V, 100, 50, 2, 2) == -1);
  CHECK(first_vertex_outside_image(V, 99, 50, 2, 2) == 1);
  CHECK(first_vertex_outside_image(V, 100, 50, 2.01, 2) == 1);
}

TEST_CASE("first_vertex_outside_image: non-finite vertices are outside", "[render]") {
  Points2 V(3, 2);
  V << 1, 1, std::numeric_limits<double>::quiet_NaN(), 1, 2, 2;
  CHECK(first_vertex_outside_image(V, 10, 10, 1, 1) == 1);
  V(1, 0) = INFINITY;
  CHECK(first_vertex_outside_image(V, 10, 10, 1, 1) == 1);
  CHECK(first_vertex_outside_image(Points2(0, 2), 10, 10, 1, 1) == -1);
}

TEST_CASE("first_vertex_outside_image: random meshes inside, then one vertex moved out",
          "[render]") {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 300), h = 1 + static_cast<int>(rng() % 300);
    const double sx = 0.25 + (rng() % 1000) / 250.0, sy = 0.25 + (rng() % 1000) / 250.0;
    // Image point u = (x + 0.5) sx - 0.5 lies in [-0.5, w - 0.5] iff x in [-0.5, w / sx - 0.5].
    std::uniform_real_distribution<double> ux(-0.5, w / sx - 0.5), uy(-0.5, h / sy - 0.5);
    Points2 V(50, 2);
    for (int i = 0; i < 50; ++i) V.row(i) << ux(rng), uy(rng);
    INFO("trial " << trial);
    CHECK(first_vertex_outside_image(V, w, h, sx, sy) == -1);
    const int k = static_cast<int>(rng() % 50);
    if (trial % 2)
      V(k, 0) = w / sx - 0.5 + 0.01 / sx;  // 0.01 pixels beyond the right edge
    else
      V(k, 1) = -0.5 - 0.01 / sy;
    CHECK(first_vertex_outside_image(V, w, h, sx, sy) == k);
  }
}
