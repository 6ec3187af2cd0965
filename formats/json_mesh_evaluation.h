// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/triangulation/mesh_evaluation.h"

namespace morphkit {

/// The scalar metrics of a MeshEvaluation by their dotted keys in the metrics JSON, in output
/// order ("vertices", "source.min_angle", "edge_deformation.p90", ...), plus the shorthands that
/// summarise both meshes: "min_angle" (smaller of the two), "pct_le_10", "pct_le_15",
/// "pct_le_20" (larger of the two). ct-eval's --require reads these keys.
std::vector<std::pair<std::string, double>> mesh_evaluation_metrics(const MeshEvaluation& e);

/// Writes the metrics JSON of ct-eval (docs/formats.md, "type": "mesh_evaluation",
/// "version": 1): the metrics above nested by their dots, and per distribution its "histogram"
/// {"bin_width", "counts"}; when e.modulus_bound is set, "modulus_bound" {"distortion",
/// "vertices", "angle"}; with `per_triangle`, also the E of every triangle. Numbers rounded to
/// 10 significant digits; fixed key order.
void write_mesh_evaluation_json(std::ostream& out, const MeshEvaluation& e,
                                const std::string& input_file, bool per_triangle = false);

}  // namespace morphkit
