// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// posture-eval's command line (docs/man/posture-eval.md).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace morphkit::tools::posture_eval {

struct Args {
  std::vector<std::string> files;       ///< INPUT... TRUTH (positional, the last is the truth)
  std::string report;                   ///< --report: JSON; "" writes none
  std::string plot;                     ///< --plot: per-frame error PNG; "" draws none
  std::vector<std::string> trajectory;  ///< --trajectory JOINT FILE.png
  bool no_truth = false;                ///< --no-truth: FILES are RAW [OTHER...], no truth
  int verbosity = 0;
};

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::posture_eval
