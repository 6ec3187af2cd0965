// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-refine/args.h"

#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::ct_refine {

void add_args(CLI::App& app, Args& a) {
  app.add_option("MESH", a.input, "Compatible-mesh JSON to refine (- is stdin)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(input_file());
  app.add_option("-o,--output", a.output, "Refined compatible-mesh JSON to write (- is stdout)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(output_file());
  app.add_option("--min-angle", a.refine.min_angle_deg,
                 "Target smallest angle in degrees (per mesh at most its corner limit)")
      ->type_name("DEG")
      ->capture_default_str()
      ->check(CLI::Range(0.001, 59.999));
  app.add_option("--max-steiner", a.refine.max_steiner, "Most Steiner points to add")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000000));
  app.add_option("--max-edge", a.refine.max_edge,
                 "Split edges longer than L (mesh units) in either mesh; 0 = no limit")
      ->type_name("L")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.0e300));
  app.add_option("--max-iterations", a.refine.max_iterations, "Most refinement rounds")
      ->type_name("K")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000000));
  app.add_flag("--keep-boundary", a.refine.keep_boundary,
               "Never split boundary edges (the boundary keeps exactly its vertices)");
  app.add_flag("!--no-remesh", a.refine.remesh,
               "When the local operations miss the target, do not retry from a compatible "
               "isotropic remeshing");
  app.add_flag("!--no-coarsen", a.refine.coarsen,
               "Keep every Steiner point the refinement added (no final removal of those the "
               "result does without)");
  app.add_option("--subdivisions", a.refine.subdivisions,
                 "When the target is missed, refine again from the best mesh subdivided "
                 "(every edge split at its midpoint), up to N times; 0 = never")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(0, 8));
  app.add_option("--report", a.report, "Write metrics (angles, operations, stop reason) as JSON")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--picture", a.picture, "Write a PNG of both refined meshes side by side")
      ->type_name("FILE.png")
      ->check(output_file());
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    require_one_dash(Dash::stdout_output, "-o, --report, --picture",
                     {a.output, a.report, a.picture});
  });
}

}  // namespace morphkit::tools::ct_refine
