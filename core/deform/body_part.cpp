// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/body_part.h"

#include <array>
#include <string>

#include "core/errors.h"
#include "core/posture/skeleton.h"

namespace morphkit {
namespace {

// Indexed by joint j = the bone parent(j) -> j; entry 0 (the root has no bone) is unused.
constexpr std::array<int, kJointCount> kBonePart = {
    -1,                          // HipCenter
    body_part::torso,            // Spine
    body_part::torso,            // ShoulderCenter
    body_part::head,             // Head
    body_part::torso,            // ShoulderLeft
    body_part::upper_arm_left,   // ElbowLeft
    body_part::forearm_left,     // WristLeft
    body_part::forearm_left,     // HandLeft
    body_part::torso,            // ShoulderRight
    body_part::upper_arm_right,  // ElbowRight
    body_part::forearm_right,    // WristRight
    body_part::forearm_right,    // HandRight
    body_part::torso,            // HipLeft
    body_part::thigh_left,       // KneeLeft
    body_part::shin_left,        // AnkleLeft
    body_part::shin_left,        // FootLeft
    body_part::torso,            // HipRight
    body_part::thigh_right,      // KneeRight
    body_part::shin_right,       // AnkleRight
    body_part::shin_right,       // FootRight
};

constexpr std::array<std::string_view, kBodyPartCount> kPartNames = {
    "torso",         "head",       "upper_arm_left", "forearm_left", "upper_arm_right",
    "forearm_right", "thigh_left", "shin_left",      "thigh_right",  "shin_right"};

}  // namespace

int body_part_of_bone(int j) {
  if (j < 1 || j >= kJointCount) {
    throw InvalidInput("bone index " + std::to_string(j) + " out of range [1, " +
                       std::to_string(kJointCount - 1) + "]");
  }
  return kBonePart[j];
}

std::string_view body_part_name(int part) {
  if (part < 0 || part >= kBodyPartCount) {
    throw InvalidInput("body part " + std::to_string(part) + " out of range [0, " +
                       std::to_string(kBodyPartCount - 1) + "]");
  }
  return kPartNames[part];
}

}  // namespace morphkit
