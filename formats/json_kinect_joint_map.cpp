// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_kinect_joint_map.h"

#include <algorithm>

#include "core/posture/skeleton.h"
#include "formats/input_name.h"
#include "formats/json_checker.h"
#include "formats/read_text_file.h"

namespace morphkit {
namespace {

constexpr std::size_t kMaxJointMapBytes = std::size_t{1} << 20;

// 1-based line and column of text[at].
std::pair<int, int> line_column(const std::string& text, std::size_t at) {
  const std::size_t end = std::min(at, text.size());
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<long>(end), '\n');
  const std::size_t start = text.rfind('\n', end == 0 ? 0 : end - 1);
  const std::size_t column = start == std::string::npos || end == 0 ? end + 1 : end - start;
  return {static_cast<int>(line), static_cast<int>(column)};
}

// Where `"key"` appears as a member name after `from` (the "joints" member), and where its value
// starts; {npos, npos} if not found (a key written with escapes).
std::pair<std::size_t, std::size_t> find_member(const std::string& text, const std::string& key,
                                                std::size_t from) {
  const std::string quoted = "\"" + key + "\"";
  for (std::size_t at = text.find(quoted, from); at != std::string::npos;
       at = text.find(quoted, at + 1)) {
    std::size_t colon = text.find_first_not_of(" \t\r\n", at + quoted.size());
    if (colon == std::string::npos || text[colon] != ':') continue;
    return {at, text.find_first_not_of(" \t\r\n", colon + 1)};
  }
  return {std::string::npos, std::string::npos};
}

}  // namespace

KinectJointMap read_kinect_joint_map_json(const std::string& path) {
  KinectJointMap map;
  map.file = input_name(path);
  const std::string text = read_text_file(path, kMaxJointMapBytes);
  const JsonChecker check(map.file);
  const JsonChecker::Json root = check.parse(text);
  check.object(root, "");
  if (check.string(check.member(root, "", "type"), "type") != "kinect_joint_map") {
    check.fail("type", "expected \"kinect_joint_map\"");
  }
  check.version(root, true);
  if (const JsonChecker::Json* from = check.optional_member(root, "from")) {
    map.from = check.string(*from, "from");
  }
  const JsonChecker::Json& joints = check.object(check.member(root, "", "joints"), "joints");
  const std::size_t joints_at = find_member(text, "joints", 0).first;
  for (auto it = joints.begin(); it != joints.end(); ++it) {
    const auto [key_at, value_at] =
        find_member(text, it.key(), joints_at == std::string::npos ? 0 : joints_at);
    const auto [line, column] = line_column(text, key_at == std::string::npos ? 0 : key_at);
    const std::string where =
        key_at == std::string::npos
            ? ""
            : "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
    const int k = joint_index(it.key());
    if (k < 0) check.fail(where + "joints." + it.key(), "unknown Kinect joint");
    const auto [value_line, value_column] =
        line_column(text, value_at == std::string::npos ? 0 : value_at);
    map.joints.push_back(
        {k, check.string(it.value(), "joints." + it.key()), value_line, value_column});
  }
  return map;
}

}  // namespace morphkit
