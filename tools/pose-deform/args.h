// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// pose-deform's command line (docs/man/pose-deform.md); the deformation defaults are those of
/// PoseDeformOptions, bound directly.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/deform/pose_deformer.h"

namespace morphkit::tools::pose_deform {

struct Args {
  std::string mesh;           ///< MESH: compatible mesh, source = the calibration shape
  std::string skeleton;       ///< --skeleton: calibration-skeleton JSON (required, "-" is stdin)
  std::string posture = "-";  ///< --posture: skeleton CSV ("-" is stdin)
  long long frame = -1;       ///< --frame: the `frame` value of the row to use; -1 = first row
  std::string camera = "orthographic";  ///< --camera orthographic|pinhole
  double focal = 0;                     ///< --focal: pinhole focal length in pixels; 0 = fitted
  double scale = 0;                     ///< --scale: pixels per metre (or focal); 0 = fitted
  std::vector<double> offset;           ///< --offset X,Y in pixels, with --scale
  std::string output = "-";             ///< -o: the posed compatible mesh
  std::string report;                   ///< --report: metrics JSON
  PoseDeformOptions deform;
  int verbosity = 0;
};

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::pose_deform
