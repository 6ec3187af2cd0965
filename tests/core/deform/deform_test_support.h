// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared fixtures of the deform tests: a calibration figure in a 256 x 256 frame, a grid mesh
// of its capsule silhouette (core tests link only core, so no contour tracing), a jittered
// (thin-triangle) variant, a contour-only CDT of the grid mesh's boundary (core's cdt_polygon),
// a triangle rasteriser and IoU; forward kinematics of the joints and a random posture generator.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/deform/capsule_silhouette.h"
#include "core/deform/joint_camera.h"
#include "core/geometry/pi.h"
#include "core/geometry/polygon.h"
#include "core/geometry/triangle_min_angle.h"
#include "core/triangulation/cdt_cgal.h"

namespace morphkit::test {

constexpr int kFrame = 256;

// Symmetric about x = 127.5 (mirror c -> 255 - c), coordinates exact in binary. The person's
// left is on the image's right (facing the camera); arms spread sideways and down, legs apart.
inline Joints2 calibration_joints() {
  Joints2 J;
  J << 127.5, 140,  // HipCenter
      127.5, 110,   // Spine
      127.5, 76,    // ShoulderCenter
      127.5, 46,    // Head
      157.5, 80,    // ShoulderLeft
      189.5, 100,   // ElbowLeft
      219.5, 120,   // WristLeft
      229.5, 127,   // HandLeft
      97.5, 80,     // ShoulderRight
      65.5, 100,    // ElbowRight
      35.5, 120,    // WristRight
      25.5, 127,    // HandRight
      141.5, 146,   // HipLeft
      153.5, 190,   // KneeLeft
      161.5, 230,   // AnkleLeft
      171.5, 238,   // FootLeft
      113.5, 146,   // HipRight
      101.5, 190,   // KneeRight
      93.5, 230,    // AnkleRight
      83.5, 238;    // FootRight
  return J;
}

struct GridMesh {
  Points2 V;
  Triangles F;
};

// Grid points `spacing` apart; a cell becomes two CCW triangles when its four corners are inside
// the mask; only the largest vertex-connected component of cells is kept.
inline GridMesh grid_mesh(const SilhouetteMask& mask, int spacing) {
  const int nx = (mask.width - 1) / spacing + 1, ny = (mask.height - 1) / spacing + 1;
  auto inside = [&](int i, int j) {
    return mask.pixels[(j * spacing) * mask.width + i * spacing] != 0;
  };
  std::vector<int> parent(nx * ny);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<int> cells;
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      if (!(inside(i, j) && inside(i + 1, j) && inside(i, j + 1) && inside(i + 1, j + 1))) continue;
      cells.push_back(j * nx + i);
      const int corners[3] = {j * nx + i + 1, (j + 1) * nx + i, (j + 1) * nx + i + 1};
      for (int c : corners) parent[find(c)] = find(j * nx + i);
    }
  }
  std::vector<int> size(nx * ny, 0);
  for (int c : cells) ++size[find(c)];
  const int biggest = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  std::vector<int> index(nx * ny, -1);
  std::vector<std::array<int, 3>> tris;
  std::vector<std::array<double, 2>> pts;
  auto vertex = [&](int g) {
    if (index[g] < 0) {
      index[g] = static_cast<int>(pts.size());
      pts.push_back(
          {static_cast<double>((g % nx) * spacing), static_cast<double>((g / nx) * spacing)});
    }
    return index[g];
  };
  for (int c : cells) {
    if (find(c) != biggest) continue;
    const int a = vertex(c), b = vertex(c + 1), d = vertex(c + nx), e = vertex(c + nx + 1);
    tris.push_back({a, b, e});  // (x, y), (x + h, y), (x + h, y + h): positive area2
    tris.push_back({a, e, d});
  }
  GridMesh m;
  m.V.resize(static_cast<Eigen::Index>(pts.size()), 2);
  for (std::size_t i = 0; i < pts.size(); ++i)
    m.V.row(static_cast<Eigen::Index>(i)) << pts[i][0], pts[i][1];
  m.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t f = 0; f < tris.size(); ++f)
    m.F.row(static_cast<Eigen::Index>(f)) << tris[f][0], tris[f][1], tris[f][2];
  return m;
}

