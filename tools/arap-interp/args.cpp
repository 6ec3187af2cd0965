// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/arap-interp/args.h"

#include <cmath>
#include <cstdlib>
#include <map>

#include "core/geometry/smoothstep.h"
#include "core/posture/scoped_fp_traps_off.h"
#include "tools/common/add_texture_options.h"
#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::arap_interp {
namespace {

const std::map<std::string, InterpolationMethod>& interpolation_methods() {
  static const std::map<std::string, InterpolationMethod> methods = {
      {"arap", InterpolationMethod::arap}, {"linear", InterpolationMethod::linear}};
  return methods;
}

const std::map<std::string, RotationMethod>& rotation_methods() {
  static const std::map<std::string, RotationMethod> methods = {
      {"naive", RotationMethod::naive},
      {"propagate", RotationMethod::propagate},
      {"bfs", RotationMethod::bfs}};
  return methods;
}

template <class Method>
std::string name_of(const std::map<std::string, Method>& names, Method method) {
  for (const auto& [name, m] : names) {
    if (m == method) return name;
  }
  return "?";
}

// A time of --times: a number in [0, 1] (NaN is refused too).
std::string check_time(const std::string& text) {
  char* end = nullptr;
  double t = 0.0;
  {
    const ScopedFpTrapsOff quiet;  // strtod may overflow ("1e999"); NaN is tested below
    t = std::strtod(text.c_str(), &end);
  }
  if (text.empty() || *end != '\0' || !std::isfinite(t) || t < 0.0 || t > 1.0) {
    return "'" + text + "' is not a time in [0, 1]";
  }
  return "";
}

}  // namespace

std::string interpolation_method_name(InterpolationMethod method) {
  return name_of(interpolation_methods(), method);
}

std::string rotation_method_name(RotationMethod method) {
  return name_of(rotation_methods(), method);
}

std::vector<double> frame_times(const Args& a) {
  std::vector<double> times = a.times;
  if (times.empty()) {
    for (int i = 0; i < a.frames; ++i) times.push_back(static_cast<double>(i) / (a.frames - 1));
  }
  if (a.ease == Ease::smoothstep) {
    for (double& t : times) t = smoothstep(t);
  }
  return times;
}

