// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/v3d.h"
#include "formats/parse_finite_number.h"

#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "formats/format_error.h"
#include "formats/read_text_file.h"

namespace morphkit {
namespace {

// Kinect joint -> UMONS V3D joint(s); two names are averaged.
const std::array<std::array<const char*, 2>, kJointCount> kUmonsMap = {{
    {"Pelvis", nullptr},    {"Thorax", nullptr}, {"Neck", nullptr},   {"FHead", "BHead"},
    {"LShoulder", nullptr}, {"LElbow", nullptr}, {"LWrist", nullptr}, {"LHand", nullptr},
    {"RShoulder", nullptr}, {"RElbow", nullptr}, {"RWrist", nullptr}, {"RHand", nullptr},
    {"LHip", nullptr},      {"LKnee", nullptr},  {"LAnkle", nullptr}, {"LFoot", nullptr},
    {"RHip", nullptr},      {"RKnee", nullptr},  {"RAnkle", nullptr}, {"RFoot", nullptr},
}};

constexpr double kMaxFrames = 500000;  // as for BVH (docs/robustness.md)

std::vector<std::string> split_tabs(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
    fields.push_back(line.substr(start, tab - start));
  fields.push_back(line.substr(start));
  return fields;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \r\n");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \r\n") - a + 1);
}

}  // namespace

SkeletonSequence read_v3d_skeletons(const std::string& path, const V3dOptions& o) {
  std::istringstream in(read_text_file(path));
  std::vector<std::vector<std::string>> header;
  std::string line;
  while (header.size() < 5 && std::getline(in, line)) header.push_back(split_tabs(line));
  const auto fail = [&](int l, const std::string& problem) -> void {
    throw FormatError(path, "line " + std::to_string(l) + ": " + problem);
  };
  if (header.size() < 5) {
    fail(static_cast<int>(header.size()) + 1, "expected 5 header lines (a V3D text export)");
  }
  const std::vector<std::string>& names = header[1];
  const std::vector<std::string>& kinds = header[2];
  const std::vector<std::string>& axes = header[4];
  if (trim(axes[0]) != "ITEM") fail(5, "expected 'ITEM' in column 1, got '" + axes[0] + "'");
  const std::size_t columns = axes.size();
  // The X, Y, Z LANDMARK columns of a joint.
  const auto position_columns = [&](const std::string& joint, int kinect) {
    std::array<std::size_t, 3> c{0, 0, 0};
    for (std::size_t i = 1; i < columns && i < names.size() && i < kinds.size(); ++i) {
      const std::string a = trim(axes[i]);
      if (trim(names[i]) != joint || trim(kinds[i]) != "LANDMARK" || a.size() != 1) continue;
      if (a[0] >= 'X' && a[0] <= 'Z' && c[a[0] - 'X'] == 0) c[a[0] - 'X'] = i;
    }
    if (c[0] == 0 || c[1] == 0 || c[2] == 0) {
      fail(2, "no joint '" + joint + "' (X, Y and Z LANDMARK columns) for " +
                  std::string(kJointNames[kinect]));
    }
    return c;
  };
  std::array<std::vector<std::array<std::size_t, 3>>, kJointCount> sources;
  for (int k = 0; k < kJointCount; ++k)
    for (const char* joint : kUmonsMap[k])
      if (joint) sources[k].push_back(position_columns(joint, k));

  std::vector<Skeleton> raw;
  for (int l = 6; std::getline(in, line); ++l) {
    if (trim(line).empty()) continue;
    const std::vector<std::string> f = split_tabs(line);
    if (f.size() != columns) {
      fail(l, "expected " + std::to_string(columns) + " fields, got " + std::to_string(f.size()));
    }
    if (static_cast<double>(raw.size()) >= kMaxFrames) fail(l, "more than 500000 frames (limit)");
    const auto value = [&](std::size_t c) {
      const std::string w = trim(f[c]);
      double v = 0;
      if (!parse_finite_number(w, v)) {
        fail(l, "column " + std::to_string(c + 1) + " (" + trim(names[c]) + " " + trim(axes[c]) +
                    "): not a finite number: '" + w + "'");
      }
      return v;
    };
    Skeleton s;
    for (int k = 0; k < kJointCount; ++k) {
      Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
      for (const auto& c : sources[k])
        p += Eigen::RowVector3d(value(c[0]), value(c[1]), value(c[2]));
      p *= o.scale / static_cast<double>(sources[k].size());
      s.row(k) << p.x(), p.z(), -p.y();  // z up -> y up, still right-handed
    }
    raw.push_back(s);
  }
  if (raw.empty()) throw FormatError(path, "no frames after the 5 header lines");
  const double frames = static_cast<double>(raw.size());
  if ((frames - 1) / o.source_rate * o.rate + 1 > kMaxFrames) {
    throw FormatError(path, "more than 500000 frames after resampling (limit)");
  }
  // The lab frame fixes no forward axis: the first frame is turned to face the camera.
  return place_mocap_clip(raw, 1 / o.source_rate, Eigen::Vector3d::Zero(), o);
}

}  // namespace morphkit