// The calibration figure, its capsule silhouette and grid mesh at spacing 3, built once.
struct CalibrationFigure {
  Joints2 joints = calibration_joints();
  SilhouetteMask mask = render_capsule_silhouette(joints, kFrame, kFrame);
  GridMesh mesh = grid_mesh(mask, 3);
};

inline const CalibrationFigure& calibration_figure() {
  static const CalibrationFigure f;
  return f;
}

// A contour-only triangulation like the real pipeline's: the boundary loop of the grid mesh at
// `spacing`, every `step`-th vertex kept, then constrained Delaunay (no interior vertex), so
// that the limbs are strips of long thin triangles spanning their width. Empty if the
// subsampled loop is not simple.
inline GridMesh contour_mesh(const SilhouetteMask& mask, int spacing, int step) {
  const GridMesh g = grid_mesh(mask, spacing);
  std::map<std::pair<int, int>, int> directed;
  for (Eigen::Index f = 0; f < g.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++directed[{g.F(f, k), g.F(f, (k + 1) % 3)}];
  std::map<int, std::vector<int>> next;
  for (const auto& [e, n] : directed)
    if (!directed.count({e.second, e.first})) next[e.first].push_back(e.second);
  // Walk the loops; at a pinch vertex take the first unused edge.
  std::vector<int> best;
  std::map<int, std::size_t> used;
  for (const auto& [start, outs] : next) {
    if (used[start] >= outs.size()) continue;
    std::vector<int> loop;
    int v = start;
    while (used[v] < next[v].size()) {
      loop.push_back(v);
      v = next[v][used[v]++];
    }
    if (loop.size() > best.size()) best = loop;
  }
  GridMesh m;
  const int n = static_cast<int>(best.size()) / step;
  m.V.resize(n, 2);
  for (int i = 0; i < n; ++i) m.V.row(i) = g.V.row(best[static_cast<std::size_t>(i) * step]);
  try {
    m.F = cdt_polygon(m.V);
  } catch (...) {
    m.F.resize(0, 3);
  }
  return m;
}

// Smallest angle of triangle f, in degrees.
inline double triangle_min_angle(const Points2& V, const Triangles& F, Eigen::Index f) {
  return morphkit::triangle_min_angle(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))) * 180 / kPi;
}

inline double mesh_min_angle(const Points2& V, const Triangles& F) {
  double smallest = 180;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    smallest = std::min(smallest, triangle_min_angle(V, F, f));
  return smallest;
}

// The grid mesh with its interior vertices (not on a boundary edge) jittered by up to
// `fraction` of `spacing` in each coordinate, each move kept only if every incident triangle
// stays counter-clockwise with angles >= min_degrees: many long thin triangles, as a contour
// triangulation of a small picture gives, the silhouette unchanged.
inline GridMesh jittered_mesh(GridMesh m, int spacing, double fraction, double min_degrees,
                              unsigned seed, int passes = 3) {
  std::map<std::pair<int, int>, int> edge_count;
  std::vector<std::vector<int>> incident(static_cast<std::size_t>(m.V.rows()));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      ++edge_count[{std::min(a, b), std::max(a, b)}];
      incident[a].push_back(static_cast<int>(f));
    }
  }
  std::vector<char> boundary(static_cast<std::size_t>(m.V.rows()), 0);
  for (const auto& [e, n] : edge_count)
    if (n == 1) boundary[e.first] = boundary[e.second] = 1;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-fraction * spacing, fraction * spacing);
  for (int pass = 0; pass < passes; ++pass) {
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
      if (boundary[v]) continue;
      const Eigen::RowVector2d old = m.V.row(v);
      m.V.row(v) = old + Eigen::RowVector2d(jitter(rng), jitter(rng));
      bool ok = true;
      for (int f : incident[v]) {
        const Eigen::Vector2d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)),
                              c = m.V.row(m.F(f, 2));
        const double area2 = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
        ok = ok && area2 > 0 && triangle_min_angle(m.V, m.F, f) >= min_degrees;
      }
      if (!ok) m.V.row(v) = old;
    }
  }
  return m;
}

