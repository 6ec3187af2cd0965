// SPDX-License-Identifier: GPL-3.0-or-later
// render_capsule_silhouette(): a connected, symmetric figure, and the front-most part map.
#include "core/deform/capsule_silhouette.h"

#include <catch2/catch.hpp>
#include <queue>

#include "core/deform/body_part.h"
#include "core/errors.h"
#include "deform_test_support.h"

using namespace morphkit;

namespace {

// Number of 4-connected components of the inside pixels.
int components(const SilhouetteMask& m) {
  std::vector<int> label(m.pixels.size(), -1);
  int count = 0;
  for (std::size_t start = 0; start < m.pixels.size(); ++start) {
    if (!m.pixels[start] || label[start] >= 0) continue;
    std::queue<std::size_t> todo;
    todo.push(start);
    label[start] = count;
    while (!todo.empty()) {
      const std::size_t i = todo.front();
      todo.pop();
      const int c = static_cast<int>(i % m.width), r = static_cast<int>(i / m.width);
      const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int cc = c + dc[k], rr = r + dr[k];
        if (cc < 0 || rr < 0 || cc >= m.width || rr >= m.height) continue;
        const std::size_t n = static_cast<std::size_t>(rr) * m.width + cc;
        if (m.pixels[n] && label[n] < 0) label[n] = count, todo.push(n);
      }
    }
    ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("capsule silhouette: a connected figure, mirror symmetric like its skeleton",
          "[deform]") {
  const SilhouetteMask m = render_capsule_silhouette(test::calibration_joints(), 256, 256);
  REQUIRE(m.width == 256);
  REQUIRE(m.pixels.size() == 256u * 256u);
  CHECK(m.part.size() == 0);
  std::size_t inside = 0;
  for (auto p : m.pixels) inside += p == 255;
  CHECK(inside > 5000);
  CHECK(inside < 30000);
  CHECK(components(m) == 1);
  int asymmetric = 0;
  for (int r = 0; r < 256; ++r)
    for (int c = 0; c < 256; ++c)
      asymmetric += m.pixels[r * 256 + c] != m.pixels[r * 256 + 255 - c];
  CHECK(asymmetric == 0);
  // Between the arm and the body, and between the legs, is background.
  CHECK(m.pixels[110 * 256 + 175] == 0);
  CHECK(m.pixels[210 * 256 + 127] == 0);
  CHECK(m.pixels[46 * 256 + 127] == 255);
}

TEST_CASE("capsule silhouette: with depths, the nearest part owns each pixel", "[deform]") {
  Joints2 J = test::calibration_joints();
  // The right hand across the belly, nearer the camera than the torso.
  J.row(10) << 115, 112;
  J.row(11) << 125, 114;
  Eigen::Matrix<double, kJointCount, 1> depth = Eigen::Matrix<double, kJointCount, 1>::Zero();
  depth[10] = depth[11] = 1;
  const SilhouetteMask m = render_capsule_silhouette(J, 256, 256, {}, &depth);
  REQUIRE(m.part.size() == 256 * 256);
  CHECK(m.part[114 * 256 + 125] == body_part::forearm_right);
  CHECK(m.part[130 * 256 + 127] == body_part::torso);
  CHECK(m.part[46 * 256 + 127] == body_part::head);
  CHECK(m.part[0] == -1);
  for (std::size_t i = 0; i < m.pixels.size(); ++i) {
    REQUIRE((m.pixels[i] == 255) == (m.part[static_cast<Eigen::Index>(i)] >= 0));
  }
  depth[10] = depth[11] = -1;  // now behind: the torso covers the hand
  const SilhouetteMask behind = render_capsule_silhouette(J, 256, 256, {}, &depth);
  CHECK(behind.part[114 * 256 + 125] == body_part::torso);
}

TEST_CASE("capsule silhouette: an explicit torso width", "[deform]") {
  CapsuleFigure wide;
  wide.torso_half_width = 40;
  const SilhouetteMask m = render_capsule_silhouette(test::calibration_joints(), 256, 256, wide);
  CHECK(m.pixels[110 * 256 + 127 + 45] == 255);  // within 40 + 7 of the axis
  const SilhouetteMask narrow = render_capsule_silhouette(test::calibration_joints(), 256, 256);
  CHECK(narrow.pixels[110 * 256 + 127 + 45] == 0);
}

TEST_CASE("capsule silhouette: bad sizes and radii throw", "[deform]") {
  const Joints2 J = test::calibration_joints();
  CHECK_THROWS_AS(render_capsule_silhouette(J, 0, 256), InvalidInput);
  CHECK_THROWS_AS(render_capsule_silhouette(J, 256, -3), InvalidInput);
  CapsuleFigure bad;
  bad.limb_radius = 0;
  CHECK_THROWS_AS(render_capsule_silhouette(J, 256, 256, bad), InvalidInput);
  bad = {};
  bad.head_radius = -1;
  CHECK_THROWS_AS(render_capsule_silhouette(J, 256, 256, bad), InvalidInput);
  bad = {};
  bad.torso_half_width = -1;
  CHECK_THROWS_AS(render_capsule_silhouette(J, 256, 256, bad), InvalidInput);
}
