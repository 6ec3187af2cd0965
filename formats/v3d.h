// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Visual3D / MotionMachine text exports (.v3d, UMONS) as 20-joint Kinect skeletons
/// (docs/formats.md, "V3D mocap").
#include <string>

#include "formats/place_mocap_clip.h"
#include "formats/skeleton_csv.h"

namespace morphkit {

/// Placement (rate, distance, floor_y) as for every mocap clip; the subject's first frame is
/// turned to face the camera (the lab frame has no forward axis).
struct V3dOptions : MocapPlacement {
  double scale = 1;  ///< file units to metres (the UMONS export is in metres)
  /// Frames per second of the file (it does not say; 179 is the Qualisys rate MotionMachine
  /// assumes for its .v3d samples).
  double source_rate = 179;
};

/// Reads a tab-separated V3D export: five header lines (source file per column; joint name per
/// column; column kind, LANDMARK for positions; processing; `ITEM` then the axis X, Y or Z per
/// column), then one line per frame (frame number, then the values). Positions are z up; they
/// are turned y up. The 21 UMONS joints (FHead, BHead, Neck, Thorax, LShoulder, ..., RFoot) map
/// to the 20 Kinect joints by a built-in table, Head being the midpoint of FHead and BHead.
/// @throws FormatError "<file>: line L: ..." for a missing header line, a joint the map needs
/// without X, Y and Z LANDMARK columns, a wrong field count, a value that is not a finite
/// number (with its column) or no frames.
SkeletonSequence read_v3d_skeletons(const std::string& path, const V3dOptions& options = {});

}  // namespace morphkit