// Pixels (c, r) whose centre lies in some triangle of either orientation: 1, else 0.
inline std::vector<std::uint8_t> rasterise(const Points2& V, const Triangles& F, int width,
                                           int height) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(width) * height, 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
    auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
      return (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
    };
    const double s = orient(a, b, c);
    if (s == 0) continue;
    const int c0 = std::max(0, static_cast<int>(std::floor(std::min({a.x(), b.x(), c.x()}))));
    const int c1 =
        std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x(), b.x(), c.x()}))));
    const int r0 = std::max(0, static_cast<int>(std::floor(std::min({a.y(), b.y(), c.y()}))));
    const int r1 =
        std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y(), b.y(), c.y()}))));
    for (int r = r0; r <= r1; ++r) {
      for (int col = c0; col <= c1; ++col) {
        const Eigen::Vector2d p(col, r);
        if (orient(a, b, p) * s >= 0 && orient(b, c, p) * s >= 0 && orient(c, a, p) * s >= 0) {
          out[static_cast<std::size_t>(r) * width + col] = 1;
        }
      }
    }
  }
  return out;
}

inline double iou(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
}

using Depth = Eigen::Matrix<double, kJointCount, 1>;

inline Eigen::RowVector2d rotate(const Eigen::RowVector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

// Forward kinematics in the image plane: bone j turns by local[j] (radians, accumulated down
// the tree) and is scaled by length[j] (a stand-in for foreshortening).
inline Joints2 pose(const Joints2& rest, const Depth& local, const Depth& length,
                    Eigen::RowVector2d shift) {
  Joints2 out;
  Depth total = Depth::Zero();
  out.row(0) = rest.row(0) + shift;
  for (int j = 1; j < kJointCount; ++j) {
    const int p = kJointParent[j];
    total[j] = total[p] + local[j];
    out.row(j) = out.row(p) + length[j] * rotate(rest.row(j) - rest.row(p), total[j]);
  }
  return out;
}

struct RandomPose {
  Joints2 joints;
  Depth depth;
};

// One random posture of `rest`, drawn from `rng` (the draw order fixes the poses a seed gives):
// small torso turns, the head, elbows and knees bending in mirrored directions on the two sides,
// bone lengths 0.8 to 1, depths in [-1, 1] and a shift of up to 10 px.
inline RandomPose random_pose(std::mt19937& rng, const Joints2& rest) {
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const double deg = kPi / 180;
  Depth local = Depth::Zero(), length = Depth::Ones(), depth = Depth::Zero();
  for (const char* torso :
       {"Spine", "ShoulderCenter", "ShoulderLeft", "ShoulderRight", "HipLeft", "HipRight"}) {
    local[joint_index(torso)] = uniform(-8, 8) * deg;
  }
  local[joint_index("Head")] = uniform(-20, 20) * deg;
  // Left and right bend in mirrored directions, as elbows and knees do.
  for (const auto& [side, sign] : {std::pair{"Left", 1.0}, {"Right", -1.0}}) {
    const std::string s = side;
    local[joint_index("Elbow" + s)] = uniform(-80, 60) * deg * sign;
    local[joint_index("Wrist" + s)] = uniform(0, 140) * deg * sign;
    local[joint_index("Hand" + s)] = uniform(-30, 30) * deg;
    local[joint_index("Knee" + s)] = uniform(-35, 25) * deg * sign;
    local[joint_index("Ankle" + s)] = uniform(0, 100) * deg * -sign;
    local[joint_index("Foot" + s)] = uniform(-20, 20) * deg;
  }
  for (int j = 1; j < kJointCount; ++j) {
    length[j] = uniform(0.8, 1.0);
    depth[j] = uniform(-1, 1);
  }
  // Braced initialisation: the two shift draws are made left to right.
  return {pose(rest, local, length, {uniform(-10, 10), uniform(-10, 10)}), depth};
}

}  // namespace morphkit::test
