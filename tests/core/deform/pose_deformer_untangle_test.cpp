// SPDX-License-Identifier: GPL-3.0-or-later
// PoseDeformer untangling: postures whose creases close (the armpit, a bent elbow over the
// torso) fold the ARAP blend band; the untangling stage must leave no inverted triangle, on the
// fine grid mesh and on coarse and thin-triangle meshes like a contour triangulation's.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "core/deform/body_part.h"
#include "core/deform/pose_deformer.h"
#include "core/geometry/pi.h"
#include "deform_test_support.h"

using namespace morphkit;

namespace {

constexpr double kDeg = kPi / 180;
using test::Depth;
using test::pose;
using test::rotate;

double direction(const Joints2& J, const char* from, const char* to) {
  const Eigen::RowVector2d d = J.row(joint_index(to)) - J.row(joint_index(from));
  return std::atan2(d.y(), d.x());
}

// Local turn of the upper arm (side "Left" or "Right") that points it down, `inward` radians
// from the vertical toward the body's centre line (image y grows downwards).
double arm_down(const Joints2& rest, const std::string& side, double inward) {
  const double sign = side == "Right" ? 1.0 : -1.0;  // the right arm's centre is at +x
  const double target = std::atan2(std::cos(inward), sign * std::sin(inward));
  double turn = target - direction(rest, ("Shoulder" + side).c_str(), ("Elbow" + side).c_str());
  while (turn > kPi) turn -= 2 * kPi;
  while (turn < -kPi) turn += 2 * kPi;
  return turn;
}

struct Posture {
  std::string name;
  Joints2 joints;
  Depth depth;
};

std::vector<Posture> crease_postures(const Joints2& rest) {
  std::vector<Posture> out;
  const int er = joint_index("ElbowRight"), wr = joint_index("WristRight");
  const int el = joint_index("ElbowLeft"), wl = joint_index("WristLeft");
  for (const double bend : {70.0, 120.0}) {
    Depth local = Depth::Zero(), depth = Depth::Zero();
    local[er] = arm_down(rest, "Right", 0.25);
    local[wr] = -bend * kDeg;  // the right forearm turns toward the body centre
    depth[wr] = depth[joint_index("HandRight")] = 1;
    out.push_back({"right arm down-inward, elbow " + std::to_string(int(bend)),
                   pose(rest, local, Depth::Ones(), Eigen::RowVector2d::Zero()), depth});
  }
  {
    Depth local = Depth::Zero(), depth = Depth::Zero();
    local[er] = arm_down(rest, "Right", 0.15);
    local[el] = arm_down(rest, "Left", 0.15);
    local[wr] = -120 * kDeg;
    local[wl] = 120 * kDeg;
    depth[wr] = depth[joint_index("HandRight")] = 1;
    depth[wl] = depth[joint_index("HandLeft")] = 1.5;
    out.push_back(
        {"arms crossed", pose(rest, local, Depth::Ones(), Eigen::RowVector2d::Zero()), depth});
  }
  {
    Depth local = Depth::Zero(), depth = Depth::Zero();
    local[el] = arm_down(rest, "Left", 0.2);
    local[wl] = 90 * kDeg;
    depth[wl] = depth[joint_index("HandLeft")] = -1;  // behind the back
    out.push_back({"left hand behind the back",
                   pose(rest, local, Depth::Ones(), Eigen::RowVector2d::Zero()), depth});
  }
  // Harder than the brief's: the armpit closed further, the elbow bent further.
  for (const auto& [inward, bend] : {std::pair{0.5, 150.0}, {0.6, 100.0}, {0.4, 160.0}}) {
    Depth local = Depth::Zero(), depth = Depth::Zero();
    local[er] = arm_down(rest, "Right", inward);
    local[wr] = -bend * kDeg;
    depth[wr] = depth[joint_index("HandRight")] = 1;
    out.push_back({"right arm inward " + std::to_string(inward).substr(0, 3) + ", elbow " +
                       std::to_string(int(bend)),
                   pose(rest, local, Depth::Ones(), Eigen::RowVector2d::Zero()), depth});
  }
  for (const double bend : {120.0, 135.0, 150.0}) {
    Depth local = Depth::Zero(), depth = Depth::Zero();
    local[wr] = -bend * kDeg;
    depth[wr] = depth[joint_index("HandRight")] = 1;
    out.push_back({"abducted arm, elbow " + std::to_string(int(bend)),
                   pose(rest, local, Depth::Ones(), Eigen::RowVector2d::Zero()), depth});
  }
  return out;
}

std::vector<Posture> random_postures(const Joints2& rest) {
  std::mt19937 rng(20261212);
  std::vector<Posture> out;
  for (int trial = 0; trial < 50; ++trial) {
    const test::RandomPose p = test::random_pose(rng, rest);
    out.push_back({"random " + std::to_string(trial), p.joints, p.depth});
  }
  return out;
}

struct MeshCase {
  std::string name;
  test::GridMesh mesh;
  Joints2 joints = test::calibration_joints();
};

// The calibration figure with its arms abducted by `angle` from the vertical (the test figure's
// are at about 1 rad), bone lengths kept.
Joints2 abducted_joints(double angle) {
  Joints2 J = test::calibration_joints();
  for (const auto& [side, sign] : {std::pair{"Left", 1.0}, {"Right", -1.0}}) {
    const std::string s = side;
    const Eigen::RowVector2d dir(sign * std::sin(angle), std::cos(angle));
    for (const char* joint : {"Elbow", "Wrist", "Hand"}) {
      const int j = joint_index(std::string(joint) + s), p = kJointParent[j];
      const double length =
          (test::calibration_joints().row(j) - test::calibration_joints().row(p)).norm();
      J.row(j) = J.row(p) + length * dir;
    }
  }
  return J;
}

const std::vector<MeshCase>& meshes() {
  static const std::vector<MeshCase> all = [] {
    const Joints2 joints = test::calibration_joints();
    const SilhouetteMask mask = render_capsule_silhouette(joints, test::kFrame, test::kFrame);
    std::vector<MeshCase> m;
    m.push_back({"grid 3 px", test::grid_mesh(mask, 3)});
    m.push_back({"grid 6 px", test::grid_mesh(mask, 6)});
    m.push_back(
        {"grid 5 px jittered", test::jittered_mesh(test::grid_mesh(mask, 5), 5, 0.45, 6, 7)});
    m.push_back(
        {"grid 4 px jittered", test::jittered_mesh(test::grid_mesh(mask, 4), 4, 0.45, 5, 3)});
    m.push_back({"contour 2 px / 1", test::contour_mesh(mask, 2, 1)});
    m.push_back({"contour 2 px / 2", test::contour_mesh(mask, 2, 2)});
    m.push_back({"contour 3 px / 1", test::contour_mesh(mask, 3, 1)});
    const Joints2 low = abducted_joints(0.8);
    CapsuleFigure thick;
    thick.limb_radius = 8;
    const SilhouetteMask low_mask =
        render_capsule_silhouette(low, test::kFrame, test::kFrame, thick);
    m.push_back({"0.8 rad, r 8: contour 2 px / 1", test::contour_mesh(low_mask, 2, 1), low});
    m.push_back({"0.8 rad, r 8: grid 4 px jittered",
                 test::jittered_mesh(test::grid_mesh(low_mask, 4), 4, 0.45, 5, 5), low});
    m.push_back({"0.8 rad, r 8: grid 3 px", test::grid_mesh(low_mask, 3), low});
    m.push_back(
        {"grid 6 px jittered", test::jittered_mesh(test::grid_mesh(mask, 6), 6, 0.45, 5, 11)});
    return m;
  }();
  return all;
}

// The result's guarantees: never-released rigid vertices move by their bone's map exactly,
// released ones were rigid, and no triangle folds inside a part.
void check_guarantees(const PoseDeformer& deformer, const test::GridMesh& mesh,
                      const PoseDeformation& d, const Joints2& rest, const Joints2& posed) {
  REQUIRE(d.rigid.size() == mesh.V.rows());
  CHECK(d.inverted_inside_part == 0);
  int released = 0;
  double worst = 0;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    const int j = d.rigid[v];
    if (j == 0) {
      released += deformer.rigid_bone()[v] != 0;
      continue;
    }
    REQUIRE(j == deformer.rigid_bone()[v]);
    const int p = kJointParent[j];
    const Eigen::RowVector2d a = rest.row(p), b = rest.row(j), a2 = posed.row(p), b2 = posed.row(j);
    const double angle =
        std::atan2((b - a).x() * (b2 - a2).y() - (b - a).y() * (b2 - a2).x(), (b - a).dot(b2 - a2));
    const Eigen::RowVector2d t = 0.5 * (a2 + b2) - rotate(0.5 * (a + b), angle);
    worst = std::max(worst, (d.vertices.row(v) - (rotate(mesh.V.row(v), angle) + t)).norm());
  }
  CHECK(worst < 1e-9);
  CHECK(released == d.released_vertices);
  CHECK(d.inverted <= d.inverted_before_untangle);
}

