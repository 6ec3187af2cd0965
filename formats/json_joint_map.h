// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "formats/bvh.h"

namespace morphkit {

/// Reads a BVH joint map (docs/formats.md, "BVH joint map JSON") into `options`: its
/// `joint_map` (BVH joint per Kinect joint, SDK order) and, when the file gives one, `scale`.
/// @throws FormatError "<file>: <JSON path>: <problem>" for a missing or unknown Kinect joint, a
/// non-string name or a non-positive scale.
void read_joint_map_json(const std::string& path, BvhOptions& options);

}  // namespace morphkit
