// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Acclaim ASF skeleton + AMC motion (CMU, HDM05) as 20-joint Kinect skeletons (docs/formats.md,
/// "ASF/AMC mocap").
#include <string>

#include "formats/place_mocap_clip.h"
#include "formats/skeleton_csv.h"

namespace morphkit {

/// Placement (rate, distance, floor_y) as for every mocap clip; the subject's first frame is
/// turned to face the camera (ASF has no forward axis).
struct AsfAmcOptions : MocapPlacement {
  /// File units to metres; 0 takes the ASF's `:units length L`: 0.0254 / L (L = 0.45, the CMU
  /// and HDM05 value, gives 0.056444; no length line means inches).
  double scale = 0;
  double source_rate = 120;  ///< AMC frames per second (not in the file; CMU and HDM05 use 120)
};

/// Reads an ASF skeleton and an AMC motion of it and maps the bones to the 20 Kinect joints with
/// the built-in CMU/HDM05 map (root, lowerback, lowerneck, head, lclavicle, lhumerus, lradius,
/// lwrist, lhipjoint, lfemur, ltibia, lfoot and the r... bones; a Kinect joint is the end of its
/// bone, HipCenter the root position). Forward kinematics as in the Acclaim format: per bone
/// L = C M C⁻¹ with C from its `axis` and M its AMC rotations in `dof` order; the bone ends at
/// its start plus the accumulated rotation of length × direction.
/// @throws FormatError "<file>: line L: ..." for a malformed section, a bone the map needs that
/// the ASF lacks, an AMC line for an unknown bone, the wrong number of values, a non-number, or a
/// frame missing a bone.
SkeletonSequence read_asf_amc_skeletons(const std::string& asf_path, const std::string& amc_path,
                                        const AsfAmcOptions& options = {});

}  // namespace morphkit
