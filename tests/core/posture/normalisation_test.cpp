// SPDX-License-Identifier: GPL-3.0-or-later
// Normalisation (thesis 5.1): exact round trips, and the invariants it promises.
#include "core/posture/normalisation.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/posture/procedural_motion.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

namespace {
std::vector<Skeleton> frames() {
  ProceduralMotionOptions o;
  o.kind = "turn";
  o.seconds = 3;
  return procedural_motion(o);
}
}  // namespace

TEST_CASE("normalisation: round trip and invariants over a full turn", "[posture]") {
  for (const Skeleton& s : frames()) {
    const Normalisation t = Normalisation::of(s);
    const Skeleton n = t.apply(s);
    CHECK((t.invert(n) - s).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(n.row(0).norm() < 1e-12);
    const Eigen::RowVector3d axis = (n.row(16) - n.row(12)) + (n.row(8) - n.row(4));
    CHECK(std::abs(axis.z()) < 1e-12);
    CHECK(axis.x() > 0);
    CHECK((n.rowwise().norm() - (s.rowwise() - s.row(0)).rowwise().norm()).cwiseAbs().maxCoeff() <
          1e-12);
  }
}

TEST_CASE("normalisation: invariant to a translation and a yaw of the input", "[posture]") {
  const Skeleton s = frames()[10];
  Random r(5);
  for (int i = 0; i < 20; ++i) {
    const double a = r.uniform(-3, 3), c = std::cos(a), sn = std::sin(a);
    Eigen::Matrix3d R;
    R << c, 0, sn, 0, 1, 0, -sn, 0, c;
    const Skeleton moved =
        (s * R.transpose()).rowwise() + Eigen::RowVector3d(r.normal(), r.normal(), 2);
    const Skeleton n1 = Normalisation::of(s).apply(s), n2 = Normalisation::of(moved).apply(moved);
    CHECK((n1 - n2).cwiseAbs().maxCoeff() < 1e-12);
  }
}
