// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// posture-eval --no-truth: the plausibility figures of skeleton CSVs as a table and as JSON
/// (docs/formats.md, "Posture plausibility JSON").
#include <ostream>
#include <string>
#include <vector>

#include "core/posture/skeleton_plausibility.h"

namespace morphkit {

struct PlausibilityOfFile {
  std::string file;
  SkeletonPlausibility plausibility;
};

/// The table posture-eval prints: per file the mean bone-length variation (%), left/right
/// asymmetry (%), jitter (mm per frame^2) and displacement from the first file (cm), then the
/// variation per bone.
std::string plausibility_table(const std::vector<PlausibilityOfFile>& files);

/// The same figures as JSON, version 1; `raw` names the file displacements are measured from.
void write_plausibility_json(std::ostream& out, const std::string& raw,
                             const std::vector<PlausibilityOfFile>& files);

}  // namespace morphkit
