// SPDX-License-Identifier: GPL-3.0-or-later
// ct-triangulate: compatible triangulation of two shapes (docs/man/ct-triangulate.md).
#include <algorithm>
#include <chrono>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/triangulation/compatible_triangulation_of_parts.h"
#include "core/triangulation/mesh_components.h"
#include "core/triangulation/mesh_quality.h"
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
#include "tools/ct-triangulate/keyframe_sequence.h"
#include "tools/ct-triangulate/shape_pair.h"
#include "tools/ct-triangulate/write_obj_pair.h"

namespace morphkit::tools::ct_triangulate {
namespace {

constexpr const char* kTool = "ct-triangulate";

Report make_report(const Args& a, const Correspondence& c, const CompatibleMesh& mesh,
                   const CompatibleTriangulationStats& stats, const CompatibleCutStats& cuts,
                   double seconds) {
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
  if (!mesh.holes.empty()) {  // only with holes, so that reports on simple shapes stay as they were
    const int parts = static_cast<int>(mesh_components(mesh).size());
    if (parts > 1) r.set("parts", parts);
    r.set("holes", static_cast<int>(mesh.holes.size()) + 1 - parts);
    r.set("stats.straight_cuts", cuts.straight_cuts);
    r.set("stats.link_cuts", cuts.link_cuts);
    r.set("stats.cut_steiner", cuts.cut_steiner);
  }
  r.set("seconds", seconds);  // wall time: the one non-deterministic field, never in the mesh JSON
  return r;
}

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  if (!a.more.empty()) return run_keyframe_sequence(a, log);
  const ShapePair shapes = read_shape_pair(a, log);
  const PolygonInput &src = shapes.source, &tgt = shapes.target;
  log.info("read " + std::to_string(src.polygon.rows()) + " and " +
           std::to_string(tgt.polygon.rows()) + " vertices (" + src.kind + ", " + tgt.kind + "), " +
           std::to_string(src.holes.size()) + " and " + std::to_string(tgt.holes.size()) +
           " holes" +
           (shapes.P.size() > 1 ? " in part 0, " + std::to_string(shapes.P.size()) + " parts"
                                : std::string()));
  const Correspondence& c = shapes.outer;
  const std::string n = std::to_string(c.source.rows());
  log.info("correspondence: " + c.method + ", " + n + " vertices" +
           (c.target_reversed ? ", target reversed" : "") +
           (c.method == "automatic" ? ", target shift " + std::to_string(c.target_shift) : ""));
  for (const std::string& line : shapes.lines) log.info(line);

  CompatibleTriangulationOptions options = a.triangulation;
  CompatibleTriangulationStats stats;
  CompatibleCutStats cuts;
  ProgressBar bar(log, "triangulating");
  options.progress = bar.callback();
  const auto start = std::chrono::steady_clock::now();
  const bool simple = shapes.P.size() == 1 && shapes.P[0].holes.empty();
  const CompatibleMesh mesh = simple ? compatible_triangulation(c.source, c.target, options, &stats)
                                     : with_input_context(a.source + " -> " + a.target, [&] {
                                         return compatible_triangulation_of_parts(
                                             shapes.P, shapes.Q, options, &stats, &cuts);
                                       });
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
  const Report report = make_report(a, c, mesh, stats, cuts, seconds.count());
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
      kTool,
      "Compatible triangulation of two shapes (polygons with holes, or silhouettes), or of a "
      "keyframe sequence of more",
      argc, argv, [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
