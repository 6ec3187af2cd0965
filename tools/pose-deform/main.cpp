// SPDX-License-Identifier: GPL-3.0-or-later
// pose-deform: deforms the calibration shape of a compatible mesh into a posture, with a depth
// and a body part per triangle (thesis ch. 6; docs/man/pose-deform.md).
#include <sstream>
#include <string>

#include "core/deform/body_part.h"
#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/input_name.h"
#include "formats/json_calibration_skeleton.h"
#include "formats/json_compatible_mesh.h"
#include "formats/read_compatible_mesh_file.h"
#include "formats/read_text_file.h"
#include "formats/report.h"
#include "formats/skeleton_csv.h"
#include "formats/write_file_atomically.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/require_valid_mesh.h"
#include "tools/common/run_tool.h"
#include "tools/pose-deform/args.h"

namespace morphkit::tools::pose_deform {
namespace {

constexpr const char* kTool = "pose-deform";

// The row of `posture` whose frame number is `frame` (-1: the first row).
Skeleton pick_frame(const SkeletonSequence& s, long long frame, const std::string& file) {
  if (frame < 0) return s.skeletons.front();
  for (std::size_t i = 0; i < s.frames.size(); ++i) {
    if (s.frames[i] == frame) return s.skeletons[i];
  }
  throw FormatError(file, "no row with frame " + std::to_string(frame) + " (frames " +
                              std::to_string(s.frames.front()) + " to " +
                              std::to_string(s.frames.back()) + ")");
}

// Refuses joints outside a width by height picture (pixel centres 0..width-1, half a pixel out).
void require_inside(const Joints2& joints, int width, int height, const std::string& what) {
  if (width <= 0 || height <= 0) return;
  for (int j = 0; j < kJointCount; ++j) {
    const double x = joints(j, 0), y = joints(j, 1);
    if (!(x >= -0.5 && y >= -0.5 && x <= width - 0.5 && y <= height - 0.5)) {
      throw InvalidInput(what + ": joint '" + std::string(kJointNames[j]) + "' at (" +
                         std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                         std::to_string(width) + "x" + std::to_string(height) + " image");
    }
  }
}

// `skeleton` names the calibration file in messages.
JointCamera camera(const Args& a, const CalibrationSkeleton& calibration,
                   const std::string& skeleton) {
  const CameraModel model =
      a.camera == "pinhole" ? CameraModel::pinhole : CameraModel::orthographic;
  if (a.scale > 0) return JointCamera{model, a.scale, {a.offset[0], a.offset[1]}};
  if (!calibration.has_posture) {
    throw FormatError(skeleton,
                      "no \"posture\" to fit the camera from (give --scale and --offset)");
  }
  return with_input_context(skeleton, [&] {
    return fit_joint_camera(calibration.posture, calibration.joints, model, a.focal);
  });
}

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  MeshProvenance provenance;
  CompatibleMesh mesh = read_compatible_mesh_file(a.mesh, &provenance);
  if (!mesh.layers.empty()) {
    throw FormatError(input_name(a.mesh), "the mesh is already posed (it has layers)");
  }
  const std::string skeleton = input_name(a.skeleton), posture = input_name(a.posture);
  std::istringstream skeleton_in(read_text_file(a.skeleton, kMaxCalibrationSkeletonJsonBytes));
  const CalibrationSkeleton calibration = read_calibration_skeleton_json(skeleton_in, skeleton);
  int width = provenance.source_image_width, height = provenance.source_image_height;
  if (calibration.image_width > 0) {
    if (width > 0 && (width != calibration.image_width || height != calibration.image_height)) {
      throw FormatError(skeleton, "image_size " + std::to_string(calibration.image_width) + "x" +
                                      std::to_string(calibration.image_height) +
                                      " differs from the mesh's source image " +
                                      std::to_string(width) + "x" + std::to_string(height));
    }
    width = calibration.image_width, height = calibration.image_height;
  }
  require_inside(calibration.joints, width, height, skeleton);
  const PoseDeformer deformer = with_input_context(
      skeleton,
      [&] { return PoseDeformer(mesh.source, mesh.triangles, calibration.joints, a.deform); },
      "the skeleton does not match the mesh's source shape");

  const Skeleton pose = pick_frame(read_skeleton_csv(a.posture), a.frame, posture);
  const JointCamera cam = camera(a, calibration, skeleton);
  const Joints2 posed = with_input_context(posture, [&] { return cam.project(pose); });
  require_inside(posed, width, height, posture + ": the posture seen by the camera");
  const PoseDeformation d = deformer.deform(posed, -pose.col(2));  // nearer (smaller z) in front
  log.info("camera scale " + std::to_string(cam.scale) + ", offset (" +
           std::to_string(cam.offset.x()) + ", " + std::to_string(cam.offset.y()) + "); " +
           std::to_string(d.overlapping_parts.size()) + " overlapping part pairs, " +
           std::to_string(d.inverted) + " inverted triangles");
  if (d.inverted > 0) {
    throw SolverError(std::to_string(d.inverted) +
                      " triangles fold over at the joints in this "
                      "pose (try a finer mesh: ct-refine --max-edge, or --blend-width)");
  }
  mesh.source = d.vertices;
  mesh.layers.depth = d.depth;
  mesh.layers.part = d.part;
  for (int p = 0; p < kBodyPartCount; ++p) mesh.layers.part_names.emplace_back(body_part_name(p));
  std::ostringstream json;
  write_compatible_mesh_json(json, mesh, provenance);
  require_valid_mesh(mesh, json.str());

  if (!a.report.empty()) {
    Report report;
    report.set("tool", kTool);
    report.set("input", a.mesh);
    report.set("camera.model", a.camera);
    report.set("camera.scale", cam.scale);
    report.set("camera.offset_x", cam.offset.x());
    report.set("camera.offset_y", cam.offset.y());
    if (calibration.has_posture)
      report.set("camera.rms_residual",
                 camera_rms_residual(cam, calibration.posture, calibration.joints));
    report.set("triangles", static_cast<int>(mesh.triangles.rows()));
    report.set("inverted", d.inverted);
    for (const auto& [p, q] : d.overlapping_parts) {
      report.set(
          "overlaps." + std::string(body_part_name(p)) + "." + std::string(body_part_name(q)),
          true);
    }
    write_bytes_atomically(a.report, report.to_json());
  }
  write_bytes_atomically(a.output, json.str());
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::pose_deform

int main(int argc, char** argv) {
  using namespace morphkit::tools::pose_deform;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Deforms a calibration shape into a posture, with depth-ordered body parts", argc,
      argv, [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
