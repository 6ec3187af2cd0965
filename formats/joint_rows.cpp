// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/joint_rows.h"
#include "formats/parse_finite_number.h"

#include <cmath>
#include <sstream>

#include "formats/format_error.h"
#include "formats/format_number.h"
#include "formats/input_name.h"
#include "formats/read_text_file.h"
#include "formats/skeleton_csv_stream.h"

namespace morphkit {
namespace {

// Fields are separated by any run of commas, spaces, tabs (and the \r of \r\n line ends).
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : line + ",") {
    if (c == ',' || c == ' ' || c == '\t' || c == '\r') {
      if (!field.empty()) fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  return fields;
}

}  // namespace

SkeletonSequence read_joint_rows(const std::string& path, const JointRowsLayout& layout) {
  const std::string name = input_name(path);
  std::istringstream in(read_text_file(path));
  const std::size_t n = layout.joints.size(), expected = 1 + 4 * n;
  const auto column_name = [&](std::size_t c) {
    if (c == 0) return std::string("time");
    static const char* kParts[] = {"_x", "_y", "_z", "_confidence"};
    return layout.joints[(c - 1) / 4] + kParts[(c - 1) % 4];
  };
  SkeletonSequence seq;
  std::string line;
  bool first = true;
  for (int l = 1; std::getline(in, line); ++l) {
    if (line.size() > kMaxSkeletonCsvLineBytes) {
      throw FormatError(name, "line " + std::to_string(l) + ": longer than " +
                                  std::to_string(kMaxSkeletonCsvLineBytes >> 10) + " KiB (limit)");
    }
    const std::vector<std::string> f = fields_of(line);
    if (f.empty() || f[0].rfind('#', 0) == 0) continue;
    const auto fail = [&](std::size_t c, const std::string& problem) {
      throw FormatError(name, "line " + std::to_string(l) + ": column " + std::to_string(c + 1) +
                                  " (" + column_name(c) + "): " + problem);
    };
    double v = 0;
    if (first && !parse_finite_number(f[0], v)) {
      first = false;
      continue;  // a header line
    }
    first = false;
    if (f.size() != expected) {
      throw FormatError(name, "line " + std::to_string(l) + ": expected " +
                                  std::to_string(expected) + " fields (time and " +
                                  std::to_string(n) + " joints of x y z confidence), got " +
                                  std::to_string(f.size()));
    }
    std::vector<double> values(expected);
    for (std::size_t c = 0; c < expected; ++c) {
      if (!parse_finite_number(f[c], values[c])) fail(c, "not a finite number: '" + f[c] + "'");
    }
    if (!seq.times.empty() && !(values[0] > seq.times.back())) {
      fail(0, "time " + format_number(values[0]) + " is not after the previous row's " +
                  format_number(seq.times.back()));
    }
    if (seq.times.size() >= kMaxSkeletonCsvRows) {
      throw FormatError(name, "line " + std::to_string(l) + ": more than " +
                                  std::to_string(kMaxSkeletonCsvRows) + " rows (limit)");
    }
    const std::size_t levels = layout.state_of_confidence.size();
    for (std::size_t c = 4; c < expected; c += 4) {
      if (values[c] != std::floor(values[c]) || values[c] < 0 ||
          values[c] >= static_cast<double>(levels)) {
        fail(c, "confidence " + format_number(values[c]) + " is not one of 0.." +
                    std::to_string(levels - 1));
      }
    }
    Skeleton s;
    JointStates states;
    for (int k = 0; k < kJointCount; ++k) {
      const std::size_t c = 1 + 4 * static_cast<std::size_t>(layout.map[k]);
      for (int a = 0; a < 3; ++a) s(k, a) = layout.axis_sign[a] * layout.scale * values[c + a];
      states[k] = layout.state_of_confidence[static_cast<std::size_t>(values[c + 3])];
    }
    seq.frames.push_back(static_cast<long long>(seq.frames.size()));
    seq.times.push_back(values[0]);
    seq.skeletons.push_back(s);
    seq.states.push_back(states);
  }
  if (seq.skeletons.empty()) throw FormatError(name, "no rows");
  return seq;
}

}  // namespace morphkit
