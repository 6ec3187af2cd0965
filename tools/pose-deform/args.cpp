// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/pose-deform/args.h"

#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::pose_deform {

void add_args(CLI::App& app, Args& a) {
  app.add_option("MESH", a.mesh, "Compatible mesh: calibration shape (source) and target")
      ->type_name("FILE")
      ->required()
      ->check(input_file());
  app.add_option("--skeleton", a.skeleton,
                 "Calibration-skeleton JSON of the source shape (- is stdin)")
      ->type_name("FILE")
      ->required()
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
    require_one_dash(Dash::stdin_input, "MESH, --skeleton, --posture",
                     {a.mesh, a.skeleton, a.posture});
  });
}

}  // namespace morphkit::tools::pose_deform
