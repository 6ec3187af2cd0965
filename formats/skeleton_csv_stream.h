// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Row-by-row access to the skeleton CSV (docs/formats.md, "Skeleton CSV"), so that a tool at the
/// end of a pipe can answer each frame as it arrives. read_skeleton_csv() and
/// write_skeleton_csv() are built on these.
#include <istream>
#include <memory>
#include <ostream>
#include <string>

#include "core/posture/skeleton.h"

namespace morphkit {

/// Per-joint reliability in [0, 1] (posture-correct --with-reliability).
using JointReliabilities = Eigen::Matrix<double, kJointCount, 1>;

/// One row of a skeleton CSV.
struct SkeletonRow {
  long long frame = 0;
  double time = 0;                 ///< seconds
  Skeleton skeleton;               ///< metres, camera space; NaN only with allow_nan
  JointStates states;              ///< when the file has `_state` columns, else all 2
  JointReliabilities reliability;  ///< when the file has `_reliability` columns, else all 1
};

/// Longest line a skeleton CSV may have (a row of 20 joints with states and reliabilities takes
/// about 3 KB; a longer line, e.g. millions of columns, is refused before it is held).
constexpr std::size_t kMaxSkeletonCsvLineBytes = std::size_t{64} << 10;

/// Reads a skeleton CSV one row at a time, validating as read_skeleton_csv() documents, and
/// refusing a line over kMaxSkeletonCsvLineBytes.
/// With `allow_nan`, a coordinate written `nan` is accepted (the caller treats the joint as not
/// tracked); infinities stay errors.
class SkeletonCsvReader {
public:
  /// Opens `path` ("-" is stdin) and reads the header.
  /// @throws FormatError "<file>: line L: <problem>" for a missing file or a bad header.
  SkeletonCsvReader(const std::string& path, bool allow_nan = false);
  ~SkeletonCsvReader();

  /// The next row; false at the end of the file (and FormatError if it had no rows at all).
  bool next(SkeletonRow* row);

  bool has_states() const;
  bool has_reliability() const;
  const std::string& name() const;  ///< the file name used in messages ("<stdin>" for "-")
  long line() const;                ///< 1-based number of the last line read

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes a skeleton CSV one row at a time in canonical column order; each row is flushed, so a
/// reader at the other end of a pipe sees it at once.
class SkeletonCsvWriter {
public:
  /// Writes the header. `states` adds `<Joint>_state`, `reliability` `<Joint>_reliability`.
  SkeletonCsvWriter(std::ostream& out, bool states, bool reliability, bool flush_rows = false);
  /// @throws InvalidInput if a coordinate, the time or a reliability is not finite.
  void write(const SkeletonRow& row);

private:
  std::ostream& out_;
  bool states_, reliability_, flush_;
};

}  // namespace morphkit
