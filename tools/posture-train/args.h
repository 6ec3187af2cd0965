// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// posture-train's command line (docs/man/posture-train.md).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/posture/posture_model.h"

namespace morphkit::tools::posture_train {

struct Args {
  std::vector<std::string> pairs;  ///< --pair KINECT MOCAP, flattened, repeatable
  std::string list;                ///< --list: a pair list file (docs/formats.md); "" reads none
  std::string output;              ///< -o: the model (binary for a .mkgp name), required
  std::string report;              ///< --report: per-joint statistics JSON; "" writes none
  PostureModelOptions model;       ///< --regions, --samples, --nearest, --budget, --seed, --full
  int seed = 1;                    ///< --seed (copied into model.mixture.seed)
  int verbosity = 0;               ///< -v count
};

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::posture_train
