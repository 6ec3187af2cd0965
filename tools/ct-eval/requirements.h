// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-eval's --require thresholds: "KEY OP VALUE" with OP one of >=, <=, >, <, ==, KEY a metric of
/// mesh_evaluation_metrics() (or "steiner" for steiner_points).
#include <string>
#include <utility>
#include <vector>

namespace morphkit::tools::ct_eval {

struct Requirement {
  std::string text;  ///< as given, for messages
  std::string key;
  std::string op;
  double value = 0.0;
};

/// Parses "min_angle>=15" (spaces allowed). @return "" and fills `r`, or the problem.
std::string parse_requirement(const std::string& text, Requirement& r);

/// The requirements that `metrics` fail, each as "min_angle>=15 (min_angle is 12.3)".
std::vector<std::string> failed_requirements(
    const std::vector<Requirement>& requirements,
    const std::vector<std::pair<std::string, double>>& metrics);

}  // namespace morphkit::tools::ct_eval
