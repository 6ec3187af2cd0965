// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// ct-triangulate SOURCE TARGET MORE...: one compatible mesh of a keyframe sequence of K > 2
/// shapes.
#include <string>
#include <vector>

#include "core/geometry/polygon.h"
#include "formats/read_polygon.h"
#include "tools/common/log.h"
#include "tools/ct-triangulate/args.h"

namespace morphkit::tools::ct_triangulate {

/// The K shapes as read and with corresponding vertices.
struct ShapeSequence {
  std::vector<std::string> files;    ///< SOURCE, TARGET, MORE... in order
  std::vector<PolygonInput> inputs;  ///< as read (notes already printed)
  std::vector<Points2> shapes;       ///< K polygons with N corresponding rows each
  std::string method;                ///< "identity" or "automatic"
};

/// Reads every shape (read_shape()), refuses holes (exit 3, naming the file), and makes the
/// vertices correspond across all K: unchanged when every count is equal, every orientation the
/// first one's and no --vertices ("identity"); else every shape is matched to the first by
/// automatic_correspondence() at --vertices (default the largest count), which resamples the
/// first shape the same way each time, so shape j and shape k correspond through it (the
/// correspondence is consistent around any cycle). --match features matches two shapes only.
/// @throws InvalidInput / FormatError naming the file and the problem (exit code 3).
ShapeSequence read_shape_sequence(const Args& a, const Log& log);

/// Triangulates the sequence (keyframe_triangulation()), checks it, and writes the version 3
/// mesh JSON (-o), the report (--report) with the Steiner count and the smallest angle over all
/// K meshes. @return the exit code, 0.
int run_keyframe_sequence(const Args& a, const Log& log);

}  // namespace morphkit::tools::ct_triangulate