std::vector<Posture> crease_and_random_postures(const Joints2& rest) {
  std::vector<Posture> all = crease_postures(rest);
  for (const Posture& p : random_postures(rest)) all.push_back(p);
  return all;
}

// Every posture of `postures(rest)` on every test mesh, deformed with `options`: the guarantees
// hold and no triangle is left inverted. Returns the most triangles ARAP alone inverted in one
// deformation (before untangling).
int check_no_inverted_triangle(std::vector<Posture> (*postures)(const Joints2& rest),
                               const PoseDeformOptions& options = {}) {
  int before = 0;
  for (const MeshCase& c : meshes()) {
    const Joints2& rest = c.joints;
    const PoseDeformer deformer(c.mesh.V, c.mesh.F, rest, options);
    for (const Posture& p : postures(rest)) {
      INFO(c.name << ", " << p.name);
      const PoseDeformation d = deformer.deform(p.joints, p.depth);
      INFO("inverted " << d.inverted_before_untangle << " -> " << d.inverted << " in "
                       << d.untangle_rounds << " rounds, " << d.released_vertices << " released");
      check_guarantees(deformer, c.mesh, d, rest, p.joints);
      CHECK(d.inverted == 0);
      before = std::max(before, d.inverted_before_untangle);
    }
  }
  return before;
}

}  // namespace

