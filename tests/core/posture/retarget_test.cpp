// SPDX-License-Identifier: GPL-3.0-or-later
// Retargeting (thesis 5.1): bone lengths set, directions kept, an exact inverse; bones without a
// direction and invalid target lengths are named.
#include "core/posture/retarget.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/random.h"

using Catch::Detail::Approx;
using namespace morphkit;

namespace {

// A full turn: every bone direction in camera space.
std::vector<Skeleton> frames() { return procedural_motion(ProceduralMotionOptions{"turn", 3}); }

std::string message_of(const Skeleton& s, const BoneLengths& lengths) {
  try {
    retarget(s, lengths);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("retarget: bone lengths set, directions kept, exact inverse", "[posture]") {
  Random r(9);
  for (const Skeleton& s : frames()) {
    BoneLengths target;
    for (int j = 0; j < kJointCount; ++j) target[j] = r.uniform(0.05, 0.5);
    const Skeleton t = retarget(s, target);
    CHECK(t.row(0) == s.row(0));
    CHECK((bone_lengths(t).tail(kJointCount - 1) - target.tail(kJointCount - 1))
              .cwiseAbs()
              .maxCoeff() < 1e-12);
    CHECK((retarget(t, bone_lengths(s)) - s).cwiseAbs().maxCoeff() < 1e-12);
    for (int j = 1; j < kJointCount; ++j) {
      const int p = kJointParent[j];
      CHECK((t.row(j) - t.row(p)).normalized().dot((s.row(j) - s.row(p)).normalized()) ==
            Approx(1).epsilon(1e-12));
    }
  }
}

TEST_CASE("retarget: its own bone lengths give the skeleton back", "[posture]") {
  for (const Skeleton& s : frames())
    CHECK((retarget(s, bone_lengths(s)) - s).cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("retarget: a zero-length bone is InvalidInput naming the bone", "[posture]") {
  Skeleton s = frames()[0];
  const BoneLengths lengths = bone_lengths(s);
  s.row(3) = s.row(2);  // Head on ShoulderCenter
  CHECK(message_of(s, lengths) ==
        "cannot retarget bone ShoulderCenter-Head: it has zero length (below 1e-9 m), so no "
        "direction");
  // Every joint at one point (an untracked Kinect frame): the first bone is named.
  CHECK(message_of(Skeleton::Zero(), lengths).find("bone HipCenter-Spine: it has zero length") !=
        std::string::npos);
  Skeleton nan = frames()[0];
  nan(5, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK(message_of(nan, lengths).find("bone ShoulderLeft-ElbowLeft") != std::string::npos);
}

TEST_CASE("retarget: a target length that is not positive and finite is InvalidInput",
          "[posture]") {
  const Skeleton s = frames()[0];
  BoneLengths lengths = bone_lengths(s);
  lengths[7] = 0;
  CHECK(message_of(s, lengths) ==
        "cannot retarget bone WristLeft-HandLeft: target length 0 is not positive and finite");
  lengths[7] = std::numeric_limits<double>::infinity();
  CHECK(message_of(s, lengths) ==
        "cannot retarget bone WristLeft-HandLeft: target length inf is not positive and finite");
  lengths[7] = 0.1;
  lengths[0] = -5;  // entry 0 is ignored
  CHECK(message_of(s, lengths).empty());
}
