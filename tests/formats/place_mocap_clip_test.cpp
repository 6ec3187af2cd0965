// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/place_mocap_clip.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "core/errors.h"

using Catch::Detail::Approx;
using namespace morphkit;

namespace {

// A T-pose facing `forward` (horizontal, y up), hips 1 m above the floor, shifted by `shift`.
Skeleton t_pose(const Eigen::Vector3d& forward, const Eigen::Vector3d& shift) {
  const Eigen::Vector3d f = forward.normalized(), up = Eigen::Vector3d::UnitY(), left = up.cross(f);
  Skeleton s;
  const auto at = [&](double l, double u, double ahead) {
    return (shift + l * left + (1 + u) * up + ahead * f).transpose();
  };
  s.row(0) = at(0, 0, 0), s.row(1) = at(0, 0.07, 0), s.row(2) = at(0, 0.4, 0);
  s.row(3) = at(0, 0.6, 0);
  for (int side : {1, -1}) {
    const int arm = side > 0 ? 4 : 8, leg = side > 0 ? 12 : 16;
    for (int k = 0; k < 4; ++k) s.row(arm + k) = at(side * (0.18 + 0.25 * k), 0.4, 0);
    s.row(leg) = at(side * 0.1, 0, 0), s.row(leg + 1) = at(side * 0.1, -0.45, 0);
    s.row(leg + 2) = at(side * 0.1, -0.9, 0), s.row(leg + 3) = at(side * 0.1, -1, 0.1);
  }
  return s;
}

// The distance between every pair of joints.
Eigen::MatrixXd distances(const Skeleton& s) {
  Eigen::MatrixXd d(kJointCount, kJointCount);
  for (int a = 0; a < kJointCount; ++a)
    for (int b = 0; b < kJointCount; ++b) d(a, b) = (s.row(a) - s.row(b)).norm();
  return d;
}

}  // namespace

// The BVH placement used to put min(0, lowest first-frame joint) on the floor: feet above y = 0
// in the file left the subject floating (4-8 cm for the shared BVH files); now the lowest joint.
TEST_CASE("place_mocap_clip: placement turns the subject to face the camera at the distance",
          "[formats][posture]") {
  const Eigen::Vector3d sideways(1, 0, 1), shift(5, 0.3, -2);
  const std::vector<Skeleton> raw{t_pose(sideways, shift), t_pose(sideways, shift + sideways)};
  MocapPlacement o;
  o.distance = 2.5;
  for (const Eigen::Vector3d& forward : {sideways, Eigen::Vector3d(Eigen::Vector3d::Zero())}) {
    const SkeletonSequence s = place_mocap_clip(raw, 0.1, forward, o);
    REQUIRE(s.skeletons.size() == 4);  // 0.1 s at 30 Hz
    const Skeleton& a = s.skeletons[0];
    CHECK(a(0, 0) == Approx(0).margin(1e-12));
    CHECK(a(0, 2) == Approx(2.5));
    CHECK(a.col(1).minCoeff() == Approx(-1));
    CHECK(a(15, 2) < a(14, 2));       // the toes point at the camera
    CHECK(a(4, 0) == Approx(-0.18));  // the left shoulder at -x, as for BVH
    // It walks 1.41 m forward in 0.1 s: toward the camera.
    CHECK(s.skeletons[3](0, 2) == Approx(2.5 - std::sqrt(2.0)));
    CHECK(s.skeletons[3](0, 0) == Approx(0).margin(1e-9));
  }
  CHECK_THROWS_AS(place_mocap_clip({}, 0.1, sideways, o), InvalidInput);
  CHECK_THROWS_AS(place_mocap_clip(raw, 0, sideways, o), InvalidInput);
  o.rate = -30;
  CHECK_THROWS_AS(place_mocap_clip(raw, 0.1, sideways, o), InvalidInput);
  o.rate = 30;
  CHECK_THROWS_AS(place_mocap_clip(raw, 0.1, Eigen::Vector3d::UnitY(), o), InvalidInput);
}

