// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// MSR Action3D skeleton files (docs/formats.md, "MSR Action3D skeleton text").
#include <string>

#include "formats/skeleton_csv.h"

namespace morphkit {

/// Reads an MSR Action3D `*_skeleton3D.txt` file: per line `x y z confidence` (metres, Kinect
/// camera space; confidence in [0, 1]), 20 lines per frame in MSR's joint order, mapped to the
/// Kinect v1 SDK order. States: confidence >= 0.5 tracked (2), below inferred (1), and a joint at
/// exactly (0, 0, 0) not tracked (0). Frame i is at time i / rate.
/// @param rate  frames per second, > 0 (the dataset was captured at 15)
/// @throws FormatError "<file>: line L: ..." for a wrong field count, a value that is not a
/// finite number (with its column), a confidence outside [0, 1], a last frame with fewer than 20
/// lines, or no lines.
SkeletonSequence read_msr_action3d_skeletons(const std::string& path, double rate = 15);

}  // namespace morphkit
