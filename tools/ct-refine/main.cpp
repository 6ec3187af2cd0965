// SPDX-License-Identifier: GPL-3.0-or-later
// ct-refine: improves the triangle quality of a compatible mesh (docs/man/ct-refine.md).
#include <chrono>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/refinement/compatible_refinement.h"
#include "core/triangulation/mesh_quality.h"
#include "formats/input_name.h"
#include "formats/json_compatible_mesh.h"
#include "formats/mesh_picture.h"
#include "formats/read_compatible_mesh_file.h"
#include "formats/report.h"
#include "formats/write_file_atomically.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/mesh_quality_report.h"
#include "tools/common/progress_bar.h"
#include "tools/common/require_valid_mesh.h"
#include "tools/common/run_tool.h"
#include "tools/common/warn_degenerate_triangles.h"
#include "tools/ct-refine/args.h"

namespace morphkit::tools::ct_refine {
namespace {

constexpr const char* kTool = "ct-refine";

std::string degrees(double d) {
  std::ostringstream s;
  s.precision(4);
  s << d;
  return s.str();
}

Report make_report(const Args& a, const MeshQuality& before, const CompatibleRefinementResult& r,
                   double seconds) {
  Report report;
  report.set("tool", kTool);
  report.set("input.file", a.input);
  report.set("input.vertices", before.vertices);
  report.set("input.steiner_points", before.steiner_points);
  report.set("input.triangles", before.triangles);
  report.set("input.source.min_angle", before.source.min_angle);
  report.set("input.target.min_angle", before.target.min_angle);
  set_mesh_quality(report, mesh_quality(r.mesh));
  report.set("source.corner_limit", r.corner_limit[0]);
  report.set("source.target_angle", r.target_angle[0]);
  report.set("target.corner_limit", r.corner_limit[1]);
  report.set("target.target_angle", r.target_angle[1]);
  report.set("compatible_corner_limit", r.compatible_corner_limit);
  report.set("target_met", r.target_met);
  report.set("stop_reason", r.stop_reason);
  report.set("remeshed", r.remeshed);
  report.set("subdivisions", r.subdivisions);
  report.set("stats.flips", r.flips);
  report.set("stats.splits", r.splits);
  report.set("stats.boundary_splits", r.boundary_splits);
  report.set("stats.insertions", r.insertions);
  report.set("stats.collapses", r.collapses);
  report.set("stats.coarsened", r.coarsened);
  report.set("stats.moves", r.moves);
  report.set("stats.remaps", r.remaps);
  report.set("stats.polishes", r.polishes);
  report.set("stats.iterations", r.iterations);
  report.set("seconds", seconds);  // wall time: the one non-deterministic field
  return report;
}

int run(Args& a) {
  const Log log(kTool, a.verbosity);
  MeshProvenance provenance;
  const CompatibleMesh input = read_compatible_mesh_file(a.input, &provenance, kTool);
  const std::string name = input_name(a.input);
  if (!input.layers.empty()) {
    // Refinement changes the triangles, so per-triangle depth and parts would no longer apply.
    throw InvalidInput(
        name + ": a layered (posed) mesh cannot be refined; run ct-refine before pose-deform");
  }
  const MeshQuality before = mesh_quality(input);
  log.info("read " + std::to_string(before.vertices) + " vertices, " +
           std::to_string(before.triangles) + " triangles; min angle " +
           degrees(before.source.min_angle) + " / " + degrees(before.target.min_angle));

  ProgressBar bar(log, "refining");
  a.refine.progress = bar.callback();
  const auto start = std::chrono::steady_clock::now();
  const CompatibleRefinementResult r =
      with_input_context(name, [&] { return refine_compatible_mesh(input, a.refine); });
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  bar.finish();

  std::ostringstream json;
  write_compatible_mesh_json(json, r.mesh, provenance);
  require_valid_mesh(r.mesh, json.str());
  const MeshQuality after = mesh_quality(r.mesh);
  warn_degenerate_triangles(log, after);
  log.info("stopped: " + r.stop_reason + "; min angle " + degrees(after.source.min_angle) + " / " +
           degrees(after.target.min_angle) + " (targets " + degrees(r.target_angle[0]) + " / " +
           degrees(r.target_angle[1]) + "), " + std::to_string(after.steiner_points) +
           " Steiner points");
  log.detail(std::to_string(r.flips) + " flips, " + std::to_string(r.splits) + " splits (" +
             std::to_string(r.boundary_splits) + " on the boundary), " +
             std::to_string(r.insertions) + " insertions, " + std::to_string(r.collapses) +
             " collapses, " + std::to_string(r.coarsened) + " removed by coarsening, " +
             std::to_string(r.moves) + " moves, " + std::to_string(r.remaps) + " remaps, " +
             std::to_string(r.polishes) + " polishes, " + std::to_string(r.iterations) +
             " rounds, " + std::to_string(seconds.count()) + " s");

  // Everything is computed; stdout (the usual -o) goes last so that a failed file leaves it empty.
  if (!a.picture.empty()) {
    MeshPictureOptions picture;
    picture.y_down = !provenance.source_image.empty();
    write_mesh_picture(a.picture, r.mesh, picture);
  }
  if (!a.report.empty()) {
    const Report report = make_report(a, before, r, seconds.count());
    write_bytes_atomically(a.report, report.to_json());
  }
  write_bytes_atomically(a.output, json.str());
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::ct_refine

int main(int argc, char** argv) {
  using namespace morphkit::tools::ct_refine;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Refines a compatible mesh pair: both meshes valid, smallest angle raised", argc, argv,
      [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
