// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "core/interpolation/rotation_assignment.h"
#include "formats/json_morph_frames.h"
#include "formats/report.h"
#include "tools/arap-interp/args.h"

namespace morphkit::tools::arap_interp {

/// The --report of arap-interp (docs/man/arap-interp.md, REPORT): the options, the rotation
/// assignment `r`, and per frame of `morph` its quality (inverted triangles, angles in degrees,
/// distortion, area change), with their worst values in "summary" and the wall times in seconds.
Report make_report(const Args& a, const MorphFrames& morph, const RotationAssignment& r,
                   double factorise_seconds, double frame_seconds);

}  // namespace morphkit::tools::arap_interp
