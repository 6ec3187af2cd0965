// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// arap-interp's command line (docs/man/arap-interp.md), apart from main.cpp so that tests can
/// parse argument lists without running the tool.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/interpolation/keyframe_interpolator.h"

namespace morphkit::tools::arap_interp {

constexpr const char* kTool = "arap-interp";

enum class Ease { linear, smoothstep };

struct Args {
  std::string mesh = "-";     ///< MESH: compatible-mesh JSON, "-" is stdin
  std::string output = "-";   ///< -o: morph-frames JSON, "-" is stdout
  int frames = 11;            ///< --frames: N frames at t = i / (N - 1)
  std::vector<double> times;  ///< --times: explicit times in [0, 1] (replaces --frames)
  ArapOptions arap;           ///< --method, --rotation, --start-triangle, --turn, --thin-angle
  std::vector<double> turn;   ///< --turn: one (arap.rotation.turn_deg) or one per segment
  std::vector<double> keyframe_times;  ///< --keyframe-times: one per keyframe; empty = evenly
  bool loop = false;                   ///< --loop: back to the first shape at t = 1
  KeyframeInterpolation interpolation = KeyframeInterpolation::smooth;  ///< --interpolation
  std::string anchor = "centroid";  ///< --anchor: "centroid" or a vertex index
  Ease ease = Ease::linear;         ///< --ease: smoothstep maps t to 3 t^2 - 2 t^3
  std::string obj_dir;              ///< --obj-sequence: DIR/frame_0000.obj ...; "" writes none
  std::string gltf;                 ///< --gltf: .gltf or .glb; "" writes none
  std::string source_image;         ///< --source-image: texture of the source mesh; "" none
  std::string target_image;         ///< --target-image: texture of the target mesh; "" none
  std::string image_frame;    ///< --image-frame WxH: the mesh's pixel frame; "" = each image's size
  bool pixel_frame = false;   ///< --pixel-frame: OBJ files keep a silhouette's y-down pixels
  std::string report;         ///< --report: metrics JSON; "" writes none
  std::string picture;        ///< --picture: PNG of 5 frames coloured by rotation; "" writes none
  bool no_rotations = false;  ///< --no-rotations: omit the per-frame "rotations"
  int verbosity = 0;
};

/// The names of the methods on the command line and in the report ("arap", "bfs", ...).
std::string interpolation_method_name(InterpolationMethod method);
std::string rotation_method_name(RotationMethod method);

/// The frame times: --times as given, or --frames N evenly spaced, i / (N - 1); each eased by
/// --ease smoothstep. All in [0, 1] (add_args() refuses other times).
std::vector<double> frame_times(const Args& a);

/// The KeyframeInterpolator options of `a` for a mesh of `shapes` shapes.
/// @throws CLI::ValidationError (exit code 2) when --keyframe-times or --turn has a count other
///   than the mesh's keyframes (shapes, one more with --loop) or segments.
KeyframeOptions keyframe_options(const Args& a, int shapes);

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::arap_interp
