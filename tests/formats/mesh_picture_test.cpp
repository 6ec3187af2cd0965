// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/mesh_picture.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "formats/format_test_support.h"

using namespace morphkit;

namespace {

// A disk meshed in rings: the outer ring (per_ring input vertices, counter-clockwise) comes first,
// then the inner rings and the centre as Steiner points. The target is twisted and stretched so
// that some triangles become thin.
CompatibleMesh ring_mesh(int rings, int per_ring) {
  CompatibleMesh mesh;
  const int n = rings * per_ring + 1;
  mesh.num_input_vertices = per_ring;
  mesh.source.resize(n, 2);
  mesh.target.resize(n, 2);
  const auto vertex = [&](int ring, int i) {  // ring 0 is the outer one
    return ring * per_ring + (i % per_ring + per_ring) % per_ring;
  };
  for (int ring = 0; ring < rings; ++ring) {
    const double r = 1.0 - static_cast<double>(ring) / rings;
    for (int i = 0; i < per_ring; ++i) {
      const double a = 2 * M_PI * (i + 0.5 * ring) / per_ring;
      const double twist = a + 2.5 * (1 - r) * (1 - r);
      mesh.source.row(vertex(ring, i)) << 100 * r * std::cos(a), 60 * r * std::sin(a);
      mesh.target.row(vertex(ring, i)) << 160 * r * std::cos(twist), 90 * r * std::sin(twist);
    }
  }
  mesh.source.row(n - 1) << 0, 0;
  mesh.target.row(n - 1) << 0, 0;
  std::vector<std::array<int, 3>> triangles;
  for (int ring = 0; ring + 1 < rings; ++ring) {
    for (int i = 0; i < per_ring; ++i) {
      triangles.push_back({vertex(ring, i), vertex(ring, i + 1), vertex(ring + 1, i)});
      triangles.push_back({vertex(ring + 1, i), vertex(ring, i + 1), vertex(ring + 1, i + 1)});
    }
  }
  for (int i = 0; i < per_ring; ++i) {
    triangles.push_back({vertex(rings - 1, i), vertex(rings - 1, i + 1), n - 1});
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) mesh.triangles(static_cast<Eigen::Index>(f), k) = triangles[f][k];
  }
  for (int i = 0; i < per_ring; ++i) mesh.boundary.push_back(i);
  return mesh;
}

int big_endian_u32(const std::string& s, std::size_t at) {
  int v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

}  // namespace

TEST_CASE("write_mesh_picture: writes a PNG with two square panels side by side") {
  test::ScratchDir scratch;
  MeshPictureOptions options;
  options.panel_size = 300;
  const std::string path = scratch.path("mesh.png");
  write_mesh_picture(path, ring_mesh(6, 40), options);
  const std::string png = test::read_file(path);
  REQUIRE(png.size() > 24);
  CHECK(png.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0);
  CHECK(big_endian_u32(png, 16) == 600);  // IHDR width
  CHECK(big_endian_u32(png, 20) == 300);  // IHDR height
  CHECK(scratch.entries() == std::vector<std::string>{"mesh.png"});

  options.y_down = false;
  write_mesh_picture(path, ring_mesh(6, 40), options);
  CHECK(test::read_file(path) != png);
}

TEST_CASE("write_mesh_picture: degenerate meshes still draw; bad output and options throw") {
  test::ScratchDir scratch;
  CompatibleMesh collapsed = ring_mesh(2, 5);
  collapsed.target.setZero();
  REQUIRE_NOTHROW(write_mesh_picture(scratch.path("collapsed.png"), collapsed));
  REQUIRE_NOTHROW(write_mesh_picture(scratch.path("empty.png"), CompatibleMesh{}));
  CHECK_THROWS_AS(write_mesh_picture(scratch.path("no/folder/x.png"), collapsed), OutputError);
  MeshPictureOptions tiny;
  tiny.panel_size = 10;
  CHECK_THROWS_AS(write_mesh_picture(scratch.path("tiny.png"), collapsed, tiny), InvalidInput);
}
