// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_warp_controls.h"

#include "formats/input_name.h"
#include "formats/json_checker.h"
#include "formats/read_text_file.h"

namespace morphkit {
namespace {

Points2 read_side(const JsonChecker& check, const JsonChecker::Json& root, const char* key,
                  WarpControlKind kind) {
  const JsonChecker::Json& v = check.member(root, "", key);
  if (kind == WarpControlKind::points) return check.points(v, key);
  const JsonChecker::Json& entries = check.array(v, key);
  Points2 S(2 * static_cast<Eigen::Index>(entries.size()), 2);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::string at = JsonChecker::index(key, k);
    const Points2 ends = check.points(check.array(entries[k], at, 2), at);
    S.middleRows(2 * static_cast<Eigen::Index>(k), 2) = ends;
  }
  return S;
}

}  // namespace

WarpControls read_warp_controls(const std::string& path, WarpControlKind kind) {
  const std::string name = input_name(path);
  const JsonChecker check(name);
  const JsonChecker::Json root = check.parse(read_text_file(path));
  check.object(root, "");
  check.version(root, true);
  return {read_side(check, root, "source", kind), read_side(check, root, "target", kind)};
}

}  // namespace morphkit
