// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/skeleton_csv.h"

#include <cmath>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/input_name.h"
#include "formats/skeleton_csv_stream.h"

namespace morphkit {

SkeletonSequence read_skeleton_csv(const std::string& path) {
  SkeletonCsvReader reader(path);
  SkeletonSequence seq;
  SkeletonRow row;
  while (reader.next(&row)) {
    if (seq.frames.size() >= kMaxSkeletonCsvRows) {
      throw FormatError(input_name(path),
                        "more than " + std::to_string(kMaxSkeletonCsvRows) + " rows");
    }
    seq.frames.push_back(row.frame);
    seq.times.push_back(row.time);
    seq.skeletons.push_back(row.skeleton);
    if (reader.has_states()) seq.states.push_back(row.states);
  }
  return seq;
}

void write_skeleton_csv(std::ostream& out, const SkeletonSequence& seq) {
  const std::size_t n = seq.skeletons.size();
  const bool states = !seq.states.empty();
  if (seq.frames.size() != n || seq.times.size() != n || (states && seq.states.size() != n)) {
    throw InvalidInput("write_skeleton_csv: frames, times, skeletons and states differ in count");
  }
  SkeletonCsvWriter writer(out, states, false);
  SkeletonRow row;
  for (std::size_t i = 0; i < n; ++i) {
    row.frame = seq.frames[i];
    row.time = seq.times[i];
    row.skeleton = seq.skeletons[i];
    if (states) row.states = seq.states[i];
    if (!row.skeleton.allFinite() || !std::isfinite(row.time)) {
      throw InvalidInput("write_skeleton_csv: frame " + std::to_string(i) + " is not finite");
    }
    writer.write(row);
  }
}

}  // namespace morphkit