TEST_CASE("pose deformer untangling: the test meshes are coarse and thin", "[deform]") {
  const auto& m = meshes();
  for (const MeshCase& c : m) {
    INFO(c.name << ": " << c.mesh.F.rows() << " triangles, min angle "
                << test::mesh_min_angle(c.mesh.V, c.mesh.F));
    for (Eigen::Index f = 0; f < c.mesh.F.rows(); ++f) {
      const Eigen::Vector2d a = c.mesh.V.row(c.mesh.F(f, 0)), b = c.mesh.V.row(c.mesh.F(f, 1)),
                            q = c.mesh.V.row(c.mesh.F(f, 2));
      REQUIRE((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x() > 0);
    }
  }
  CHECK(m[1].mesh.F.rows() < 1000);
  CHECK(test::mesh_min_angle(m[2].mesh.V, m[2].mesh.F) < 10);
  CHECK(test::mesh_min_angle(m[3].mesh.V, m[3].mesh.F) < 10);
}

TEST_CASE("pose deformer untangling: closed creases leave no inverted triangle", "[deform]") {
  check_no_inverted_triangle(crease_postures);
}

TEST_CASE("pose deformer untangling: random poses leave no inverted triangle", "[deform]") {
  check_no_inverted_triangle(random_postures);
}

TEST_CASE("pose deformer untangling: narrow blend bands fold every crease, and are untangled",
          "[deform]") {
  // blend_width 0.1 leaves the blend bands little room, so that the rigid handles on the two
  // sides of a bent joint overlap: ARAP alone inverts 5 to 75 triangles per pose here.
  PoseDeformOptions narrow;
  narrow.blend_width = 0.1;
  const int before = check_no_inverted_triangle(crease_and_random_postures, narrow);
  CHECK(before >= 20);  // the stress is real
}

TEST_CASE("pose deformer untangling: off, the ARAP result is returned as it is", "[deform]") {
  const Joints2 rest = test::calibration_joints();
  const MeshCase& c = meshes()[1];
  PoseDeformOptions off;
  off.untangle_rounds = 0;
  const PoseDeformer plain(c.mesh.V, c.mesh.F, rest, off), untangled(c.mesh.V, c.mesh.F, rest);
  const Posture p = crease_postures(rest)[1];
  const PoseDeformation a = plain.deform(p.joints, p.depth),
                        b = untangled.deform(p.joints, p.depth);
  CHECK(a.untangle_rounds == 0);
  CHECK(a.released_vertices == 0);
  CHECK(a.rigid == plain.rigid_bone());
  CHECK(a.inverted == a.inverted_before_untangle);
  CHECK(b.inverted_before_untangle == a.inverted);
  // At the calibration posture nothing is inverted and nothing is released.
  const PoseDeformation identity = untangled.deform(rest, p.depth);
  CHECK((identity.vertices - c.mesh.V).cwiseAbs().maxCoeff() == 0);
  CHECK(identity.untangle_rounds == 0);
  CHECK(identity.rigid == untangled.rigid_bone());
  PoseDeformOptions bad;
  bad.untangle_rounds = -1;
  CHECK_THROWS(PoseDeformer(c.mesh.V, c.mesh.F, rest, bad));
}
