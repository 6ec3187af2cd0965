// SPDX-License-Identifier: GPL-3.0-or-later
// arap-interp: as-rigid-as-possible interpolation of a compatible mesh (docs/man/arap-interp.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>

#include "core/errors.h"
#include "core/interpolation/arap_interpolator.h"
#include "core/interpolation/frame_quality.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "formats/gltf_morph.h"
#include "formats/json_compatible_mesh.h"
#include "formats/json_morph_frames.h"
#include "formats/obj_sequence.h"
#include "formats/read_text_file.h"
#include "formats/report.h"
#include "formats/rotation_picture.h"
#include "formats/write_file_atomically.h"
#include "tools/arap-interp/args.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/run_tool.h"

namespace morphkit::tools::arap_interp {
namespace {

constexpr const char* kTool = "arap-interp";

std::vector<double> frame_times(const Args& a) {
  std::vector<double> times = a.times;
  if (times.empty()) {
    for (int i = 0; i < a.frames; ++i) times.push_back(static_cast<double>(i) / (a.frames - 1));
  }
  for (double& t : times) {
    if (!(t >= 0.0 && t <= 1.0)) {
      throw InvalidInput("--times: " + std::to_string(t) + " is outside [0, 1]");
    }
    if (a.ease == Ease::smoothstep) t = t * t * (3.0 - 2.0 * t);
  }
  return times;
}

std::string key(int frame, const char* field) {
  char text[64];
  std::snprintf(text, sizeof text, "frames.%04d.%s", frame, field);
  return text;
}

Report make_report(const Args& a, const MorphFrames& morph, const RotationAssignment& r,
                   double factorise_seconds, double frame_seconds) {
  Report report;
  report.set("tool", kTool);
  report.set("input", a.mesh);
  report.set("method", a.arap.method == InterpolationMethod::arap ? "arap" : "linear");
  const char* names[] = {"naive", "propagate", "bfs"};
  report.set("rotation.method", names[static_cast<int>(a.arap.rotation.method)]);
  report.set("rotation.start_triangle", r.start_triangle);
  report.set("rotation.total", r.total_rotation);
  report.set("rotation.largest_jump", r.largest_jump);
  report.set("rotation.changed", r.changed);
  report.set("triangles", morph.triangles.rows());
  report.set("vertices", morph.source.rows());
  int worst_inverted = 0;
  double min_angle = 180, max_distortion = 1;
  for (std::size_t i = 0; i < morph.frames.size(); ++i) {
    const MorphFrame& f = morph.frames[i];
    const FrameQuality q = frame_quality(morph.source, f.vertices, morph.triangles);
    const int k = static_cast<int>(i);
    report.set(key(k, "t"), f.t);
    report.set(key(k, "inverted"), q.inverted);
    report.set(key(k, "min_angle"), q.min_angle);
    report.set(key(k, "max_distortion"), q.max_distortion);
    report.set(key(k, "mean_distortion"), q.mean_distortion);
    report.set(key(k, "area_change"), q.area_ratio - 1.0);
    worst_inverted = std::max(worst_inverted, q.inverted);
    min_angle = std::min(min_angle, q.min_angle);
    max_distortion = std::max(max_distortion, q.max_distortion);
  }
  report.set("summary.max_inverted", worst_inverted);
  report.set("summary.min_angle", min_angle);
  report.set("summary.max_distortion", max_distortion);
  // Wall times: the only non-deterministic fields, never in the morph JSON.
  report.set("seconds.factorisation", factorise_seconds);
  report.set("seconds.per_frame", frame_seconds / std::max<std::size_t>(1, morph.frames.size()));
  return report;
}

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  const std::string name = a.mesh == "-" ? "<stdin>" : a.mesh;
  std::istringstream text(read_text_file(a.mesh, kMaxCompatibleMeshJsonBytes));
  MeshProvenance provenance;
  const CompatibleMesh mesh = read_compatible_mesh_json(text, name, &provenance);
  const MeshValidity validity = check_compatible_mesh(mesh);
  if (!validity.ok) throw InvalidInput(name + ": invalid compatible mesh: " + validity.problem);
  const std::vector<double> times = frame_times(a);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const ArapInterpolator arap =
      with_input_context(name, [&] { return ArapInterpolator(mesh, a.arap); });
  const auto factorised = Clock::now();
  MorphFrames morph{mesh.triangles, mesh.source, mesh.target, {}, mesh.layers};
  for (double t : times) {
    MorphFrame frame{t, arap.evaluate(t), {}};
    if (!a.no_rotations && a.arap.method == InterpolationMethod::arap)
      frame.rotations = arap.rotations(t);
    morph.frames.push_back(std::move(frame));
  }
  const std::chrono::duration<double> factorise = factorised - start,
                                      frames = Clock::now() - factorised;
  const RotationAssignment& r = arap.rotation_assignment();
  log.info("rotations: total " + std::to_string(r.total_rotation) + " rad, largest jump " +
           std::to_string(r.largest_jump) + " rad, " + std::to_string(r.changed) +
           " triangles changed, start triangle " + std::to_string(r.start_triangle));
  log.detail("factorisation " + std::to_string(factorise.count()) + " s, frames " +
             std::to_string(frames.count()) + " s");

  std::ostringstream json;
  write_morph_frames_json(json, morph);
  const bool y_down = !provenance.source_image.empty();
  if (!a.picture.empty()) write_rotation_picture(a.picture, morph, {5, 320, y_down});
  if (!a.gltf.empty()) {
    GltfMorphOptions gltf;
    gltf.y_down = y_down;
    gltf.image_width = provenance.source_image_width;
    gltf.image_height = provenance.source_image_height;
    write_gltf_morph(a.gltf, morph, gltf);
  }
  if (!a.obj_dir.empty()) write_obj_sequence(a.obj_dir, morph);
  if (!a.report.empty()) {
    const Report report = make_report(a, morph, r, factorise.count(), frames.count());
    write_bytes_atomically(a.report, report.to_json());
  }
  write_bytes_atomically(a.output, json.str());
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::arap_interp

int main(int argc, char** argv) {
  using namespace morphkit::tools::arap_interp;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "As-rigid-as-possible interpolation of a compatible mesh", argc, argv,
      [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
