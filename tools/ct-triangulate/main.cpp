// SPDX-License-Identifier: GPL-3.0-or-later
// ct-triangulate: compatible triangulation of two shapes (docs/man/ct-triangulate.md).
#include <algorithm>
#include <chrono>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/geometry/validate_polygon.h"
#include "core/triangulation/compatible_triangulation.h"
#include "core/triangulation/correspondence.h"
#include "core/triangulation/mesh_quality.h"
#include "formats/json_anchors.h"
#include "formats/json_compatible_mesh.h"
#include "formats/mesh_picture.h"
#include "formats/report.h"
#include "formats/write_file_atomically.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/mesh_quality_report.h"
#include "tools/common/progress_bar.h"
#include "tools/common/require_valid_mesh.h"
#include "tools/common/run_tool.h"
#include "tools/common/warn_degenerate_triangles.h"
#include "tools/ct-triangulate/args.h"
#include "tools/ct-triangulate/write_obj_pair.h"

namespace morphkit::tools::ct_triangulate {
namespace {

constexpr const char* kTool = "ct-triangulate";

Correspondence correspond(const Points2& P, const Points2& Q, const Args& a) {
  const int n = a.vertices > 0 ? a.vertices : static_cast<int>(std::max(P.rows(), Q.rows()));
  if (!a.anchors.empty()) {
    const std::vector<AnchorPair> anchors = read_anchors(a.anchors, P, Q);
    return with_input_context(a.anchors, [&] { return resample_with_anchors(P, Q, anchors, n); });
  }
  if (P.rows() != Q.rows() || a.vertices > 0) {
    return with_input_context(
        a.source + " -> " + a.target,
        [&] {
          return a.match == "features" ? feature_correspondence(P, Q, n)
                                       : automatic_correspondence(P, Q, n);
        },
        "try a larger --vertices");
  }
  if ((signed_area2(P) > 0) != (signed_area2(Q) > 0)) {
    throw InvalidInput(a.target + ": its orientation is opposite to that of " + a.source +
                       " (hint: reverse one vertex order, or pass --vertices N to match "
                       "the boundaries automatically)");
  }
  return Correspondence{P, Q, "identity"};
}

Report make_report(const Args& a, const Correspondence& c, const CompatibleMesh& mesh,
                   const CompatibleTriangulationStats& stats, double seconds) {
  Report r;
  r.set("tool", kTool);
  r.set("source.file", a.source);
  r.set("target.file", a.target);
  r.set("correspondence.method", c.method);
  r.set("correspondence.vertices", static_cast<int>(c.source.rows()));
  r.set("correspondence.target_reversed", c.target_reversed);
  if (c.method == "automatic") r.set("correspondence.target_shift", c.target_shift);
  set_mesh_quality(r, mesh_quality(mesh));
  r.set("stats.common_diagonal_splits", stats.common_diagonal_splits);
  r.set("stats.link_path_splits", stats.link_path_splits);
  r.set("stats.leaves", stats.leaves);
  r.set("stats.optimal_leaves", stats.optimal_leaves);
  r.set("stats.overlay_leaves", stats.overlay_leaves);
  r.set("stats.link_path_steiner", stats.link_path_steiner);
  r.set("stats.interior_steiner", stats.interior_steiner);
  r.set("seconds", seconds);  // wall time: the one non-deterministic field, never in the mesh JSON
  return r;
}

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  const auto read = [&](const std::string& file) {
    PolygonInput in = read_polygon(file, a.silhouette);
    validate_polygon(in.polygon, file);
    return in;
  };
  const PolygonInput src = read(a.source), tgt = read(a.target);
  log.info("read " + std::to_string(src.polygon.rows()) + " and " +
           std::to_string(tgt.polygon.rows()) + " vertices (" + src.kind + ", " + tgt.kind + ")");

  const Correspondence c = correspond(src.polygon, tgt.polygon, a);
  const std::string n = std::to_string(c.source.rows());
  log.info("correspondence: " + c.method + ", " + n + " vertices" +
           (c.target_reversed ? ", target reversed" : "") +
           (c.method == "automatic" ? ", target shift " + std::to_string(c.target_shift) : ""));

  CompatibleTriangulationOptions options = a.triangulation;
  CompatibleTriangulationStats stats;
  ProgressBar bar(log, "triangulating");
  options.progress = bar.callback();
  const auto start = std::chrono::steady_clock::now();
  const CompatibleMesh mesh = compatible_triangulation(c.source, c.target, options, &stats);
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  bar.finish();

  const auto image = [](const PolygonInput& in, const std::string& f) {
    return in.kind == "image" ? f : std::string();
  };
  const MeshProvenance provenance{
      a.source,        a.target,         image(src, a.source), image(tgt, a.target),
      src.image_width, src.image_height, tgt.image_width,      tgt.image_height};
  require_valid_mesh(mesh);
  std::ostringstream json;
  write_compatible_mesh_json(json, mesh, provenance);
  if (a.check) require_valid_mesh(mesh, json.str());
  const Report report = make_report(a, c, mesh, stats, seconds.count());
  warn_degenerate_triangles(log, mesh_quality(mesh));
  log.info("valid mesh: " + std::to_string(mesh.source.rows()) + " vertices, " +
           std::to_string(mesh.triangles.rows()) + " triangles");
  log.detail("splits: " + std::to_string(stats.common_diagonal_splits) + " by diagonals, " +
             std::to_string(stats.link_path_splits) + " by link paths; " +
             std::to_string(stats.leaves) + " leaves; " + std::to_string(seconds.count()) + " s");

  // Everything is computed; stdout (the usual -o) goes last so that a failed file leaves it empty.
  if (!a.obj_prefix.empty()) write_obj_pair(a, mesh, src.kind == "image");  // reads the textures
  if (!a.picture.empty()) {
    MeshPictureOptions picture;
    picture.y_down = src.kind == "image";
    write_mesh_picture(a.picture, mesh, picture);
  }
  if (!a.report.empty()) write_bytes_atomically(a.report, report.to_json());
  write_bytes_atomically(a.output, json.str());
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::ct_triangulate

int main(int argc, char** argv) {
  using namespace morphkit::tools::ct_triangulate;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Compatible triangulation of two simple polygons or silhouettes", argc, argv,
      [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
