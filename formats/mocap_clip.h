// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Any mocap clip the project reads, by file extension (docs/formats.md, "Mocap clips").
#include <string>

#include "formats/bvh.h"
#include "formats/skeleton_csv.h"

namespace morphkit {

/// BvhOptions (placement; scale, 0 = the format's own unit; joint_map, BVH only) plus what the
/// other formats need.
struct MocapClipOptions : BvhOptions {
  /// The ASF skeleton of an .amc clip; empty takes the one .asf file in the clip's folder.
  std::string asf;
  /// Frames per second of an .amc or .v3d clip (neither file says); 0 takes the format's
  /// default: 120 for AMC (CMU, HDM05), 179 for V3D (MotionMachine's). BVH has its frame time.
  double source_rate = 0;
};

/// Reads a mocap clip as 20-joint Kinect skeletons placed in Kinect camera space at
/// options.rate: `.bvh` by read_bvh_skeletons(), `.amc` (with its ASF) by
/// read_asf_amc_skeletons(), `.v3d` by read_v3d_skeletons(); the extension is matched without
/// regard to case.
/// @throws FormatError for an unknown extension, an .amc without exactly one .asf beside it (and
/// no options.asf), a joint map given for another format than BVH, and every reader's errors.
SkeletonSequence read_mocap_clip(const std::string& path, const MocapClipOptions& options = {});

}  // namespace morphkit
