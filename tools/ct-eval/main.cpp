// SPDX-License-Identifier: GPL-3.0-or-later
// ct-eval: quality metrics of a compatible mesh, with thresholds for CI (docs/man/ct-eval.md).
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/mesh_evaluation.h"
#include "core/triangulation/modulus_angle_bound.h"
#include "formats/histogram_picture.h"
#include "formats/input_name.h"
#include "formats/json_mesh_evaluation.h"
#include "formats/mesh_picture.h"
#include "formats/read_compatible_mesh_file.h"
#include "formats/write_file_atomically.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/run_tool.h"
#include "tools/ct-eval/args.h"
#include "tools/ct-eval/requirements.h"

namespace morphkit::tools::ct_eval {
namespace {

constexpr const char* kTool = "ct-eval";

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  MeshProvenance provenance;
  const CompatibleMesh mesh = read_compatible_mesh_file(a.input, &provenance, kTool);
  const std::string name = input_name(a.input);
  MeshEvaluation e = evaluate_mesh(mesh, a.evaluation);
  if (a.modulus_bound) {
    e.modulus_bound = with_input_context(name, [&] { return modulus_angle_bound(mesh); });
    const ModulusAngleBound& b = *e.modulus_bound;
    log.info("modulus bound: K >= " + std::to_string(b.distortion) + " (input vertices " +
             std::to_string(b.vertices[0]) + " " + std::to_string(b.vertices[1]) + " " +
             std::to_string(b.vertices[2]) + " " + std::to_string(b.vertices[3]) +
             "): no compatible mesh has all angles >= " + std::to_string(b.angle_deg) + " degrees");
  }
  const auto metrics = mesh_evaluation_metrics(e);
  std::vector<Requirement> requirements;
  for (const std::string& text : a.require) {
    Requirement r;
    parse_requirement(text, r);  // already validated by the parser
    requirements.push_back(r);
  }
  const std::vector<std::string> failed = failed_requirements(requirements, metrics);
  std::ostringstream json;
  write_mesh_evaluation_json(json, e, name, a.per_triangle);
  log.info(std::to_string(e.vertices) + " vertices (" + std::to_string(e.steiner_points) +
           " Steiner), " + std::to_string(e.triangles) + " triangles; min angle " +
           std::to_string(e.source.angles.min_angle) + " / " +
           std::to_string(e.target.angles.min_angle) + ", corner limit " +
           std::to_string(e.source.corner_limit) + " / " + std::to_string(e.target.corner_limit) +
           "; mean E " + std::to_string(e.edge_deformation_stats.mean));
  for (std::size_t i = 0; i < requirements.size(); ++i)
    log.detail("checked " + requirements[i].text);

  if (!a.picture.empty()) {
    MeshPictureOptions picture;
    picture.y_down = !provenance.source_image.empty();
    if (a.color_by == "distortion") {
      picture.triangle_values = e.edge_deformation;
      picture.value_max = a.evaluation.histogram_max;  // the E histogram's range, --e-max
      picture.value_label = "E";
    }
    write_mesh_picture(a.picture, mesh, picture);
  }
  if (!a.histogram.empty()) {
    HistogramPictureOptions h;
    h.title = "E per triangle (eqs. 3.7-3.8), " + std::to_string(e.triangles) + " triangles";
    h.x_label = "E";
    write_histogram_picture(a.histogram, e.edge_deformation_stats, h);
  }
  // A failed threshold still leaves the metrics in a file, for the CI log; never on stdout,
  // which stays empty on every failure.
  if (failed.empty() || a.output != "-")
    write_file_atomically(a.output, [&](std::ostream& o) { o << json.str(); });
  if (!failed.empty()) {
    std::string all;
    for (const std::string& f : failed) all += (all.empty() ? "" : "; ") + f;
    throw SolverError("requirement failed: " + all);
  }
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::ct_eval

int main(int argc, char** argv) {
  using namespace morphkit::tools::ct_eval;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Quality metrics of a compatible mesh (angles, edge deformation), CI thresholds", argc,
      argv, [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
