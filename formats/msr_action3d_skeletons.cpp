// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/msr_action3d_skeletons.h"
#include "formats/parse_finite_number.h"

#include <array>
#include <cmath>
#include <sstream>

#include "formats/format_error.h"
#include "formats/format_number.h"
#include "formats/input_name.h"
#include "formats/read_text_file.h"
#include "formats/skeleton_csv_stream.h"

namespace morphkit {
namespace {

// MSR joint (0-based line within a frame) of each Kinect v1 joint, SDK order. MSR's order (see
// drawskt.m of the dataset): 1 left shoulder, 2 right shoulder, 3 neck, 4 spine, 5 left hip,
// 6 right hip, 7 hip centre, 8/9 elbows, 10/11 wrists, 12/13 hands, 14/15 knees, 16/17 ankles,
// 18/19 feet (odd left, even right), 20 head.
constexpr std::array<int, kJointCount> kMsrOfKinect = {6,  3,  2, 19, 0,  7,  9, 11, 1,  8,
                                                       10, 12, 4, 13, 15, 17, 5, 14, 16, 18};
constexpr double kTracked = 0.5;  // confidence at or above: tracked

}  // namespace

SkeletonSequence read_msr_action3d_skeletons(const std::string& path, double rate) {
  const std::string name = input_name(path);
  std::istringstream in(read_text_file(path));
  SkeletonSequence seq;
  Skeleton msr;
  std::array<double, kJointCount> confidence{};
  int joint = 0, last = 0;
  std::string line;
  static const char* kColumns[] = {"x", "y", "z", "confidence"};
  for (int l = 1; std::getline(in, line); ++l) {
    if (line.size() > kMaxSkeletonCsvLineBytes) {
      throw FormatError(name, "line " + std::to_string(l) + ": longer than " +
                                  std::to_string(kMaxSkeletonCsvLineBytes >> 10) + " KiB (limit)");
    }
    std::istringstream words(line);
    std::vector<std::string> f;
    for (std::string w; words >> w;) f.push_back(w);
    if (f.empty()) continue;
    const std::string where = "line " + std::to_string(l) + ": ";
    if (f.size() != 4) {
      throw FormatError(
          name, where + "expected 4 fields (x y z confidence), got " + std::to_string(f.size()));
    }
    std::array<double, 4> v{};
    for (int c = 0; c < 4; ++c) {
      if (!parse_finite_number(f[c], v[c])) {
        throw FormatError(name, where + "column " + std::to_string(c + 1) + " (" + kColumns[c] +
                                    "): not a finite number: '" + f[c] + "'");
      }
    }
    if (v[3] < 0 || v[3] > 1) {
      throw FormatError(
          name, where + "column 4 (confidence): " + format_number(v[3]) + " is not in [0, 1]");
    }
    msr.row(joint) << v[0], v[1], v[2];
    confidence[joint] = v[3];
    last = l;
    if (++joint < kJointCount) continue;
    joint = 0;
    if (seq.skeletons.size() >= kMaxSkeletonCsvRows) {
      throw FormatError(
          name, where + "more than " + std::to_string(kMaxSkeletonCsvRows) + " frames (limit)");
    }
    Skeleton s;
    JointStates states;
    for (int k = 0; k < kJointCount; ++k) {
      const int m = kMsrOfKinect[k];
      s.row(k) = msr.row(m);
      states[k] = msr.row(m).isZero(0) ? 0 : confidence[m] >= kTracked ? 2 : 1;
    }
    seq.frames.push_back(static_cast<long long>(seq.skeletons.size()));
    seq.times.push_back(static_cast<double>(seq.skeletons.size()) / rate);
    seq.skeletons.push_back(s);
    seq.states.push_back(states);
  }
  if (joint != 0) {
    throw FormatError(name, "line " + std::to_string(last) + ": the last frame has " +
                                std::to_string(joint) + " of its 20 joint lines");
  }
  if (seq.skeletons.empty()) throw FormatError(name, "no joint lines");
  return seq;
}

}  // namespace morphkit
