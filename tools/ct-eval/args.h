// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-eval's command line (docs/man/ct-eval.md).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/triangulation/mesh_evaluation.h"

namespace morphkit::tools::ct_eval {

struct Args {
  std::string input = "-";           ///< MESH: compatible-mesh JSON or "-" (stdin)
  std::string output = "-";          ///< -o: metrics JSON; "-" is stdout
  std::vector<std::string> require;  ///< --require KEY OP VALUE, repeatable
  std::string picture;               ///< --picture: PNG of both meshes by angle quality
  std::string color_by = "angle";    ///< --color-by: picture colours, "angle" or "distortion" (E)
  std::string histogram;             ///< --histogram: PNG of the E distribution
  bool per_triangle = false;         ///< --per-triangle: E of every triangle in the JSON
  bool modulus_bound = false;        ///< --modulus-bound: the bound of modulus_angle_bound()
  MeshEvaluationOptions evaluation;
  int verbosity = 0;
};

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::ct_eval
