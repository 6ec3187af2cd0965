// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-eval/requirements.h"

#include <algorithm>
#include <cmath>
#include <locale>
#include <sstream>

#include "formats/json_mesh_evaluation.h"

namespace morphkit::tools::ct_eval {

std::string parse_requirement(const std::string& text, Requirement& r) {
  std::string s;
  for (const char c : text)
    if (c != ' ') s += c;
  const std::size_t at = s.find_first_of("<>=");
  if (at == std::string::npos || at == 0) return "expected KEY>=VALUE (or <=, >, <, ==)";
  r.text = s;
  r.key = s.substr(0, at);
  if (r.key == "steiner") r.key = "steiner_points";
  std::size_t len = 1;
  if (at + 1 < s.size() && s[at + 1] == '=') len = 2;
  r.op = s.substr(at, len);
  if (r.op == "=") return "use == for equality";
  std::istringstream number(s.substr(at + len));
  number.imbue(std::locale::classic());
  if (!(number >> r.value) || !number.eof()) return "'" + s.substr(at + len) + "' is not a number";
  const auto keys = mesh_evaluation_metrics(MeshEvaluation{});
  if (std::none_of(keys.begin(), keys.end(), [&](const auto& k) { return k.first == r.key; }))
    return "unknown key '" + r.key + "' (see docs/man/ct-eval.md)";
  return "";
}

std::vector<std::string> failed_requirements(
    const std::vector<Requirement>& requirements,
    const std::vector<std::pair<std::string, double>>& metrics) {
  std::vector<std::string> failed;
  for (const Requirement& r : requirements) {
    const auto it = std::find_if(metrics.begin(), metrics.end(),
                                 [&](const auto& m) { return m.first == r.key; });
    const double v = it == metrics.end() ? NAN : it->second;
    const bool ok = r.op == ">="   ? v >= r.value
                    : r.op == "<=" ? v <= r.value
                    : r.op == ">"  ? v > r.value
                    : r.op == "<"  ? v < r.value
                                   : v == r.value;
    if (!ok) {
      std::ostringstream s;
      s.imbue(std::locale::classic());
      s.precision(6);
      s << r.text << " (" << r.key << " is " << v << ")";
      failed.push_back(s.str());
    }
  }
  return failed;
}

}  // namespace morphkit::tools::ct_eval
