// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/skeleton_csv.h"

namespace morphkit {

/// How read_utkinect_skeletons() treats the dataset's frame numbers.
struct UtkinectOptions {
  /// false: every line, frame numbers as written (they repeat; posture-sim --calibrate). true:
  /// times strictly increasing, as the skeleton CSV requires: of lines with the same frame number
  /// the first is kept, and a frame number below the previous one is refused.
  bool increasing = false;
  double rate = 30;  ///< time = frame / rate (the dataset's frame numbers are 30 Hz video frames)
};

/// Reads a UTKinect-Action3D skeleton file (joints_sXX_eYY.txt): per line a frame number, then
/// 20 x (x y z) in metres in Kinect v1 SDK order, separated by white space. Frame numbers may
/// repeat (the dataset has duplicated frames) and skip (gaps keep their times), `times` is
/// frame / rate, and `states` is empty (the dataset has none).
/// @throws FormatError "<file>: line L: ..." for a wrong field count, a non-number (with its
/// column), with options.increasing a frame number below the previous, or no lines.
SkeletonSequence read_utkinect_skeletons(const std::string& path,
                                         const UtkinectOptions& options = {});

}  // namespace morphkit
