// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-triangulate/keyframe_sequence.h"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "core/errors.h"
#include "core/triangulation/check_keyframe_mesh.h"
#include "core/triangulation/correspondence.h"
#include "core/triangulation/keyframe_triangulation.h"
#include "core/triangulation/mesh_quality.h"
#include "formats/json_compatible_mesh.h"
#include "formats/report.h"
#include "formats/write_file_atomically.h"
#include "tools/common/input_context.h"
#include "tools/common/progress_bar.h"
#include "tools/ct-triangulate/read_shape.h"

namespace morphkit::tools::ct_triangulate {
namespace {

// Throws SolverError unless `mesh` (and, when json is given, the mesh read back from it) is valid.
void require_valid(const KeyframeMesh& mesh, const std::string& json) {
  const char* hint = " (hint: this is a bug; please report it with the input files)";
  MeshValidity v = check_keyframe_mesh(mesh);
  if (v.ok && !json.empty()) {
    std::istringstream in(json);
    v = check_keyframe_mesh(read_keyframe_mesh_json(in, "the output mesh JSON"));
  }
  if (!v.ok) throw SolverError("internal error: the output mesh is invalid: " + v.problem + hint);
}

}  // namespace

ShapeSequence read_shape_sequence(const Args& a, const Log& log) {
  ShapeSequence s;
  s.files = {a.source, a.target};
  s.files.insert(s.files.end(), a.more.begin(), a.more.end());
  for (const std::string& file : s.files) {
    s.inputs.push_back(read_shape(file, a, log));
    if (!s.inputs.back().more_parts.empty()) {
      throw InvalidInput(file +
                         ": the shape has several parts: keyframe sequences of shapes of "
                         "several parts are not supported yet");
    }
    if (!s.inputs.back().holes.empty()) {
      throw InvalidInput(file + ": the shape has " + std::to_string(s.inputs.back().holes.size()) +
                         " hole(s): keyframe sequences of shapes with holes are not supported yet");
    }
  }
  const Points2& first = s.inputs[0].polygon;
  bool identity = a.vertices == 0;
  Eigen::Index largest = 0;
  for (const PolygonInput& in : s.inputs) {
    identity = identity && in.polygon.rows() == first.rows();
    largest = std::max(largest, in.polygon.rows());
  }
  if (identity) {
    for (std::size_t k = 1; k < s.inputs.size(); ++k) {
      if ((signed_area2(s.inputs[k].polygon) > 0) != (signed_area2(first) > 0)) {
        throw InvalidInput(s.files[k] + ": its orientation is opposite to that of " + s.files[0] +
                           " (hint: reverse one vertex order, or pass --vertices N to match "
                           "the boundaries automatically)");
      }
    }
    for (const PolygonInput& in : s.inputs) s.shapes.push_back(in.polygon);
    s.method = "identity";
    return s;
  }
  const int n = a.vertices > 0 ? a.vertices : static_cast<int>(largest);
  if (a.match == "features") {
    log.info("a sequence of " + std::to_string(s.files.size()) +
             " shapes is matched by arc length, each shape to the first");
  }
  for (std::size_t k = 1; k < s.inputs.size(); ++k) {
    const Correspondence c = with_input_context(
        s.files[0] + " -> " + s.files[k],
        [&] { return automatic_correspondence(first, s.inputs[k].polygon, n); },
        "try a larger --vertices");
    if (k == 1) s.shapes.push_back(c.source);
    s.shapes.push_back(c.target);
  }
  s.method = "automatic";
  return s;
}

int run_keyframe_sequence(const Args& a, const Log& log) {
  const ShapeSequence seq = read_shape_sequence(a, log);
  const int count = static_cast<int>(seq.shapes.size());
  log.info("read " + std::to_string(count) + " shapes; correspondence: " + seq.method + ", " +
           std::to_string(seq.shapes[0].rows()) + " vertices");

  CompatibleTriangulationOptions options = a.triangulation;
  ProgressBar bar(log, "triangulating");
  options.progress = bar.callback();
  KeyframeTriangulationStats stats;
  const auto start = std::chrono::steady_clock::now();
  const KeyframeMesh mesh = keyframe_triangulation(seq.shapes, options, &stats);
  const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
  bar.finish();

  std::vector<ShapeProvenance> provenance;
  for (std::size_t k = 0; k < seq.files.size(); ++k) {
    const PolygonInput& in = seq.inputs[k];
    const bool image = in.kind == "image";
    provenance.push_back({seq.files[k], image ? seq.files[k] : std::string(),
                          image ? in.image_width : 0, image ? in.image_height : 0});
  }
  std::ostringstream json;
  write_keyframe_mesh_json(json, mesh, provenance);
  require_valid(mesh, a.check ? json.str() : std::string());

  Report r;
  r.set("tool", "ct-triangulate");
  r.set("shapes", count);
  for (int k = 0; k < count; ++k) r.set("shape_" + std::to_string(k) + ".file", seq.files[k]);
  r.set("correspondence.method", seq.method);
  r.set("correspondence.vertices", static_cast<int>(seq.shapes[0].rows()));
  r.set("vertices", static_cast<int>(mesh.shapes[0].rows()));
  r.set("steiner_points", static_cast<int>(mesh.shapes[0].rows()) - mesh.num_input_vertices);
  r.set("triangles", static_cast<int>(mesh.triangles.rows()));
  double min_angle = 180.0;
  for (int k = 0; k < count; ++k) {
    const AngleStats s = angle_stats(mesh.shapes[k], mesh.triangles);
    r.set("shape_" + std::to_string(k) + ".min_angle", s.min_angle);
    r.set("shape_" + std::to_string(k) + ".degenerate_triangles", s.degenerate_triangles);
    min_angle = std::min(min_angle, s.min_angle);
  }
  r.set("min_angle", min_angle);
  int pair_steiner = 0;
  for (const CompatibleTriangulationStats& p : stats.pairs) {
    pair_steiner += p.link_path_steiner + p.interior_steiner;
  }
  r.set("stats.pairwise_steiner", pair_steiner);
  r.set("stats.overlay_crossings", stats.overlay.crossings);
  r.set("stats.overlay_centre_points", stats.overlay.centre_points);
  r.set("stats.removed_steiner", stats.removed_steiner);
  r.set("seconds", seconds.count());
  log.info("valid mesh of " + std::to_string(count) +
           " shapes: " + std::to_string(mesh.shapes[0].rows()) + " vertices, " +
           std::to_string(mesh.triangles.rows()) + " triangles, smallest angle " +
           std::to_string(min_angle) + " degrees");

  if (!a.report.empty()) write_bytes_atomically(a.report, r.to_json());
  write_bytes_atomically(a.output, json.str());
  return 0;
}

}  // namespace morphkit::tools::ct_triangulate