TEST_CASE("place_mocap_clip: any facing direction ends up facing the camera, rigidly",
          "[formats][posture]") {
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(0, 2 * 3.14159265358979323846), shift(-10, 10);
  MocapPlacement o;
  o.distance = 3.5, o.floor_y = -0.8;
  for (int round = 0; round < 20; ++round) {
    const double a = angle(rng);
    const Eigen::Vector3d forward(std::cos(a), 0, std::sin(a));
    const Skeleton raw = t_pose(forward, Eigen::Vector3d(shift(rng), shift(rng), shift(rng)));
    INFO("round " << round << ", facing " << a << " rad");
    for (const Eigen::Vector3d& given : {forward, Eigen::Vector3d(Eigen::Vector3d::Zero())}) {
      const SkeletonSequence s = place_mocap_clip({raw}, 0.1, given, o);
      REQUIRE(s.skeletons.size() == 1);
      const Skeleton& p = s.skeletons[0];
      CHECK(p(0, 0) == Approx(0).margin(1e-9));
      CHECK(p(0, 2) == Approx(3.5));
      CHECK(p.col(1).minCoeff() == Approx(-0.8));
      CHECK(p(4, 0) == Approx(-0.18));       // the left shoulder at -x
      CHECK(p(4, 2) == Approx(3.5));         // shoulders parallel to the image plane
      CHECK(p(15, 2) == Approx(3.5 - 0.1));  // the toes 10 cm nearer the camera
      CHECK((distances(p) - distances(raw)).cwiseAbs().maxCoeff() < 1e-9);
    }
  }
}

TEST_CASE("place_mocap_clip: facing +z turns x and z around exactly", "[formats][posture]") {
  Skeleton raw = t_pose(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(0, 0, 0));
  MocapPlacement o;
  o.distance = 2, o.floor_y = 0;
  const Skeleton p = place_mocap_clip({raw}, 1, Eigen::Vector3d::UnitZ(), o).skeletons[0];
  for (int k = 0; k < kJointCount; ++k) {
    CHECK(p(k, 0) == -(raw(k, 0) - raw(0, 0)));
    CHECK(p(k, 1) == raw(k, 1) - raw.col(1).minCoeff());
    CHECK(p(k, 2) == 2 - (raw(k, 2) - raw(0, 2)));
  }
}

TEST_CASE("place_mocap_clip: linear resampling to the output rate, up to the clip's duration",
          "[formats][posture]") {
  // Three frames 0.1 s apart, the whole body moving 1 m along x (the side) per frame.
  const Skeleton base = t_pose(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  std::vector<Skeleton> raw;
  for (int f = 0; f < 3; ++f) {
    Skeleton s = base;
    s.col(0).array() += f;
    raw.push_back(s);
  }
  MocapPlacement o;
  o.rate = 25;
  const SkeletonSequence s = place_mocap_clip(raw, 0.1, Eigen::Vector3d::UnitZ(), o);
  REQUIRE(s.skeletons.size() == 6);  // 0, 0.04, ..., 0.2 s
  CHECK(s.frames == std::vector<long long>{0, 1, 2, 3, 4, 5});
  CHECK(s.states.empty());
  for (std::size_t i = 0; i < s.skeletons.size(); ++i) {
    CHECK(s.times[i] == i / 25.0);
    // Facing +z, x is mirrored: the root moves to -(10 x time) metres.
    CHECK(s.skeletons[i](0, 0) == Approx(-10 * s.times[i]).margin(1e-12));
    CHECK(s.skeletons[i](0, 2) == Approx(o.distance));
  }
  // A single frame gives one frame, and so does an output step longer than the clip.
  CHECK(place_mocap_clip({base}, 0.1, Eigen::Vector3d::UnitZ(), o).skeletons.size() == 1);
  o.rate = 1;
  CHECK(place_mocap_clip(raw, 0.1, Eigen::Vector3d::UnitZ(), o).skeletons.size() == 1);
}

TEST_CASE("place_mocap_clip: bad clips, rates and directions are InvalidInput",
          "[formats][posture]") {
  const Skeleton base = t_pose(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  MocapPlacement o;
  CHECK_THROWS_WITH(place_mocap_clip({}, 0.1, z, o), "a mocap clip needs at least one frame");
  CHECK_THROWS_WITH(place_mocap_clip({base}, -0.1, z, o),
                    "a mocap clip needs a positive frame time");
  CHECK_THROWS_AS(place_mocap_clip({base}, INFINITY, z, o), InvalidInput);
  o.rate = 0;
  CHECK_THROWS_WITH(place_mocap_clip({base}, 0.1, z, o),
                    "a mocap clip needs a positive output rate");
  o.rate = INFINITY;
  CHECK_THROWS_AS(place_mocap_clip({base}, 0.1, z, o), InvalidInput);
  o.rate = 30;
  CHECK_THROWS_WITH(place_mocap_clip({base}, 0.1, Eigen::Vector3d(0, -2, 0), o),
                    "the clip's forward direction is not horizontal");
  // Zero: taken from the hips and shoulders, which here all lie on one vertical line.
  Skeleton pole = base;
  for (int k = 0; k < kJointCount; ++k) pole(k, 0) = pole(k, 2) = 0;
  CHECK_THROWS_AS(place_mocap_clip({pole}, 0.1, Eigen::Vector3d::Zero(), o), InvalidInput);
}
