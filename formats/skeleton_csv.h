// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The skeleton CSV shared by every posture tool (docs/formats.md, "Skeleton CSV").
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "core/posture/skeleton.h"

namespace morphkit {

/// One skeleton file: a Kinect recording (with states) or a mocap recording (without).
struct SkeletonSequence {
  std::vector<long long> frames;    ///< frame numbers, as written
  std::vector<double> times;        ///< seconds, strictly increasing
  std::vector<Skeleton> skeletons;  ///< metres, Kinect camera space
  std::vector<JointStates> states;  ///< per frame, 2 tracked / 1 inferred / 0 not tracked; empty
                                    ///< for mocap files (no `<Joint>_state` columns)
};

/// Reads a skeleton CSV ("-" is stdin). Columns may come in any order after `frame,time`; each
/// joint needs `_x`, `_y`, `_z`, and either every joint has `_state` or none does.
/// @throws FormatError "<file>: line L, column C (<name>): <problem>" for a missing, duplicated
/// or unknown column or joint, a wrong field count, a number that is not finite, a state other
/// than 0, 1, 2, a non-integer frame, a time not after the previous one, or no rows.
/// Also refuses more than kMaxSkeletonCsvRows rows (about 9 hours at 30 Hz; the whole file is
/// held in memory) and, as every reader of the format, lines over kMaxSkeletonCsvLineBytes.
SkeletonSequence read_skeleton_csv(const std::string& path);

/// Most rows read_skeleton_csv() holds (posture-correct streams and has no limit).
constexpr std::size_t kMaxSkeletonCsvRows = 1000000;

/// Writes the columns in canonical order (SDK joint order, states when present), numbers in
/// shortest round-trip form. @throws InvalidInput if counts differ or a value is not finite.
void write_skeleton_csv(std::ostream& out, const SkeletonSequence& sequence);

}  // namespace morphkit
