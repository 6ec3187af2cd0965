// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/skeleton_csv.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/format_number.h"
#include "formats/output_file.h"

namespace morphkit {
namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

// Column roles: 0 frame, 1 time, 2 + 4 j + axis (axis 3 = state).
struct Column {
  int joint = -1;
  int axis = -1;
};

}  // namespace

SkeletonSequence read_skeleton_csv(const std::string& path) {
  const std::string name = path == "-" ? "<stdin>" : path;
  const std::string text = read_text_file(path);
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  while (!lines.empty() && lines.back().empty()) lines.pop_back();
  if (lines.empty()) throw FormatError(name, "empty file (expected a header line)");
  const auto fail = [&](std::size_t line, const std::string& problem) {
    throw FormatError(name, "line " + std::to_string(line + 1) + ": " + problem);
  };

  const std::vector<std::string_view> header = split(lines[0]);
  if (header.size() < 2 || header[0] != "frame" || header[1] != "time") {
    fail(0, "the header must start with 'frame,time'");
  }
  static const char* kAxes[] = {"x", "y", "z", "state"};
  std::vector<Column> columns(header.size());
  int seen[kJointCount][4] = {};
  for (std::size_t c = 2; c < header.size(); ++c) {
    const std::string col(header[c]);
    const std::string where = "column " + std::to_string(c + 1) + " ('" + col + "'): ";
    const std::size_t us = col.rfind('_');
    int axis = -1;
    for (int a = 0; a < 4 && us != std::string::npos; ++a) {
      if (col.compare(us + 1, std::string::npos, kAxes[a]) == 0) axis = a;
    }
    if (axis < 0) fail(0, where + "unknown column (expected <Joint>_x, _y, _z or _state)");
    const int joint = joint_index(std::string_view(col).substr(0, us));
    if (joint < 0) fail(0, where + "unknown joint '" + col.substr(0, us) + "'");
    if (seen[joint][axis]++) fail(0, where + "duplicated column");
    columns[c] = Column{joint, axis};
  }
  int state_columns = 0;
  for (int j = 0; j < kJointCount; ++j) state_columns += seen[j][3];
  for (int j = 0; j < kJointCount; ++j) {
    for (int a = 0; a < 4; ++a) {
      if (!seen[j][a] && (a < 3 || state_columns > 0)) {
        fail(0, "missing column '" + std::string(kJointNames[j]) + "_" + kAxes[a] + "'");
      }
    }
  }

  SkeletonSequence seq;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const std::vector<std::string_view> fields = split(lines[l]);
    if (fields.size() != header.size()) {
      fail(l, "expected " + std::to_string(header.size()) + " fields, got " +
                  std::to_string(fields.size()));
    }
    Skeleton s;
    JointStates state;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string_view f = fields[c];
      const std::string where =
          "column " + std::to_string(c + 1) + " (" + std::string(header[c]) + "): ";
      if (c == 0) {
        long long frame = 0;
        const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), frame);
        if (ec != std::errc() || end != f.data() + f.size() || f.empty()) {
          fail(l, where + "expected an integer frame number, got '" + std::string(f) + "'");
        }
        seq.frames.push_back(frame);
        continue;
      }
      double v = 0;
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (ec != std::errc() || end != f.data() + f.size() || f.empty()) {
        fail(l, where + "expected a number, got '" + std::string(f) + "'");
      }
      if (!std::isfinite(v)) fail(l, where + "not a finite number: '" + std::string(f) + "'");
      if (c == 1) {
        if (!seq.times.empty() && !(v > seq.times.back())) {
          fail(l, where + "time " + std::string(f) + " is not after the previous row's " +
                      format_number(seq.times.back()));
        }
        seq.times.push_back(v);
      } else if (columns[c].axis == 3) {
        if (v != 0 && v != 1 && v != 2) fail(l, where + "state must be 0, 1 or 2");
        state[columns[c].joint] = static_cast<int>(v);
      } else {
        s(columns[c].joint, columns[c].axis) = v;
      }
    }
    seq.skeletons.push_back(s);
    if (state_columns > 0) seq.states.push_back(state);
  }
  if (seq.skeletons.empty()) fail(1, "no frames after the header");
  return seq;
}

void write_skeleton_csv(std::ostream& out, const SkeletonSequence& seq) {
  const std::size_t n = seq.skeletons.size();
  const bool states = !seq.states.empty();
  if (seq.frames.size() != n || seq.times.size() != n || (states && seq.states.size() != n)) {
    throw InvalidInput("write_skeleton_csv: frames, times, skeletons and states differ in count");
  }
  out << "frame,time";
  for (int j = 0; j < kJointCount; ++j) {
    const std::string name(kJointNames[j]);
    out << ',' << name << "_x," << name << "_y," << name << "_z";
    if (states) out << ',' << name << "_state";
  }
  out << '\n';
  for (std::size_t i = 0; i < n; ++i) {
    if (!seq.skeletons[i].allFinite() || !std::isfinite(seq.times[i])) {
      throw InvalidInput("write_skeleton_csv: frame " + std::to_string(i) + " is not finite");
    }
    out << seq.frames[i] << ',' << format_number(seq.times[i]);
    for (int j = 0; j < kJointCount; ++j) {
      for (int c = 0; c < 3; ++c) out << ',' << format_number(seq.skeletons[i](j, c));
      if (states) out << ',' << seq.states[i][j];
    }
    out << '\n';
  }
}

}  // namespace morphkit
