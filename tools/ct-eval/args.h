// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-eval's command line (docs/man/ct-eval.md).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/triangulation/mesh_evaluation.h"
#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/verbosity_flag.h"
#include "tools/ct-eval/requirements.h"

namespace morphkit::tools::ct_eval {

struct Args {
  std::string input = "-";   ///< MESH: compatible-mesh JSON or "-" (stdin)
  std::string output = "-";  ///< -o: metrics JSON; "-" is stdout
  std::vector<std::string> require;  ///< --require KEY OP VALUE, repeatable
  std::string picture;       ///< --picture: PNG of both meshes by angle quality
  std::string color_by = "angle";  ///< --color-by: picture colours, "angle" or "distortion" (E)
  std::string histogram;     ///< --histogram: PNG of the E distribution
  bool per_triangle = false; ///< --per-triangle: E of every triangle in the JSON
  bool modulus_bound = false;  ///< --modulus-bound: the bound of modulus_angle_bound()
  MeshEvaluationOptions evaluation;
  int verbosity = 0;
};

inline void add_args(CLI::App& app, Args& a) {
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
  app.add_option("--picture", a.picture,
                 "Write a PNG of both meshes, thin triangles highlighted")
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
    if ((a.output == "-") + (a.picture == "-") + (a.histogram == "-") > 1) {
      throw CLI::ValidationError("-o, --picture, --histogram",
                                 "at most one of them can be - (stdout)");
    }
  });
}

}  // namespace morphkit::tools::ct_eval
