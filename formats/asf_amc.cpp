// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/asf_amc.h"
#include "formats/parse_finite_number.h"

#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/pi.h"
#include "formats/format_error.h"
#include "formats/read_text_file.h"

namespace morphkit {
namespace {

// Kinect joint -> ASF bone whose end it is ("root": the root position), CMU / HDM05 names.
const std::array<const char*, kJointCount> kAcclaimMap = {
    "root",   "lowerback", "lowerneck", "head",    "lclavicle", "lhumerus",  "lradius",
    "lwrist", "rclavicle", "rhumerus",  "rradius", "rwrist",    "lhipjoint", "lfemur",
    "ltibia", "lfoot",     "rhipjoint", "rfemur",  "rtibia",    "rfoot"};

// Resource limits on untrusted files (docs/robustness.md), as for BVH.
constexpr std::size_t kMaxBones = 1000;
constexpr double kMaxFrames = 500000;

// A file as lines of white-space separated words, '#' comments removed; `line` is 1-based.
struct Line {
  int line = 0;
  std::vector<std::string> words;
};

std::vector<Line> split_lines(const std::string& text) {
  std::vector<Line> lines;
  std::istringstream in(text);
  std::string s;
  for (int l = 1; std::getline(in, s); ++l) {
    if (const auto hash = s.find('#'); hash != std::string::npos) s.erase(hash);
    std::istringstream words(s);
    Line line{l, {}};
    for (std::string w; words >> w;) line.words.push_back(w);
    if (!line.words.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& problem) {
  throw FormatError(file, "line " + std::to_string(line) + ": " + problem);
}

double number(const std::string& file, int line, const std::string& w) {
  double v = 0;
  if (!parse_finite_number(w, v)) fail(file, line, "expected a number, got '" + w + "'");
  return v;
}

// One rotation per axis letter, composed so that the first letter is applied first.
Eigen::Matrix3d euler(const std::string& order, const Eigen::Vector3d& angles, double to_radians) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (char c : order) {
    const int axis = std::toupper(static_cast<unsigned char>(c)) - 'X';
    r = Eigen::AngleAxisd(angles[axis] * to_radians, Eigen::Vector3d::Unit(axis)) * r;
  }
  return r;
}

bool axis_order(const std::string& s) {
  if (s.size() != 3) return false;
  std::string u;
  for (char c : s) u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u == "XYZ" || u == "XZY" || u == "YXZ" || u == "YZX" || u == "ZXY" || u == "ZYX";
}

// A degree of freedom: 0..2 rotation about x..z, 3..5 translation along x..z, 6 length (ignored).
int dof_index(const std::string& d) {
  static const std::map<std::string, int> k = {{"rx", 0}, {"ry", 1}, {"rz", 2}, {"tx", 3},
                                               {"ty", 4}, {"tz", 5}, {"l", 6}};
  std::string l;
  for (char c : d) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto it = k.find(l);
  return it == k.end() ? -1 : it->second;
}

struct Bone {
  std::string name;
  int parent = -1;  // -1: the root
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  double length = 0;
  Eigen::Matrix3d C = Eigen::Matrix3d::Identity();
  std::string order = "XYZ";  // the axis order of C (and, for the root, of its rotation)
  std::vector<int> dofs;
};

struct Asf {
  std::vector<Bone> bones;  // bones[0] is the root; parents precede children after sorting
  double length_unit = 1;
  double to_radians = kPi / 180;
  std::map<std::string, int> index;
};

Asf read_asf(const std::string& file) {
  const std::vector<Line> lines = split_lines(read_text_file(file));
  Asf asf;
  Bone root;
  root.name = "root";
  root.dofs = {3, 4, 5, 0, 1, 2};
  std::vector<Bone> bones{root};
  std::vector<std::pair<int, std::vector<std::string>>> hierarchy;
  std::string section;
  bool in_bone = false;
  Eigen::Vector3d axis_angles = Eigen::Vector3d::Zero(), root_orientation = axis_angles;
  for (const Line& l : lines) {
    const std::vector<std::string>& w = l.words;
    const auto need = [&](std::size_t n) {
      if (w.size() != n) {
        fail(file, l.line,
             "'" + w[0] + "' needs " + std::to_string(n - 1) + " values, got " +
                 std::to_string(w.size() - 1));
      }
    };
    if (w[0][0] == ':') {
      if (in_bone) fail(file, l.line, "bone '" + bones.back().name + "' has no 'end'");
      section = w[0];
      continue;
    }
    if (section == ":units") {
      if (w[0] == "length") need(2), asf.length_unit = number(file, l.line, w[1]);
      if (w[0] == "angle") {
        need(2);
        if (w[1] != "deg" && w[1] != "rad") fail(file, l.line, "angle must be deg or rad");
        asf.to_radians = w[1] == "rad" ? 1.0 : kPi / 180;
      }
    } else if (section == ":root") {
      if (w[0] == "order") {
        bones[0].dofs.clear();
        for (std::size_t i = 1; i < w.size(); ++i) {
          const int d = dof_index(w[i]);
          if (d < 0 || d == 6) fail(file, l.line, "unknown root channel '" + w[i] + "'");
          bones[0].dofs.push_back(d);
        }
      } else if (w[0] == "axis") {
        need(2);
        if (!axis_order(w[1])) fail(file, l.line, "axis order must be XYZ or a permutation");
        bones[0].order = w[1];
      } else if (w[0] == "orientation") {
        need(4);
        for (int c = 0; c < 3; ++c) root_orientation[c] = number(file, l.line, w[1 + c]);
      } else if (w[0] == "position") {
        need(4);
        for (int c = 0; c < 3; ++c) bones[0].direction[c] = number(file, l.line, w[1 + c]);
      }
    } else if (section == ":bonedata") {
      if (w[0] == "begin") {
        if (in_bone) fail(file, l.line, "'begin' inside a bone");
        if (bones.size() > kMaxBones) fail(file, l.line, "more than 1000 bones (limit)");
        in_bone = true;
        bones.emplace_back();
        axis_angles.setZero();
      } else if (!in_bone) {
        fail(file, l.line, "expected 'begin', got '" + w[0] + "'");
      } else if (w[0] == "end") {
        Bone& b = bones.back();
        if (b.name.empty()) fail(file, l.line, "a bone without a name");
        if (asf.index.count(b.name) || b.name == "root") {
          fail(file, l.line, "bone '" + b.name + "' defined twice");
        }
        b.C = euler(b.order, axis_angles, asf.to_radians);
        asf.index[b.name] = static_cast<int>(bones.size()) - 1;
        in_bone = false;
      } else if (w[0] == "name") {
        need(2), bones.back().name = w[1];
      } else if (w[0] == "direction") {
        need(4);
        for (int c = 0; c < 3; ++c) bones.back().direction[c] = number(file, l.line, w[1 + c]);
      } else if (w[0] == "length") {
        need(2), bones.back().length = number(file, l.line, w[1]);
      } else if (w[0] == "axis") {
        need(5);
        for (int c = 0; c < 3; ++c) axis_angles[c] = number(file, l.line, w[1 + c]);
        if (!axis_order(w[4])) fail(file, l.line, "axis order must be XYZ or a permutation");
        bones.back().order = w[4];
      } else if (w[0] == "dof") {
        for (std::size_t i = 1; i < w.size(); ++i) {
          const int d = dof_index(w[i]);
          if (d < 0) fail(file, l.line, "unknown dof '" + w[i] + "'");
          bones.back().dofs.push_back(d);
        }
      }  // id, limits and their continuation lines, bodymass, cofmass: not needed
    } else if (section == ":hierarchy") {
      if (w[0] == "begin" || w[0] == "end") continue;
      if (w.size() < 2) fail(file, l.line, "a hierarchy line needs a parent and children");
      hierarchy.emplace_back(l.line, w);
    }
  }
  if (in_bone) fail(file, lines.empty() ? 1 : lines.back().line, "the last bone has no 'end'");
  if (!(asf.length_unit > 0)) throw FormatError(file, "the length unit must be positive");
  bones[0].C = euler(bones[0].order, root_orientation, asf.to_radians);
  asf.index["root"] = 0;
  for (const auto& [line, w] : hierarchy) {
    const auto p = asf.index.find(w[0]);
    if (p == asf.index.end()) fail(file, line, "hierarchy: unknown bone '" + w[0] + "'");
    for (std::size_t i = 1; i < w.size(); ++i) {
      const auto c = asf.index.find(w[i]);
      if (c == asf.index.end()) fail(file, line, "hierarchy: unknown bone '" + w[i] + "'");
      if (c->second == 0 || bones[c->second].parent >= 0) {
        fail(file, line, "hierarchy: bone '" + w[i] + "' has a second parent");
      }
      bones[c->second].parent = p->second;
    }
  }
  // Order bones so that parents precede children (a bone never reached is refused).
  std::vector<int> order{0};
  for (std::size_t k = 0; k < order.size(); ++k)
    for (std::size_t b = 1; b < bones.size(); ++b)
      if (bones[b].parent == order[k]) order.push_back(static_cast<int>(b));
  if (order.size() != bones.size()) {
    for (std::size_t b = 1; b < bones.size(); ++b)
      if (bones[b].parent < 0)
        throw FormatError(file, "bone '" + bones[b].name + "' has no parent");
    throw FormatError(file, "the hierarchy has a cycle");
  }
  std::vector<int> position(bones.size());
  for (std::size_t k = 0; k < order.size(); ++k) position[order[k]] = static_cast<int>(k);
  for (int i : order) {
    Bone b = bones[i];
    if (b.parent >= 0) b.parent = position[b.parent];
    asf.bones.push_back(b);
  }
  asf.index.clear();
  for (std::size_t b = 0; b < asf.bones.size(); ++b)
    asf.index[asf.bones[b].name] = static_cast<int>(b);
  return asf;
}

}  // namespace

SkeletonSequence read_asf_amc_skeletons(const std::string& asf_path, const std::string& amc_path,
                                        const AsfAmcOptions& o) {
  const Asf asf = read_asf(asf_path);
  std::array<int, kJointCount> map;
  for (int k = 0; k < kJointCount; ++k) {
    const auto it = asf.index.find(kAcclaimMap[k]);
    if (it == asf.index.end()) {
      throw FormatError(asf_path, "no bone '" + std::string(kAcclaimMap[k]) + "' for " +
                                      std::string(kJointNames[k]) +
                                      " (known: the CMU and HDM05 bone names)");
    }
    map[k] = it->second;
  }
  const double scale = o.scale > 0 ? o.scale : 0.0254 / asf.length_unit;
  const std::size_t n = asf.bones.size();
  std::vector<Eigen::Matrix3d> Cinv(n);
  for (std::size_t b = 0; b < n; ++b) Cinv[b] = asf.bones[b].C.transpose();

  const std::vector<Line> lines = split_lines(read_text_file(amc_path));
  double to_radians = asf.to_radians;
  std::vector<Skeleton> raw;
  std::vector<std::vector<double>> values(n);
  std::vector<int> seen(n, 0);
  int frame_line = 0;
  // Forward kinematics of the frame read so far.
  const auto finish = [&] {
    for (std::size_t b = 0; b < n; ++b) {
      if (!asf.bones[b].dofs.empty() && seen[b] != frame_line) {
        fail(amc_path, frame_line, "frame has no values for bone '" + asf.bones[b].name + "'");
      }
    }
    std::vector<Eigen::Matrix3d> G(n);
    std::vector<Eigen::Vector3d> end(n);
    for (std::size_t b = 0; b < n; ++b) {
      const Bone& bone = asf.bones[b];
      Eigen::Vector3d angles = Eigen::Vector3d::Zero(), shift = Eigen::Vector3d::Zero();
      std::string rotation_order;
      for (std::size_t d = 0; d < bone.dofs.size(); ++d) {
        const int k = bone.dofs[d];
        if (k < 3) angles[k] = values[b][d], rotation_order += static_cast<char>('X' + k);
        if (k >= 3 && k < 6) shift[k - 3] = values[b][d];
      }
      const Eigen::Matrix3d M = euler(rotation_order, angles, to_radians);
      const Eigen::Matrix3d L = bone.C * M * Cinv[b];
      if (bone.parent < 0) {
        G[b] = L;
        // The root's translation channels replace its ASF position.
        end[b] = bone.direction;
        for (std::size_t d = 0; d < bone.dofs.size(); ++d)
          if (bone.dofs[d] >= 3 && bone.dofs[d] < 6)
            end[b][bone.dofs[d] - 3] = shift[bone.dofs[d] - 3];
      } else {
        G[b] = G[bone.parent] * L;
        end[b] = end[bone.parent] + G[b] * (bone.length * bone.direction);
      }
    }
    Skeleton s;
    for (int k = 0; k < kJointCount; ++k) s.row(k) = scale * end[map[k]].transpose();
    raw.push_back(s);
  };
  for (const Line& l : lines) {
    const std::vector<std::string>& w = l.words;
    if (w[0][0] == ':') {
      if (w[0] == ":RADIANS") to_radians = 1;
      if (w[0] == ":DEGREES") to_radians = kPi / 180;
      continue;
    }
    if (w.size() == 1 && w[0].find_first_not_of("0123456789") == std::string::npos) {
      if (frame_line > 0) finish();
      if (static_cast<double>(raw.size()) >= kMaxFrames) {
        fail(amc_path, l.line, "more than 500000 frames (limit)");
      }
      frame_line = l.line;
      continue;
    }
    const auto it = asf.index.find(w[0]);
    if (it == asf.index.end()) fail(amc_path, l.line, "unknown bone '" + w[0] + "'");
    if (frame_line == 0) fail(amc_path, l.line, "bone values before the first frame number");
    const Bone& bone = asf.bones[it->second];
    if (w.size() - 1 != bone.dofs.size()) {
      fail(amc_path, l.line,
           "bone '" + w[0] + "' needs " + std::to_string(bone.dofs.size()) + " values, got " +
               std::to_string(w.size() - 1));
    }
    if (seen[it->second] == frame_line) fail(amc_path, l.line, "bone '" + w[0] + "' given twice");
    seen[it->second] = frame_line;
    values[it->second].clear();
    for (std::size_t i = 1; i < w.size(); ++i)
      values[it->second].push_back(number(amc_path, l.line, w[i]));
  }
  if (frame_line == 0) throw FormatError(amc_path, "no frames");
  finish();
  const double frames = static_cast<double>(raw.size());
  if ((frames - 1) / o.source_rate * o.rate + 1 > kMaxFrames) {
    throw FormatError(amc_path, "more than 500000 frames after resampling (limit)");
  }
  // ASF fixes no forward axis: the first frame is turned to face the camera.
  return place_mocap_clip(raw, 1 / o.source_rate, Eigen::Vector3d::Zero(), o);
}

}  // namespace morphkit
