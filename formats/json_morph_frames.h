// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The morph-frames JSON (docs/formats.md, "type": "morph_frames"): output of arap-interp, input
/// of morph-render.
#include <Eigen/Core>
#include <cstddef>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/geometry/triangle_layers.h"

namespace morphkit {

/// One frame of a morph.
struct MorphFrame {
  double t = 0;               ///< time in [0, 1] (after easing: the t the vertices were made for)
  Points2 vertices;           ///< #V by 2, same units as the source
  Eigen::VectorXd rotations;  ///< #F per-triangle rotation at t in radians; empty: omitted
};

/// A whole morph: the shared triangles, both end meshes and the frames.
struct MorphFrames {
  Triangles triangles;             ///< #F by 3, counter-clockwise in source and target
  Points2 source;                  ///< #V by 2
  Points2 target;                  ///< #V by 2
  std::vector<MorphFrame> frames;  ///< in output order (not necessarily sorted by t)
  TriangleLayers layers;           ///< optional per-triangle depth (larger in front) and parts
  /// A morph through more than two shapes (arap-interp on a keyframe mesh, or --loop): each
  /// keyframe's time and shape (no rotations), in time order. Empty for two shapes (not written).
  std::vector<MorphFrame> keyframes;
};

/// Writes the morph-frames JSON: keys in the documented order, numbers in shortest round-trip
/// form (at most 17 significant digits, exact), one vertex per line, so output is byte-stable.
/// @throws InvalidInput for mismatched counts, a non-finite number, an index out of range or a
///   frame time outside [0, 1] (a file the reader would refuse is never written).
void write_morph_frames_json(std::ostream& out, const MorphFrames& morph);

/// Size limit of a morph-frames file (docs/robustness.md); bounds the memory of the JSON tree.
constexpr std::size_t kMaxMorphFramesJsonBytes = std::size_t{256} << 20;

/// Reads a morph-frames JSON, checking types, version, counts, index ranges and times.
/// @param name  file name used in error messages.
/// @throws FormatError naming the JSON path of the first problem ("frames[2].vertices: 9 vertices,
///   but source.vertices has 10").
MorphFrames read_morph_frames_json(std::istream& in, const std::string& name);

}  // namespace morphkit
