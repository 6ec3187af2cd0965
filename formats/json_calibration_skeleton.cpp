// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_calibration_skeleton.h"

#include <climits>

#include "core/errors.h"
#include "formats/format_number.h"
#include "formats/json_checker.h"

namespace morphkit {
namespace {

using Json = JsonChecker::Json;

template <class Rows>
void write_joints(std::ostream& out, const char* key, const Rows& rows) {
  out << "  \"" << key << "\": {";
  for (int j = 0; j < kJointCount; ++j) {
    out << (j ? ",\n    \"" : "\n    \"") << kJointNames[j] << "\": [";
    for (Eigen::Index k = 0; k < rows.cols(); ++k) {
      out << (k ? ", " : "") << format_number(rows(j, k));
    }
    out << "]";
  }
  out << "\n  }";
}

// The object `key` of root: every joint name once, each a `Cols`-number array.
template <class Rows>
Rows read_joints(const JsonChecker& check, const Json& root, const char* key) {
  const Json& object = check.object(check.member(root, "", key), key);
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (joint_index(it.key()) < 0) {
      check.fail(std::string(key) + "." + it.key(), "unknown joint (Kinect v1 names expected)");
    }
  }
  Rows rows;
  for (int j = 0; j < kJointCount; ++j) {
    const std::string name(kJointNames[j]);
    const std::string at = std::string(key) + "." + name;
    const Json* v = check.optional_member(object, name.c_str());
    if (!v) check.fail(at, "missing");
    check.array(*v, at, static_cast<long>(rows.cols()));
    for (Eigen::Index k = 0; k < rows.cols(); ++k) {
      rows(j, k) = check.number((*v)[static_cast<std::size_t>(k)],
                                JsonChecker::index(at, static_cast<std::size_t>(k)));
    }
  }
  return rows;
}

}  // namespace

void write_calibration_skeleton_json(std::ostream& out, const CalibrationSkeleton& s) {
  // isFinite() tests each value (Eigen's allFinite() subtracts, which traps on infinities when
  // floating-point exceptions are enabled, as in the sanitizer test build).
  if (!s.joints.array().isFinite().all() ||
      (s.has_posture && !s.posture.array().isFinite().all())) {
    throw InvalidInput("write_calibration_skeleton_json: non-finite joint coordinate");
  }
  out << "{\n  \"type\": \"calibration_skeleton\",\n  \"version\": 1,\n";
  if (s.image_width > 0 && s.image_height > 0) {
    out << "  \"image_size\": [" << s.image_width << ", " << s.image_height << "],\n";
  }
  write_joints(out, "joints", s.joints);
  if (s.has_posture) {
    out << ",\n";
    write_joints(out, "posture", s.posture);
  }
  out << "\n}\n";
}

CalibrationSkeleton read_calibration_skeleton_json(std::istream& in, const std::string& name) {
  const JsonChecker check(name);
  const Json root = check.parse(in, kMaxCalibrationSkeletonJsonBytes);
  check.object(root, "");
  const std::string type = check.string(check.member(root, "", "type"), "type");
  if (type != "calibration_skeleton") {
    check.fail("type", "expected \"calibration_skeleton\", got \"" + type + "\"");
  }
  check.version(root, true);
  CalibrationSkeleton s;
  if (const Json* size = check.optional_member(root, "image_size")) {
    check.array(*size, "image_size", 2);
    s.image_width = check.integer((*size)[0], "image_size[0]", 1, INT_MAX);
    s.image_height = check.integer((*size)[1], "image_size[1]", 1, INT_MAX);
  }
  s.joints = read_joints<Joints2>(check, root, "joints");
  if (check.optional_member(root, "posture")) {
    s.posture = read_joints<Skeleton>(check, root, "posture");
    s.has_posture = true;
  }
  return s;
}

}  // namespace morphkit
