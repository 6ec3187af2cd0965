// SPDX-License-Identifier: GPL-3.0-or-later
// arap-interp: as-rigid-as-possible interpolation of a compatible mesh (docs/man/arap-interp.md).
#include <chrono>
#include <sstream>
#include <string>

#include "core/interpolation/keyframe_interpolator.h"
#include "formats/input_name.h"
#include "formats/json_morph_frames.h"
#include "formats/read_keyframe_mesh_file.h"
#include "formats/report.h"
#include "formats/rotation_picture.h"
#include "formats/write_file_atomically.h"
#include "tools/arap-interp/args.h"
#include "tools/arap-interp/make_report.h"
#include "tools/arap-interp/write_mesh_files.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/run_tool.h"

namespace morphkit::tools::arap_interp {
namespace {

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  MeshProvenance provenance;
  TriangleLayers layers;
  const KeyframeMesh mesh = read_keyframe_mesh_file(a.mesh, &provenance, &layers);
  const KeyframeOptions options = keyframe_options(a, static_cast<int>(mesh.shapes.size()));
  const std::vector<double> times = frame_times(a);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const KeyframeInterpolator arap =
      with_input_context(input_name(a.mesh), [&] { return KeyframeInterpolator(mesh, options); });
  const auto factorised = Clock::now();
  const int last = arap.keyframe_shape(static_cast<int>(arap.times().size()) - 1);
  MorphFrames morph{mesh.triangles, mesh.shapes[0], mesh.shapes[last], {}, layers, {}};
  if (mesh.shapes.size() > 2 || a.loop) {
    for (std::size_t j = 0; j < arap.times().size(); ++j) {
      morph.keyframes.push_back(
          {arap.times()[j], mesh.shapes[arap.keyframe_shape(static_cast<int>(j))], {}});
    }
  }
  for (double t : times) {
    MorphFrame frame{t, arap.evaluate(t), {}};
    if (!a.no_rotations && a.arap.method == InterpolationMethod::arap)
      frame.rotations = arap.rotations(t);
    morph.frames.push_back(std::move(frame));
  }
  const std::chrono::duration<double> factorise = factorised - start,
                                      frames = Clock::now() - factorised;
  const RotationAssignment r = arap.rotation_assignments().front();
  log.info("rotations: total " + std::to_string(r.total_rotation) + " rad, largest jump " +
           std::to_string(r.largest_jump) + " rad, " + std::to_string(r.changed) +
           " triangles changed, start triangle " + std::to_string(r.start_triangle));
  log.detail("factorisation " + std::to_string(factorise.count()) + " s, frames " +
             std::to_string(frames.count()) + " s");

  std::ostringstream json;
  write_morph_frames_json(json, morph);
  const bool y_down = !provenance.source_image.empty();
  write_mesh_files(a, morph, provenance);  // first: it reads the textures
  if (!a.picture.empty()) write_rotation_picture(a.picture, morph, {5, 320, y_down});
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
