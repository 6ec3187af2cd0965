// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// pose-deform's command line (docs/man/pose-deform.md); the deformation defaults are those of
/// PoseDeformOptions, bound directly.
#include <string>

#include <CLI/CLI.hpp>

#include "core/deform/pose_deformer.h"
#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::pose_deform {

struct Args {
  std::string mesh;            ///< MESH: compatible mesh, source = the calibration shape
  std::string skeleton;        ///< --skeleton: calibration-skeleton JSON
  std::string posture = "-";   ///< --posture: skeleton CSV ("-" is stdin)
  long long frame = -1;        ///< --frame: the `frame` value of the row to use; -1 = first row
  std::string camera = "orthographic";  ///< --camera orthographic|pinhole
  double focal = 0;            ///< --focal: pinhole focal length in pixels; 0 = fitted
  double scale = 0;            ///< --scale: pixels per metre (or focal); 0 = fitted
  std::vector<double> offset;  ///< --offset X,Y in pixels, with --scale
  std::string output = "-";    ///< -o: the posed compatible mesh
  std::string report;          ///< --report: metrics JSON
  PoseDeformOptions deform;
  int verbosity = 0;
};

inline void add_args(CLI::App& app, Args& a) {
  app.add_option("MESH", a.mesh, "Compatible mesh: calibration shape (source) and target")
      ->type_name("FILE")
      ->required()
      ->check(input_file());
  app.add_option("--skeleton", a.skeleton, "Calibration-skeleton JSON of the source shape")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("--posture", a.posture, "Skeleton CSV holding the pose (- is stdin)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(input_file());
  app.add_option("--frame", a.frame, "The CSV row whose frame column is K (default: the first)")
      ->type_name("K");
  app.add_option("--camera", a.camera, "Joint camera")
      ->check(CLI::IsMember({"orthographic", "pinhole"}))
      ->capture_default_str();
  app.add_option("--focal", a.focal, "Pinhole focal length in pixels (default: fitted)")
      ->check(CLI::PositiveNumber);
  app.add_option("--scale", a.scale, "Camera scale in pixels per metre, with --offset")
      ->check(CLI::PositiveNumber);
  app.add_option("--offset", a.offset, "Camera offset X,Y in pixels, with --scale")
      ->delimiter(',')
      ->expected(2);
  app.add_option("--blend-width", a.deform.blend_width,
                 "Skinning blend band at each joint, fraction of the shorter bone")
      ->check(CLI::Range(0.0, 0.5))
      ->capture_default_str();
  app.add_option("--arap-iterations", a.deform.arap_iterations,
                 "ARAP iterations on the blend bands (0: plain skinning)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("-o,--output", a.output, "Posed compatible-mesh JSON to write (- is stdout)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(output_file());
  app.add_option("--report", a.report, "Write metrics (camera, parts, overlaps) as JSON")
      ->type_name("FILE")
      ->check(output_file());
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    if ((a.scale > 0) != !a.offset.empty()) {
      throw CLI::ValidationError("--scale, --offset", "give both or neither");
    }
    if (a.focal > 0 && a.camera != "pinhole") {
      throw CLI::ValidationError("--focal", "needs --camera pinhole");
    }
    if (a.focal > 0 && a.scale > 0) throw CLI::ValidationError("--focal", "conflicts with --scale");
    if (a.mesh == "-" && a.posture == "-") {
      throw CLI::ValidationError("MESH, --posture", "only one of them can be stdin");
    }
  });
}

}  // namespace morphkit::tools::pose_deform