KeyframeOptions keyframe_options(const Args& a, int shapes) {
  KeyframeOptions o{a.arap, a.interpolation, a.loop, a.keyframe_times, {}};
  const int segments = a.loop ? shapes : shapes - 1;
  const auto count = [](std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  if (!a.keyframe_times.empty() && static_cast<int>(a.keyframe_times.size()) != segments + 1) {
    throw CLI::ValidationError("--keyframe-times", count(a.keyframe_times.size(), "time") +
                                                       " for " + count(segments + 1, "keyframe"));
  }
  if (a.turn.size() > 1) {
    if (static_cast<int>(a.turn.size()) != segments) {
      throw CLI::ValidationError(
          "--turn", count(a.turn.size(), "turn") + " for " + count(segments, "segment"));
    }
    o.turns_deg = a.turn;
  }
  return o;
}

void add_args(CLI::App& app, Args& a) {
  app.add_option("MESH", a.mesh, "Compatible-mesh JSON (- is stdin)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(input_file());
  app.add_option("-o,--output", a.output, "Morph-frames JSON to write (- is stdout)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(output_file());
  auto* frames = app.add_option("--frames", a.frames, "Number of frames, evenly spaced in t")
                     ->type_name("N")
                     ->capture_default_str()
                     ->check(CLI::Range(2, 100000));
  app.add_option("--times", a.times, "Comma-separated frame times in [0, 1]")
      ->type_name("T,...")
      ->delimiter(',')
      ->check(CLI::Validator(check_time, ""))
      ->excludes(frames);
  app.add_option("--method", a.arap.method, "Interpolation: arap or linear (baseline)")
      ->transform(CLI::CheckedTransformer(interpolation_methods()).description(""))
      ->type_name("arap|linear")
      ->default_str("arap");
  app.add_option("--rotation", a.arap.rotation.method, "Rotation angles: naive, propagate or bfs")
      ->transform(CLI::CheckedTransformer(rotation_methods()).description(""))
      ->type_name("naive|propagate|bfs")
      ->default_str("bfs");
  app.add_option("--start-triangle", a.arap.rotation.start_triangle,
                 "Triangle the propagation starts from (default: the boundary triangle with the "
                 "smallest rotation)")
      ->type_name("K")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--turn", a.turn,
                 "Whole-shape turn in degrees; picks the winding (default: the shorter way); "
                 "one per segment for a keyframe sequence, or one for all")
      ->type_name("DEG[,DEG...]")
      ->delimiter(',');
  app.add_option("--keyframe-times", a.keyframe_times,
                 "Keyframe times, strictly increasing in [0, 1], one per shape (one more with "
                 "--loop; default evenly spaced)")
      ->type_name("T,...")
      ->delimiter(',')
      ->check(CLI::Validator(check_time, ""));
  app.add_flag("--loop", a.loop, "Close the sequence: back to the first shape at t = 1");
  app.add_option("--interpolation", a.interpolation,
                 "Through keyframes: smooth (C1 splines of angles and stretches) or piecewise "
                 "(each segment on its own)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, KeyframeInterpolation>{
                                              {"smooth", KeyframeInterpolation::smooth},
                                              {"piecewise", KeyframeInterpolation::piecewise}})
                      .description(""))
      ->type_name("smooth|piecewise")
      ->default_str("smooth");
  app.add_option("--thin-angle", a.arap.rotation.thin_angle_deg,
                 "bfs: triangles with a smaller angle (degrees) do not propagate their rotation")
      ->type_name("DEG")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 60.0));
  app.add_option("--untangle-rounds", a.arap.untangle_rounds,
                 "Re-solves of a frame that folds, with the squeezed triangles weighted up "
                 "(0: plain eq. 4.10)")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  app.add_option("--anchor", a.anchor,
                 "Translation: centroid (area-weighted centroid on a straight line) or a vertex "
                 "index moving on a straight line")
      ->type_name("centroid|VERTEX")
      ->capture_default_str()
      ->check((CLI::IsMember({"centroid"}) | CLI::NonNegativeNumber).description(""));
  app.add_option("--ease", a.ease, "Time easing: linear or smoothstep")
      ->transform(
          CLI::CheckedTransformer(std::map<std::string, Ease>{{"linear", Ease::linear},
                                                              {"smoothstep", Ease::smoothstep}})
              .description(""))
      ->type_name("linear|smoothstep")
      ->default_str("linear");
  app.add_option("--obj-sequence", a.obj_dir, "Also write DIR/frame_0000.obj, ... per frame")
      ->type_name("DIR");
  app.add_option("--gltf", a.gltf, "Also write a glTF 2.0 morph animation (.gltf or .glb)")
      ->type_name("FILE")
      ->check(output_file());
  add_texture_options(app, a.source_image, a.target_image, a.image_frame);
  app.add_flag("--pixel-frame", a.pixel_frame,
               "OBJ files keep a silhouette mesh's pixel coordinates (y down) instead of y up");
  app.add_option("--report", a.report, "Write per-frame metrics and rotation statistics as JSON")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--picture", a.picture,
                 "Write a PNG of 5 frames, triangles coloured by rotation angle")
      ->type_name("FILE.png")
      ->check(output_file());
  app.add_flag("--no-rotations", a.no_rotations, "Omit the per-frame rotations from the JSON");
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a, &app] {
    if (a.turn.size() == 1) a.arap.rotation.turn_deg = a.turn[0];
    for (std::size_t j = 1; j < a.keyframe_times.size(); ++j) {
      if (!(a.keyframe_times[j] > a.keyframe_times[j - 1])) {
        throw CLI::ValidationError("--keyframe-times", "times must be strictly increasing");
      }
    }
    a.arap.anchor = a.anchor == "centroid" ? -1 : std::stoi(a.anchor);
    if ((!a.source_image.empty() || !a.target_image.empty()) && a.gltf.empty() &&
        a.obj_dir.empty()) {
      throw CLI::ValidationError("--source-image", "needs --gltf or --obj-sequence");
    }
    require_one_dash(Dash::stdin_input, "MESH, --source-image, --target-image",
                     {a.mesh, a.source_image, a.target_image});
    require_one_dash(Dash::stdout_output, "-o, --report, --gltf, --picture",
                     {a.output, a.report, a.gltf, a.picture});
  });
}

}  // namespace morphkit::tools::arap_interp
