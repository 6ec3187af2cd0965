// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/mesh_quality_report.h"

#include <string>

namespace morphkit::tools {
namespace {

void set_angles(Report& report, const std::string& mesh, const AngleStats& s) {
  report.set(mesh + ".min_angle", s.min_angle);
  report.set(mesh + ".pct_le_10", s.pct_le_10);
  report.set(mesh + ".pct_le_15", s.pct_le_15);
  report.set(mesh + ".pct_le_20", s.pct_le_20);
  report.set(mesh + ".degenerate_triangles", s.degenerate_triangles);
}

}  // namespace

void set_mesh_quality(Report& report, const MeshQuality& quality) {
  report.set("vertices", quality.vertices);
  report.set("steiner_points", quality.steiner_points);
  report.set("triangles", quality.triangles);
  set_angles(report, "source", quality.source);
  set_angles(report, "target", quality.target);
  report.set("mean_edge_deformation", quality.mean_edge_deformation);
}

}  // namespace morphkit::tools
