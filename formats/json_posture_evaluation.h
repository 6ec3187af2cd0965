// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The report of posture-eval (docs/formats.md, "Posture evaluation JSON").
#include <ostream>
#include <string>
#include <vector>

#include "core/posture/posture_error_profile.h"

namespace morphkit {

/// One evaluated input file.
struct EvaluatedPostures {
  std::string file;             ///< as given on the command line
  PostureErrorProfile profile;  ///< against the truth, metres
};

/// Writes {"type": "posture_evaluation", "version": 1, "truth", "frames", "inputs": [{"file",
/// "error_cm", "joints_cm": {<Joint>: cm, ...}, "frames_cm": [...]}]}, errors in centimetres
/// rounded to 1e-4 cm, keys in this fixed order (deterministic).
void write_posture_evaluation_json(std::ostream& out, const std::string& truth,
                                   const std::vector<EvaluatedPostures>& inputs);

}  // namespace morphkit
