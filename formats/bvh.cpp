// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/bvh.h"
#include "formats/parse_finite_number.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/pi.h"
#include "formats/format_error.h"
#include "formats/input_name.h"
#include "formats/place_mocap_clip.h"
#include "formats/read_text_file.h"

namespace morphkit {
namespace {

struct BvhJoint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<std::string> channels;
  int first_channel = 0;
};

// Kinect joint -> BVH joint, per known skeleton; "<name>/End" is the end site of <name>.
const std::array<const char*, kJointCount> kBandaiNamco = {
    "Hips",       "Spine",      "Neck",       "Head",       "UpperArm_L",
    "LowerArm_L", "Hand_L",     "Hand_L/End", "UpperArm_R", "LowerArm_R",
    "Hand_R",     "Hand_R/End", "UpperLeg_L", "LowerLeg_L", "Foot_L",
    "Toes_L",     "UpperLeg_R", "LowerLeg_R", "Foot_R",     "Toes_R"};
const std::array<const char*, kJointCount> kCmu = {
    "Hips",       "Chest",     "Neck",      "Head",          "LeftShoulder",
    "LeftElbow",  "LeftWrist", "lhand",     "RightShoulder", "RightElbow",
    "RightWrist", "rhand",     "LeftHip",   "LeftKnee",      "LeftAnkle",
    "LeftToe",    "RightHip",  "RightKnee", "RightAnkle",    "RightToe"};

// Resource limits on untrusted files (docs/robustness.md): joints nest at most this deep, and a
// file holds, and is resampled into, at most this many frames (over 1 h at 120 fps; ~240 MB of
// skeletons).
constexpr int kMaxJointDepth = 256;
constexpr double kMaxFrames = 500000;

bool valid_channel(const std::string& c) {
  return c.size() == 9 && (c[0] == 'X' || c[0] == 'Y' || c[0] == 'Z') &&
         (c.compare(1, 8, "position") == 0 || c.compare(1, 8, "rotation") == 0);
}

class Parser {
public:
  Parser(const std::string& name, const std::string& text) : name_(name), in_(text) {
    in_.imbue(std::locale::classic());
  }
  std::string word() {
    std::string w;
    while (in_ >> w) {
      line_ += count_newlines();
      return w;
    }
    fail("unexpected end of file");
  }
  double number() {
    const std::string w = word();
    double v = 0;
    if (!parse_finite_number(w, v)) fail("expected a number, got '" + w + "'");
    return v;
  }
  void expect(const std::string& w) {
    const std::string got = word();
    if (got != w) fail("expected '" + w + "', got '" + got + "'");
  }
  [[noreturn]] void fail(const std::string& problem) const {
    throw FormatError(name_, "line " + std::to_string(line_) + ": " + problem);
  }

private:
  int count_newlines() {
    // Lines are counted on the text consumed so far, so messages name the current line.
    const auto pos = in_.tellg();
    if (pos < 0) return 0;
    const std::string& s = in_.str();
    int n = 0;
    for (std::size_t i = last_; i < static_cast<std::size_t>(pos); ++i) n += s[i] == '\n';
    last_ = static_cast<std::size_t>(pos);
    return n;
  }
  std::string name_;
  std::istringstream in_;
  int line_ = 1;
  std::size_t last_ = 0;
};

// One joint block, after its name: OFFSET, CHANNELS, then child joints and end sites.
void parse_joint(Parser& p, std::vector<BvhJoint>& joints, int parent, const std::string& name,
                 int& channels, int depth = 0) {
  if (depth > kMaxJointDepth) {
    p.fail("joints nested deeper than " + std::to_string(kMaxJointDepth) + " levels");
  }
  const int self = static_cast<int>(joints.size());
  joints.push_back(BvhJoint{name, parent, Eigen::Vector3d::Zero(), {}, channels});
  p.expect("{");
  for (std::string w = p.word(); w != "}"; w = p.word()) {
    if (w == "OFFSET") {
      for (int c = 0; c < 3; ++c) joints[self].offset[c] = p.number();
    } else if (w == "CHANNELS") {
      const double n = p.number();
      if (n < 0 || n > 6 || n != std::floor(n)) p.fail("CHANNELS count must be 0 to 6");
      if (!joints[self].channels.empty()) p.fail("a second CHANNELS line in joint '" + name + "'");
      joints[self].first_channel = channels;
      for (int c = 0; c < n; ++c) {
        const std::string channel = p.word();
        if (!valid_channel(channel)) {
          p.fail("unknown channel '" + channel + "' (expected Xposition ... Zrotation)");
        }
        joints[self].channels.push_back(channel);
      }
      channels += static_cast<int>(n);
    } else if (w == "JOINT") {
      const std::string child = p.word();
      parse_joint(p, joints, self, child, channels, depth + 1);
    } else if (w == "End") {
      p.expect("Site");
      parse_joint(p, joints, self, name + "/End", channels, depth + 1);
    } else {
      p.fail("unexpected '" + w + "' in the hierarchy");
    }
  }
}

Eigen::Matrix3d rotation(const std::string& axis, double degrees) {
  const double a = degrees * kPi / 180;
  const Eigen::Vector3d u = axis[0] == 'X'   ? Eigen::Vector3d::UnitX()
                            : axis[0] == 'Y' ? Eigen::Vector3d::UnitY()
                                             : Eigen::Vector3d::UnitZ();
  return Eigen::AngleAxisd(a, u).toRotationMatrix();
}

}  // namespace

