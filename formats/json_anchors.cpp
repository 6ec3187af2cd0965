// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_anchors.h"

#include <climits>

#include "formats/input_name.h"
#include "formats/json_checker.h"
#include "formats/read_text_file.h"

namespace morphkit {
namespace {

// Index of the vertex of P nearest to (x, y); the first one on ties.
int nearest_vertex(const Points2& P, double x, double y) {
  int best = 0;
  double best_d2 = 0.0;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const double dx = P(i, 0) - x, dy = P(i, 1) - y, d2 = dx * dx + dy * dy;
    if (i == 0 || d2 < best_d2) {
      best = static_cast<int>(i);
      best_d2 = d2;
    }
  }
  return best;
}

int snapped(const JsonChecker& check, const JsonChecker::Json& entry, const std::string& at,
            const char* key, const Points2& polygon) {
  const std::string path = JsonChecker::field(at, key);
  const JsonChecker::Json& xy = check.array(check.member(entry, at, key), path, 2);
  const double x = check.number(xy[0], JsonChecker::index(path, 0));
  const double y = check.number(xy[1], JsonChecker::index(path, 1));
  if (polygon.rows() == 0) check.fail(path, std::string("the ") + key + " polygon has no vertex");
  return nearest_vertex(polygon, x, y);
}

}  // namespace

std::vector<AnchorPair> read_anchors(const std::string& path, const Points2& P, const Points2& Q) {
  const std::string name = input_name(path);
  const JsonChecker check(name);
  const JsonChecker::Json root = check.parse(read_text_file(path));
  check.object(root, "");
  check.version(root, false);
  const JsonChecker::Json& entries = check.array(check.member(root, "", "anchors"), "anchors");
  std::vector<AnchorPair> anchors;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const std::string at = JsonChecker::index("anchors", k);
    const JsonChecker::Json& entry = entries[k];
    AnchorPair pair;
    if (entry.is_array()) {
      check.array(entry, at, 2);
      pair.source = check.integer(entry[0], JsonChecker::index(at, 0), INT_MIN, INT_MAX);
      pair.target = check.integer(entry[1], JsonChecker::index(at, 1), INT_MIN, INT_MAX);
    } else if (entry.is_object()) {
      pair.source = snapped(check, entry, at, "source", P);
      pair.target = snapped(check, entry, at, "target", Q);
    } else {
      check.fail(at,
                 std::string("expected [i, j] or {\"source\": [x, y], \"target\": [x, y]}, got ") +
                     entry.type_name());
    }
    anchors.push_back(pair);
  }
  return anchors;
}

}  // namespace morphkit
