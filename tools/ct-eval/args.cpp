// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-eval/args.h"

#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"
#include "tools/ct-eval/requirements.h"

namespace morphkit::tools::ct_eval {

void add_args(CLI::App& app, Args& a) {
  app.add_option("MESH", a.input, "Compatible-mesh JSON to evaluate (- is stdin)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(input_file());
  app.add_option("-o,--output", a.output, "Metrics JSON to write (- is stdout)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(output_file());
  app.add_option("--require", a.require,
                 "Exit 1 unless KEY OP VALUE holds, e.g. \"min_angle>=15\" (repeatable)")
      ->type_name("\"KEY>=VALUE\"")
      ->check(CLI::Validator(
          [](std::string& text) {
            Requirement r;
            return parse_requirement(text, r);
          },
          ""));
  app.add_option("--picture", a.picture, "Write a PNG of both meshes, thin triangles highlighted")
      ->type_name("FILE.png")
      ->check(output_file());
  app.add_option("--color-by", a.color_by,
                 "Colour the --picture triangles by angle quality or by the edge deformation E")
      ->type_name("angle|distortion")
      ->capture_default_str()
      ->check(CLI::IsMember({"angle", "distortion"}));
  app.add_option("--histogram", a.histogram, "Write a PNG histogram of the edge deformation E")
      ->type_name("FILE.png")
      ->check(output_file());
  app.add_option("--bins", a.evaluation.histogram_bins, "Histogram bins")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--e-max", a.evaluation.histogram_max, "E histogram range [0, MAX]")
      ->type_name("MAX")
      ->capture_default_str()
      ->check(CLI::Range(1e-9, 1e9));
  app.add_flag("--per-triangle", a.per_triangle, "Also list E of every triangle in the JSON");
  app.add_flag("--modulus-bound", a.modulus_bound,
               "Also bound the smallest angle that any compatible mesh of these two boundaries "
               "can reach, from quadrilateral moduli (at most 32 input vertices)");
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    require_one_dash(Dash::stdout_output, "-o, --picture, --histogram",
                     {a.output, a.picture, a.histogram});
  });
}

}  // namespace morphkit::tools::ct_eval
