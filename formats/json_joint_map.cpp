// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_joint_map.h"

#include "core/posture/skeleton.h"
#include "formats/input_name.h"
#include "formats/json_checker.h"
#include "formats/read_text_file.h"

namespace morphkit {

void read_joint_map_json(const std::string& path, BvhOptions& options) {
  const JsonChecker check(input_name(path));
  const JsonChecker::Json root = check.parse(read_text_file(path));
  check.object(root, "");
  if (check.string(check.member(root, "", "type"), "type") != "joint_map") {
    check.fail("type", "expected \"joint_map\"");
  }
  check.version(root, true);
  if (const JsonChecker::Json* scale = check.optional_member(root, "scale")) {
    const double s = check.number(*scale, "scale");
    if (!(s > 0)) check.fail("scale", "must be > 0");
    options.scale = s;
  }
  const JsonChecker::Json& joints = check.object(check.member(root, "", "joints"), "joints");
  for (auto it = joints.begin(); it != joints.end(); ++it) {
    if (joint_index(it.key()) < 0) check.fail("joints." + it.key(), "unknown Kinect joint");
  }
  options.joint_map.clear();
  for (int j = 0; j < kJointCount; ++j) {
    const std::string key(kJointNames[j]);
    options.joint_map.push_back(
        check.string(check.member(joints, "joints", key.c_str()), "joints." + key));
  }
}

}  // namespace morphkit
