// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/skeleton_csv.h"

namespace morphkit {

/// Reads a UTKinect-Action3D skeleton file (joints_sXX_eYY.txt): per line a frame number, then
/// 20 x (x y z) in metres in Kinect v1 SDK order, separated by white space. Frame numbers may
/// repeat (the dataset has duplicated frames), so `times` is frame / 30 without a monotonicity
/// check, and `states` is empty.
/// @throws FormatError "<file>: line L: ..." for a wrong field count, a non-number or no lines.
SkeletonSequence read_utkinect_skeletons(const std::string& path);

}  // namespace morphkit