SkeletonSequence read_bvh_skeletons(const std::string& path, const BvhOptions& o) {
  const std::string name = input_name(path);
  Parser p(name, read_text_file(path));
  p.expect("HIERARCHY");
  p.expect("ROOT");
  std::vector<BvhJoint> joints;
  int channels = 0;
  parse_joint(p, joints, -1, p.word(), channels);
  p.expect("MOTION");
  p.expect("Frames:");
  const double frames = p.number();
  p.expect("Frame");
  p.expect("Time:");
  const double dt = p.number();
  if (frames < 1 || !(dt > 0)) p.fail("needs at least one frame and a positive frame time");
  if (frames != std::floor(frames)) p.fail("the frame count must be an integer");
  if (frames > kMaxFrames || (frames - 1) * dt * o.rate + 1 > kMaxFrames) {
    p.fail("more than " + std::to_string(static_cast<long>(kMaxFrames)) +
           " frames in the file or after resampling (limit)");
  }

  std::map<std::string, int> index;
  for (std::size_t i = 0; i < joints.size(); ++i) index[joints[i].name] = static_cast<int>(i);
  const auto has_all = [&](const auto& map) {
    for (const auto& n : map)
      if (!index.count(n)) return false;
    return true;
  };
  std::array<std::string, kJointCount> map;
  double unit = 0.01;
  if (!o.joint_map.empty()) {
    if (o.joint_map.size() != static_cast<std::size_t>(kJointCount)) {
      throw FormatError(name, "the joint map needs 20 entries");
    }
    for (int k = 0; k < kJointCount; ++k) {
      if (!index.count(o.joint_map[k])) {
        throw FormatError(name, "joint map: no BVH joint '" + o.joint_map[k] + "' for " +
                                    std::string(kJointNames[k]));
      }
      map[k] = o.joint_map[k];
    }
  } else if (has_all(kBandaiNamco) || has_all(kCmu)) {
    const bool cmu = !has_all(kBandaiNamco);
    for (int k = 0; k < kJointCount; ++k) map[k] = cmu ? kCmu[k] : kBandaiNamco[k];
    unit = cmu ? 0.056444 : 0.01;
  } else {
    throw FormatError(name,
                      "unknown skeleton (known: Bandai-Namco, CMU joint names; hint: give "
                      "a joint map)");
  }
  const double scale = o.scale > 0 ? o.scale : unit;

  std::vector<Skeleton> raw;
  std::vector<double> values(channels);
  std::vector<Eigen::Matrix3d> R(joints.size());
  std::vector<Eigen::Vector3d> P(joints.size());
  for (int f = 0; f < static_cast<int>(frames); ++f) {
    for (double& v : values) v = p.number();
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const BvhJoint& j = joints[i];
      Eigen::Vector3d t = j.offset;
      Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
      for (std::size_t c = 0; c < j.channels.size(); ++c) {
        const std::string& ch = j.channels[c];
        const double v = values[j.first_channel + c];
        if (ch.size() == 9 && ch.compare(1, 8, "position") == 0) t[ch[0] - 'X'] = v;
        if (ch.size() == 9 && ch.compare(1, 8, "rotation") == 0) r = r * rotation(ch, v);
      }
      if (j.parent < 0) {
        R[i] = r, P[i] = t;
      } else {
        P[i] = P[j.parent] + R[j.parent] * t;
        R[i] = R[j.parent] * r;
      }
    }
    Skeleton s;
    for (int k = 0; k < kJointCount; ++k) s.row(k) = scale * P[index[map[k]]].transpose();
    // Bandai-Namco hand end sites sit on the wrist: extend the forearm by 30 % instead, so that
    // every Kinect bone has a length and a direction.
    for (auto [hand, wrist, elbow] : {std::array<int, 3>{7, 6, 5}, std::array<int, 3>{11, 10, 9}}) {
      if ((s.row(hand) - s.row(wrist)).norm() < 1e-6) {
        s.row(hand) = s.row(wrist) + 0.3 * (s.row(wrist) - s.row(elbow));
      }
    }
    raw.push_back(s);
  }
  // BVH +z forward faces the camera.
  return place_mocap_clip(raw, dt, Eigen::Vector3d::UnitZ(), o);
}

}  // namespace morphkit
