// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// posture-correct's command line (docs/man/posture-correct.md).
#include <string>

#include <CLI/CLI.hpp>

#include "core/posture/holt_filter.h"
#include "core/posture/one_euro_filter.h"
#include "core/posture/posture_corrector.h"

namespace morphkit::tools::posture_correct {

/// A model-free filter instead of the posture model (--method holt, one-euro).
enum class Filter { kNone, kHolt, kOneEuro };

struct Args {
  std::string model;              ///< MODEL.json (positional; none with a filter)
  std::string kinect = "-";       ///< KINECT.csv (positional, default stdin)
  std::string output = "-";       ///< -o: corrected skeleton CSV
  std::string report;             ///< --report: summary JSON; "" writes none
  std::string save_model;         ///< --save-model: the updated model; "" writes none
  bool with_reliability = false;  ///< --with-reliability
  bool thesis_weights = false;    ///< --thesis-weights: eq. 5.10-5.13 mixture weights
  bool fixed_weights = false;     ///< --fixed-weights: no per-joint precisions
  /// --streaming: correct each frame as it is read even from a file; without it a file is read
  /// whole first (the subject's bones estimated from every frame); stdin always streams.
  bool streaming = false;
  PostureCorrectorOptions corrector;
  std::string method = "gp";  ///< --method
  Filter filter = Filter::kNone;
  HoltFilterOptions holt;         ///< --holt-smoothing, ... (the SDK's default preset)
  OneEuroFilterOptions one_euro;  ///< --min-cutoff, --beta, --derivative-cutoff
  int verbosity = 0;
};

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::posture_correct
