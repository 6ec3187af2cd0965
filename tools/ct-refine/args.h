// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-refine's command line (docs/man/ct-refine.md); the defaults are those of
/// CompatibleRefinementOptions, bound directly so that they cannot drift.
#include <string>

#include <CLI/CLI.hpp>

#include "core/refinement/compatible_refinement.h"

namespace morphkit::tools::ct_refine {

struct Args {
  std::string input = "-";   ///< MESH: compatible-mesh JSON or "-" (stdin)
  std::string output = "-";  ///< -o: refined compatible-mesh JSON; "-" is stdout
  std::string report;        ///< --report: metrics JSON; "" writes none
  std::string picture;       ///< --picture: PNG of both meshes; "" writes none
  CompatibleRefinementOptions refine;
  int verbosity = 0;
};

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::ct_refine
