// SPDX-License-Identifier: GPL-3.0-or-later
// Eq. 5.22 per joint: the closed-form minimiser equals a numerical minimisation of the same
// energy (gradient descent on finite differences, which knows nothing of the closed form).
#include "core/posture/posture_energy.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/errors.h"
#include "core/posture/random.h"

using namespace morphkit;

namespace {

Eigen::RowVector3d numerical_minimum(const JointEnergy& e, const PostureEnergyWeights& w) {
  Eigen::RowVector3d y = Eigen::RowVector3d::Zero();
  const double h = 1e-6;
  for (int it = 0; it < 20000; ++it) {
    Eigen::RowVector3d g;
    for (int c = 0; c < 3; ++c) {
      Eigen::RowVector3d a = y, b = y;
      a[c] += h, b[c] -= h;
      g[c] = (posture_energy(e, w, a) - posture_energy(e, w, b)) / (2 * h);
    }
    if (g.norm() < 1e-12) break;
    y -= 0.4 * g;
  }
  return y;
}

}  // namespace

TEST_CASE("posture energy: the closed form equals a numerical minimisation", "[posture]") {
  Random r(11);
  for (int trial = 0; trial < 200; ++trial) {
    JointEnergy e;
    e.spatial_mean = Eigen::RowVector3d(r.normal(), r.normal(), r.normal()) * 0.05;
    e.has_temporal = trial % 3 != 0;
    e.temporal_offset = Eigen::RowVector3d(r.normal(), r.normal(), r.normal()) * 0.05;
    e.reliability = r.uniform();
    PostureEnergyWeights w;
    if (trial % 2) w = {r.uniform(0.1, 1), r.uniform(0, 1), r.uniform(0, 1)};
    if (trial % 4 >= 2) {
      // Per-joint precisions (PostureCorrectorOptions::precision_weights) over four decades,
      // scaled so that they sum to 1 and plain gradient descent with step 0.4 stays stable.
      e.spatial_variance = std::pow(10.0, r.uniform(-6, -2));
      e.temporal_variance = std::pow(10.0, r.uniform(-6, -2));
      e.observation_variance = std::pow(10.0, r.uniform(-6, -2));
      const double sum = w.spatial / e.spatial_variance + w.temporal / e.temporal_variance +
                         w.reliability / e.observation_variance;
      e.spatial_variance *= sum, e.temporal_variance *= sum, e.observation_variance *= sum;
    }
    const Eigen::RowVector3d exact = minimise_posture_energy(e, w);
    const Eigen::RowVector3d numeric = numerical_minimum(e, w);
    CHECK((exact - numeric).norm() < 1e-7);
    // A minimum: every nearby offset has a higher energy.
    for (int k = 0; k < 5; ++k) {
      const Eigen::RowVector3d d = Eigen::RowVector3d(r.normal(), r.normal(), r.normal()) * 1e-3;
      CHECK(posture_energy(e, w, exact + d) > posture_energy(e, w, exact));
    }
  }
}

TEST_CASE("posture energy: the terms act as the thesis describes", "[posture]") {
  JointEnergy e;
  e.spatial_mean = {0.03, 0, 0};
  e.temporal_offset = {0.01, 0, 0};
  // Spatial only: the GP mean.
  CHECK(minimise_posture_energy(e, {1, 0, 0}) == e.spatial_mean);
  // A reliable joint keeps a smaller offset (eq. 5.21), an unreliable one the spatial mean.
  e.reliability = 1;
  CHECK(minimise_posture_energy(e, {0.6, 0, 0.2}).norm() < 0.03 - 1e-6);
  e.reliability = 0;
  CHECK(minimise_posture_energy(e, {0.6, 0, 0.2}).isApprox(e.spatial_mean));
  // The temporal term pulls toward constant velocity, only when there is one.
  e.has_temporal = true;
  CHECK(minimise_posture_energy(e, {0.6, 0.2, 0}).x() < 0.03);
  CHECK(minimise_posture_energy(e, {0, 0, 0}) == Eigen::RowVector3d::Zero());
  CHECK_THROWS_AS(minimise_posture_energy(e, {-1, 0, 0}), InvalidInput);
}

TEST_CASE("posture energy: precisions decide between the terms", "[posture][energy]") {
  JointEnergy e;
  e.spatial_mean = {0.03, 0, 0};
  e.reliability = 1;
  e.observation_variance = 1e-4;  // a reliable Kinect joint: 1 cm per coordinate
  // A confident spatial prediction (1 mm) keeps almost its whole offset ...
  e.spatial_variance = 1e-6;
  CHECK(minimise_posture_energy(e, {0.6, 0.2, 0.2}).x() > 0.0299);
  // ... an uncertain one (10 cm) gives way to the observation.
  e.spatial_variance = 1e-2;
  CHECK(minimise_posture_energy(e, {0.6, 0.2, 0.2}).x() < 0.001);
  // The same balance with the fixed weights is 0.6 / 0.8 whatever the variances would say.
  CHECK(minimise_posture_energy(JointEnergy{e.spatial_mean, false, {}, 1}, {0.6, 0.2, 0.2})
            .isApprox(e.spatial_mean * 0.75));
  e.spatial_variance = 0;
  CHECK_THROWS_AS(minimise_posture_energy(e, {0.6, 0.2, 0.2}), InvalidInput);
}
