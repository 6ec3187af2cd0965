// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-triangulate's command line (docs/man/ct-triangulate.md), separate from main.cpp so that
/// tests/tools/ct_triangulate_args_test.cpp can parse argument lists without running the tool.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/triangulation/compatible_triangulation.h"
#include "formats/read_polygon.h"

namespace morphkit::tools::ct_triangulate {

struct Args {
  std::string source;             ///< SOURCE: polygon JSON, silhouette image, or "-" (stdin, JSON)
  std::string target;             ///< TARGET: same kinds; at most one input is "-"
  std::vector<std::string> more;  ///< MORE...: further shapes of a keyframe sequence (K > 2)
  std::string output = "-";       ///< -o: compatible-mesh JSON; "-" is stdout
  std::string obj_prefix;    ///< --obj: PREFIX_source.obj and PREFIX_target.obj; "" writes none
  bool pixel_frame = false;  ///< --pixel-frame: OBJ files keep a silhouette's y-down pixels
  std::string source_image;  ///< --source-image: texture named by the source OBJ; "" none
  std::string target_image;  ///< --target-image: texture named by the target OBJ; "" none
  std::string image_frame;   ///< --image-frame WxH: the mesh's pixel frame; "" = each image's size
  std::string report;        ///< --report: metrics JSON; "" writes none
  std::string picture;       ///< --picture: PNG of both meshes; "" writes none
  std::string anchors;       ///< --anchors: anchor pairs JSON; "" uses no anchors
  int vertices = 0;  ///< --vertices: resample both to N; 0 keeps equal counts or uses the max
  std::string match = "features";  ///< --match: "features" or "arclength" (resampled pairs)
  SilhouetteOptions silhouette;    ///< --simplify, --threshold, --min-area (defaults there)
  CompatibleTriangulationOptions triangulation;  ///< --optimal-max, --max-steiner (defaults there)
  bool check = false;  ///< --check: also check the mesh as re-read from its JSON text
  int verbosity = 0;   ///< -v count
};

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::ct_triangulate
