// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/deform/pose_deformer.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

#include "core/deform/body_part.h"
#include "core/errors.h"
#include "core/geometry/vec2.h"

namespace morphkit {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

Vec2 closest_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return a + t * d;
}

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (p - closest_on_segment(p, a, b)).norm();
}

// Distance from p to the triangle (a, b, c) of either orientation, 0 inside.
double triangle_distance(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  const double s = orient2(a, b, c);
  const double u = orient2(a, b, p) * s, v = orient2(b, c, p) * s, w = orient2(c, a, p) * s;
  if (u >= 0 && v >= 0 && w >= 0) return 0;
  return std::min(
      {segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
}

std::string pixels_text(double d) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", d);
  return buffer;
}

// Uniform grid of triangle bounding boxes over a fixed point set, for "is this point on the mesh"
// and "which triangles may touch this box" queries.
class TriangleGrid {
public:
  TriangleGrid(const Points2& V, const Triangles& F, double cell) : V_(V), F_(F) {
    const Eigen::RowVector2d lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
    origin_ = lo.transpose();
    // Cap the cell count so that a few stray vertices far away cannot blow up memory.
    const double extent = std::max(hi.x() - lo.x(), hi.y() - lo.y());
    cell_ = std::max({cell, extent / 512.0, 1e-9});
    nx_ = static_cast<int>((hi.x() - lo.x()) / cell_) + 1;
    ny_ = static_cast<int>((hi.y() - lo.y()) / cell_) + 1;
    cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
      double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
      for (int k = 0; k < 3; ++k) {
        x0 = std::min(x0, V(F(f, k), 0)), x1 = std::max(x1, V(F(f, k), 0));
        y0 = std::min(y0, V(F(f, k), 1)), y1 = std::max(y1, V(F(f, k), 1));
      }
      for (int r = row(y0); r <= row(y1); ++r)
        for (int c = col(x0); c <= col(x1); ++c) cells_[index(c, r)].push_back(static_cast<int>(f));
    }
  }

  int col(double x) const {
    return std::clamp(static_cast<int>(std::floor((x - origin_.x()) / cell_)), 0, nx_ - 1);
  }
  int row(double y) const {
    return std::clamp(static_cast<int>(std::floor((y - origin_.y()) / cell_)), 0, ny_ - 1);
  }
  std::size_t index(int c, int r) const { return static_cast<std::size_t>(r) * nx_ + c; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  const std::vector<int>& cell(int c, int r) const { return cells_[index(c, r)]; }

  /// True if p is within tol (< one cell) of a triangle.
  bool near_mesh(const Vec2& p, double tol) const {
    const double fx = (p.x() - origin_.x()) / cell_, fy = (p.y() - origin_.y()) / cell_;
    if (fx < -1 || fy < -1 || fx > nx_ + 1 || fy > ny_ + 1) return false;
    const int c = col(p.x()), r = row(p.y());
    for (int rr = std::max(0, r - 1); rr <= std::min(ny_ - 1, r + 1); ++rr) {
      for (int cc = std::max(0, c - 1); cc <= std::min(nx_ - 1, c + 1); ++cc) {
        for (int f : cells_[index(cc, rr)]) {
          if (triangle_distance(p, V_.row(F_(f, 0)), V_.row(F_(f, 1)), V_.row(F_(f, 2))) <= tol) {
            return true;
          }
        }
      }
    }
    return false;
  }

private:
  const Points2& V_;
  const Triangles& F_;
  Vec2 origin_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> cells_;
};

// Area of the intersection of two triangles given counter-clockwise (Sutherland-Hodgman).
double intersection_area(std::array<Vec2, 3> a, std::array<Vec2, 3> b) {
  std::vector<Vec2> poly(a.begin(), a.end()), next;
  for (int e = 0; e < 3 && !poly.empty(); ++e) {
    const Vec2 p = b[e], q = b[(e + 1) % 3];
    next.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& s = poly[i];
      const Vec2& t = poly[(i + 1) % poly.size()];
      const double ds = orient2(p, q, s), dt = orient2(p, q, t);
      if (ds >= 0) next.push_back(s);
      if ((ds >= 0) != (dt >= 0)) next.push_back(s + (ds / (ds - dt)) * (t - s));
    }
    poly.swap(next);
  }
  double area2 = 0;
  for (std::size_t i = 0; i < poly.size(); ++i)
    area2 += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * area2;
}

// The joint shared by bones k and m (each bone j = parent(j) -> j), or -1.
int shared_joint(int k, int m) {
  const int pk = kJointParent[k], pm = kJointParent[m];
  if (pk == pm) return pk;
  if (pk == m) return m;
  if (pm == k) return k;
  return -1;
}

struct BoneMap {
  double c = 1, s = 0;  // rotation
  Vec2 t = Vec2::Zero();
  bool identity = true;
  Vec2 apply(const Vec2& p) const {
    return {c * p.x() - s * p.y() + t.x(), s * p.x() + c * p.y() + t.y()};
  }
  // The displacement apply(p) - p, exactly zero for the identity map.
  Vec2 displacement(const Vec2& p) const {
    return {(c - 1) * p.x() - s * p.y() + t.x(), s * p.x() + (c - 1) * p.y() + t.y()};
  }
};

struct Neighbour {
  int vertex;
  double weight;
};

}  // namespace

struct PoseDeformer::Impl {
  Points2 rest;
  Triangles F;
  Joints2 rest_joints;
  PoseDeformOptions options;
  Eigen::VectorXi bone1, bone2;  // #V nearest and blending bone (bone2 = bone1 when rigid)
  Eigen::VectorXd weight1;       // #V weight of bone1
  Eigen::VectorXi rigid;         // #V rigid bone or 0
  Eigen::VectorXi triangle_bone, triangle_part;
  double mean_edge = 1;
  std::vector<int> free_vertices;                  // blend-zone vertices
  std::vector<int> free_index;                     // #V -> index into free_vertices or -1
  std::vector<std::vector<Neighbour>> neighbours;  // cotangent weights, clamped positive
  double regulariser = 0;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  // Untangling: one-ring adjacency, incident triangles, per-triangle rest gradients (J_f =
  // sum_k p_k g_k^T), rest areas and the rest height of each corner over its opposite edge.
  std::vector<std::vector<int>> ring, incident;
  std::vector<std::array<Vec2, 3>> gradient;
  std::vector<double> rest_area;
  std::vector<std::array<double, 3>> rest_height;
  std::vector<double> local_edge;  // #V shortest rest length of the incident edges

  void check() const;
  void bind();
  void factorise();
  void prepare_untangling();
  bool inverted(const Points2& V, Eigen::Index f) const {
    return !(orient2(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))) > 0);
  }
  int count_inverted(const Points2& V) const {
    int n = 0;
    for (Eigen::Index f = 0; f < F.rows(); ++f) n += inverted(V, f);
    return n;
  }
  /// Runs the untangling rounds on V; returns the rounds run and sets released (#V, 1 = a rigid
  /// vertex released in the kept state).
  int untangle(Points2& V, const std::array<double, kJointCount>& bone_angle,
               std::vector<char>& released) const;
  bool kernel_move(Points2& V, int v, const Vec2& centre, double box) const;
  std::vector<std::pair<int, int>> overlaps(const Points2& V, const Eigen::VectorXi& part) const;
};

void PoseDeformer::Impl::check() const {
  const Eigen::Index nv = rest.rows();
  if (nv == 0 || F.rows() == 0) throw InvalidInput("calibration mesh has no vertices or triangles");
  if (F.minCoeff() < 0 || F.maxCoeff() >= nv) {
    throw InvalidInput("triangle vertex index out of range [0, " + std::to_string(nv - 1) + "]");
  }
  if (!rest.allFinite() || !rest_joints.allFinite()) {
    throw InvalidInput("calibration mesh or skeleton is not finite");
  }
  if (!(options.blend_width >= 0 && options.blend_width <= 0.5)) {
    throw InvalidInput("blend width " + std::to_string(options.blend_width) + " not in [0, 0.5]");
  }
  if (options.arap_iterations < 0 || !(options.max_joint_outside >= 0) ||
      !(options.overlap_area >= 0) || options.untangle_rounds < 0 ||
      options.untangle_iterations < 0) {
    throw InvalidInput(
        "pose deform options: iterations, rounds, joint tolerance and overlap area must be >= 0");
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    if (!(orient2(rest.row(F(f, 0)), rest.row(F(f, 1)), rest.row(F(f, 2))) > 0)) {
      throw InvalidInput("calibration triangle " + std::to_string(f) +
                         " is not counter-clockwise (or degenerate)");
    }
  }
  for (int j = 1; j < kJointCount; ++j) {
    if (!((rest_joints.row(j) - rest_joints.row(kJointParent[j])).norm() > 1e-9)) {
      throw InvalidInput("bone '" + std::string(kJointNames[kJointParent[j]]) + "' -> '" +
                         std::string(kJointNames[j]) + "' has zero length");
    }
  }
  for (int j = 0; j < kJointCount; ++j) {
    const Vec2 p = rest_joints.row(j).transpose();
    double d = kInf;
    for (Eigen::Index f = 0; f < F.rows() && d > 0; ++f) {
      d = std::min(d,
                   triangle_distance(p, rest.row(F(f, 0)), rest.row(F(f, 1)), rest.row(F(f, 2))));
    }
    if (d > options.max_joint_outside) {
      throw InvalidInput("joint '" + std::string(kJointNames[j]) + "' is " + pixels_text(d) +
                         " pixels outside the calibration shape");
    }
  }
}

void PoseDeformer::Impl::bind() {
  const int nv = static_cast<int>(rest.rows());
  double edge_sum = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      edge_sum += (rest.row(F(f, k)) - rest.row(F(f, (k + 1) % 3))).norm();
  mean_edge = edge_sum / (3.0 * static_cast<double>(F.rows()));
  // Samples half an edge apart catch any background gap the mesh itself resolves.
  const double step = 0.5 * mean_edge, tol = 0.25 * step;
  const TriangleGrid grid(rest, F, 2.0 * mean_edge);
  auto visible = [&](const Vec2& p, const Vec2& q) {
    const int n = static_cast<int>(std::ceil((q - p).norm() / step));
    for (int i = 1; i <= n; ++i) {
      if (!grid.near_mesh(p + (static_cast<double>(i) / n) * (q - p), tol)) return false;
    }
    return true;
  };
  std::array<double, kJointCount> length{};
  double longest = 0;
  for (int j = 1; j < kJointCount; ++j) {
    length[j] = (rest_joints.row(j) - rest_joints.row(kJointParent[j])).norm();
    longest = std::max(longest, length[j]);
  }
  const double reach = options.blend_width * longest;

  bone1.resize(nv), bone2.resize(nv), weight1.resize(nv), rigid.resize(nv);
  for (int v = 0; v < nv; ++v) {
    const Vec2 p = rest.row(v).transpose();
    std::array<double, kJointCount> dist{};
    std::array<Vec2, kJointCount> closest;
    std::array<int, kJointCount - 1> order{};
    for (int j = 1; j < kJointCount; ++j) {
      closest[j] = closest_on_segment(p, rest_joints.row(kJointParent[j]), rest_joints.row(j));
      dist[j] = (p - closest[j]).norm();
      order[j - 1] = j;
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return dist[a] < dist[b]; });
    int k = -1, m = -1;
    for (int j : order) {
      if (k >= 0 && dist[j] > dist[k] + reach) break;
      if (!visible(p, closest[j])) continue;
      if (k < 0) {
        k = j;
      } else {
        m = j;
        break;
      }
    }
    if (k < 0) k = order[0];  // no bone seen (a joint off the mesh): plain Euclidean
    bone1[v] = bone2[v] = k;
    weight1[v] = 1;
    rigid[v] = k;
    if (m < 0) continue;
    const double w = options.blend_width * std::min(length[k], length[m]);
    if (!(w > 0)) continue;
    double s = dist[m] - dist[k];
    const int J = shared_joint(k, m);
    if (J >= 0) {
      auto away = [&](int bone) {
        const int other = bone == J ? kJointParent[bone] : bone;
        return Vec2((rest_joints.row(other) - rest_joints.row(J)).normalized().transpose());
      };
      const Vec2 n = away(k) - away(m);
      if (n.norm() > 1e-6) s = (p - Vec2(rest_joints.row(J).transpose())).dot(n.normalized());
    }
    const double wk = smoothstep((s + w) / (2.0 * w));
    if (wk >= 1) continue;
    if (wk <= 0) {
      bone1[v] = bone2[v] = rigid[v] = m;
      continue;
    }
    bone2[v] = m;
    weight1[v] = wk;
    rigid[v] = 0;
  }

  triangle_bone.resize(F.rows());
  triangle_part.resize(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::array<double, kJointCount> sum{};
    for (int c = 0; c < 3; ++c) {
      const int v = F(f, c);
      sum[bone1[v]] += weight1[v];
      sum[bone2[v]] += 1.0 - weight1[v];
    }
    int best = 1;
    for (int j = 2; j < kJointCount; ++j)
      if (sum[j] > sum[best]) best = j;
    triangle_bone[f] = best;
    triangle_part[f] = body_part_of_bone(best);
  }
}

void PoseDeformer::Impl::factorise() {
  const int nv = static_cast<int>(rest.rows());
  free_index.assign(nv, -1);
  free_vertices.clear();
  for (int v = 0; v < nv; ++v) {
    if (rigid[v] == 0) {
      free_index[v] = static_cast<int>(free_vertices.size());
      free_vertices.push_back(v);
    }
  }
  if (free_vertices.empty() || options.arap_iterations == 0) return;
  // Cotangent weight of edge (a, b): half the cotangents of the angles facing it. Clamped to a
  // small positive value so that obtuse triangles keep the matrix positive definite.
  std::unordered_map<long long, double> edge;
  auto key = [nv](int a, int b) {
    return static_cast<long long>(std::min(a, b)) * nv + std::max(a, b);
  };
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3), c = F(f, (k + 2) % 3);
      const Vec2 u = rest.row(a) - rest.row(c), w = rest.row(b) - rest.row(c);
      edge[key(a, b)] += 0.5 * u.dot(w) / std::abs(cross2(u, w));
    }
  }
  neighbours.assign(nv, {});
  double total = 0;
  for (const auto& [k, w0] : edge) {
    const int a = static_cast<int>(k / nv), b = static_cast<int>(k % nv);
    const double w = std::max(w0, 1e-2);
    neighbours[a].push_back({b, w});
    neighbours[b].push_back({a, w});
    total += 2 * w;
  }
  // A vanishing pull towards the skinned position keeps a blend zone without handles solvable.
  regulariser = 1e-9 * total / nv;
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t i = 0; i < free_vertices.size(); ++i) {
    double diagonal = regulariser;
    for (const Neighbour& n : neighbours[free_vertices[i]]) {
      diagonal += n.weight;
      if (free_index[n.vertex] >= 0)
        entries.emplace_back(static_cast<int>(i), free_index[n.vertex], -n.weight);
    }
    entries.emplace_back(static_cast<int>(i), static_cast<int>(i), diagonal);
  }
  const int n = static_cast<int>(free_vertices.size());
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(entries.begin(), entries.end());
  solver.compute(L);
  if (solver.info() != Eigen::Success)
    throw SolverError("pose deformer: ARAP factorisation failed");
}

void PoseDeformer::Impl::prepare_untangling() {
  const int nv = static_cast<int>(rest.rows());
  const Eigen::Index nf = F.rows();
  ring.assign(nv, {});
  incident.assign(nv, {});
  gradient.resize(nf);
  rest_area.resize(nf);
  rest_height.resize(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const Vec2 p0 = rest.row(F(f, 0)), p1 = rest.row(F(f, 1)), p2 = rest.row(F(f, 2));
    Eigen::Matrix2d E;
    E.col(0) = p1 - p0;
    E.col(1) = p2 - p0;
    const Eigen::Matrix2d inv = E.inverse();
    gradient[f][1] = inv.row(0).transpose();
    gradient[f][2] = inv.row(1).transpose();
    gradient[f][0] = -(gradient[f][1] + gradient[f][2]);
    const double area2 = orient2(p0, p1, p2);
    rest_area[f] = 0.5 * area2;
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      const Vec2 a = rest.row(F(f, (k + 1) % 3)), b = rest.row(F(f, (k + 2) % 3));
      rest_height[f][k] = area2 / (b - a).norm();
      incident[v].push_back(static_cast<int>(f));
      for (int d = 1; d < 3; ++d) ring[v].push_back(F(f, (k + d) % 3));
    }
  }
  local_edge.assign(nv, mean_edge);
  for (int v = 0; v < nv; ++v) {
    auto& r = ring[v];
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    double shortest = kInf;
    for (int u : r) shortest = std::min(shortest, (rest.row(u) - rest.row(v)).norm());
    if (!r.empty()) local_edge[v] = shortest;
  }
}

// Untangling move of vertex v with some incident triangle inverted. Within the L-infinity box of
// half-size `box` around `centre`, p* maximises the smallest relative height (height of v over
// the opposite edge / its rest height) of v's incident triangles: a linear program in (x, y, t),
// solved by enumerating its vertices. If that maximum t* is not positive (empty kernel) v goes
// to p*; otherwise to the nearest point where every incident height reaches min(0.2, 0.9 t*)
// (a 2D QP: a projection on one constraint line or the corner of two). Returns true if v moved.
bool PoseDeformer::Impl::kernel_move(Points2& V, int v, const Vec2& centre, double box) const {
  constexpr double kGoal = 0.2;
  struct Half {  // t <= a . p + b
    Vec2 a;
    double b;
  };
  std::vector<Half> halves;
  for (int f : incident[v]) {
    int k = 0;
    while (F(f, k) != v) ++k;
    const Vec2 a = V.row(F(f, (k + 1) % 3)), b = V.row(F(f, (k + 2) % 3));
    const double len = (b - a).norm();
    const double scale = 1.0 / (std::max(len, 1e-12) * rest_height[f][k]);
    // orient2(p, a, b) = cross(a, b) + p.x (a.y - b.y) + p.y (b.x - a.x)
    halves.push_back({scale * Vec2(a.y() - b.y(), b.x() - a.x()), scale * cross2(a, b)});
  }
  const Vec2 p0 = V.row(v).transpose();
  auto value = [&](const Vec2& p) {
    double t = kInf;
    for (const Half& h : halves) t = std::min(t, h.a.dot(p) + h.b);
    return t;
  };
  const double now = value(p0);
  if (now > 0) return false;
  // Constraints n . (x, y, t) <= c.
  std::vector<std::pair<Eigen::Vector3d, double>> rows;
  for (const Half& h : halves) rows.push_back({Eigen::Vector3d(-h.a.x(), -h.a.y(), 1), h.b});
  rows.push_back({Eigen::Vector3d(1, 0, 0), centre.x() + box});
  rows.push_back({Eigen::Vector3d(-1, 0, 0), -(centre.x() - box)});
  rows.push_back({Eigen::Vector3d(0, 1, 0), centre.y() + box});
  rows.push_back({Eigen::Vector3d(0, -1, 0), -(centre.y() - box)});
  const std::size_t m = rows.size();
  double best_t = -kInf;
  Vec2 best = p0;
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = i + 1; j < m; ++j) {
      for (std::size_t k = j + 1; k < m; ++k) {
        Eigen::Matrix3d A;
        A.row(0) = rows[i].first.transpose();
        A.row(1) = rows[j].first.transpose();
        A.row(2) = rows[k].first.transpose();
        const double det = A.determinant();
        if (std::abs(det) < 1e-12) continue;
        const Eigen::Vector3d x =
            A.inverse() * Eigen::Vector3d(rows[i].second, rows[j].second, rows[k].second);
        if (!(x.z() > best_t)) continue;
        bool feasible = true;
        for (std::size_t r = 0; r < m && feasible; ++r) {
          feasible = rows[r].first.dot(x) <= rows[r].second + 1e-9 * (1 + std::abs(rows[r].second));
        }
        if (feasible) best_t = x.z(), best = x.head<2>();
      }
    }
  }
  const double top = value(best);
  if (!(top > now)) return false;
  if (!(top > 0)) {  // empty kernel: the least-violating point
    V.row(v) = best.transpose();
    return true;
  }
  // The nearest point of p0 where every incident triangle reaches the goal: p0 projected on
  // one constraint line or the corner of two (a 2D QP, enumerated).
  const double goal = std::min(kGoal, 0.9 * top);
  auto feasible = [&](const Vec2& p) {
    for (const Half& h : halves)
      if (h.a.dot(p) + h.b < goal * (1 - 1e-9)) return false;
    return true;
  };
  Vec2 chosen = best;
  double chosen_d = (best - p0).squaredNorm();
  auto consider = [&](const Vec2& p) {
    const double d = (p - p0).squaredNorm();
    if (d < chosen_d && feasible(p)) chosen = p, chosen_d = d;
  };
  for (std::size_t i = 0; i < halves.size(); ++i) {
    const Half& h = halves[i];
    const double n2 = h.a.squaredNorm();
    if (n2 > 0) consider(p0 + ((goal - h.a.dot(p0) - h.b) / n2) * h.a);
    for (std::size_t j = i + 1; j < halves.size(); ++j) {
      const Half& g = halves[j];
      const double det = cross2(h.a, g.a);
      if (std::abs(det) < 1e-12 * std::sqrt(n2 * g.a.squaredNorm())) continue;
      const double r1 = goal - h.b, r2 = goal - g.b;
      consider(Vec2((r1 * g.a.y() - r2 * h.a.y()) / det, (h.a.x() * r2 - g.a.x() * r1) / det));
    }
  }
  V.row(v) = chosen.transpose();
  return true;
}

int PoseDeformer::Impl::untangle(Points2& V, const std::array<double, kJointCount>& bone_angle,
                                 std::vector<char>& released) const {
  const int nv = static_cast<int>(rest.rows());
  const Eigen::Index nf = F.rows();
  released.assign(nv, 0);
  int best_count = count_inverted(V);
  if (best_count == 0 || options.untangle_rounds == 0) return 0;
  Points2 best = V;
  std::vector<char> best_released = released;
  std::vector<char> active(nv, 0), seed(nf, 0);
  std::vector<double> weight(nf, 1.0);
  std::vector<int> index(nv, -1);
  int rounds = 0;
  for (int round = 1; round <= options.untangle_rounds; ++round) {
    rounds = round;
    V = best;  // each round starts from the fewest inverted triangles so far
    // Release every vertex within `round` rings of a triangle inverted now or before.
    std::vector<int> front;
    for (Eigen::Index f = 0; f < nf; ++f) {
      if (inverted(V, f)) {
        seed[f] = 1;
        weight[f] *= 8;
      }
    }
    std::vector<int> depth(nv, -1);
    for (Eigen::Index f = 0; f < nf; ++f) {
      if (!seed[f]) continue;
      for (int k = 0; k < 3; ++k) {
        if (depth[F(f, k)] < 0) depth[F(f, k)] = 1, front.push_back(F(f, k));
      }
    }
    for (int d = 1; d < round; ++d) {
      std::vector<int> next;
      for (int v : front)
        for (int u : ring[v])
          if (depth[u] < 0) depth[u] = d + 1, next.push_back(u);
      front.swap(next);
    }
    std::vector<int> act;
    for (int v = 0; v < nv; ++v) {
      if (depth[v] > 0) active[v] = 1;
      if (active[v]) {
        index[v] = static_cast<int>(act.size());
        act.push_back(v);
        if (rigid[v] > 0) released[v] = 1;
      } else {
        index[v] = -1;
      }
    }
    const int n = static_cast<int>(act.size());
    std::vector<int> tris;
    for (Eigen::Index f = 0; f < nf; ++f) {
      if (active[F(f, 0)] || active[F(f, 1)] || active[F(f, 2)]) tris.push_back(static_cast<int>(f));
    }
    // Weighted per-triangle ARAP on the released region, the rest fixed where it is.
    if (options.untangle_iterations > 0) {
      std::vector<Eigen::Triplet<double>> entries;
      Eigen::Matrix<double, Eigen::Dynamic, 2> fixed_rhs =
          Eigen::Matrix<double, Eigen::Dynamic, 2>::Zero(n, 2);
      double trace = 0;
      for (int f : tris) {
        const double c = weight[f] * rest_area[f];
        for (int k = 0; k < 3; ++k) {
          const int ik = index[F(f, k)];
          if (ik < 0) continue;
          for (int l = 0; l < 3; ++l) {
            const double value = c * gradient[f][k].dot(gradient[f][l]);
            const int il = index[F(f, l)];
            if (il >= 0) {
              entries.emplace_back(ik, il, value);
              if (il == ik) trace += value;
            } else {
              fixed_rhs.row(ik) -= value * V.row(F(f, l));
            }
          }
        }
      }
      const double reg = 1e-9 * trace / std::max(n, 1);
      for (int i = 0; i < n; ++i) {
        entries.emplace_back(i, i, reg);
        fixed_rhs.row(i) += reg * V.row(act[i]);
      }
      Eigen::SparseMatrix<double> L(n, n);
      L.setFromTriplets(entries.begin(), entries.end());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> local_solver(L);
      if (local_solver.info() != Eigen::Success)
        throw SolverError("pose deformer: untangling factorisation failed");
      Points2 round_best = V;
      int round_best_count = count_inverted(V);
      Eigen::Matrix<double, Eigen::Dynamic, 2> rhs(n, 2);
      for (int it = 0; it < options.untangle_iterations; ++it) {
        rhs = fixed_rhs;
        for (int f : tris) {
          Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
          for (int k = 0; k < 3; ++k)
            J += Vec2(V.row(F(f, k)).transpose()) * gradient[f][k].transpose();
          // A folded triangle's nearest rotation is arbitrary (up to a half turn, which swings a
          // long triangle far): it takes its dominant bone's instead.
          const double angle = J.determinant() > 0
                                   ? std::atan2(J(1, 0) - J(0, 1), J(0, 0) + J(1, 1))
                                   : bone_angle[triangle_bone[f]];
          Eigen::Matrix2d R;
          R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
          const double c = weight[f] * rest_area[f];
          for (int k = 0; k < 3; ++k) {
            const int ik = index[F(f, k)];
            if (ik >= 0) rhs.row(ik) += c * (R * gradient[f][k]).transpose();
          }
        }
        const Eigen::Matrix<double, Eigen::Dynamic, 2> x = local_solver.solve(rhs);
        if (local_solver.info() != Eigen::Success)
          throw SolverError("pose deformer: untangling solve failed");
        for (int i = 0; i < n; ++i) V.row(act[i]) = x.row(i);
        const int count = count_inverted(V);
        if (count < round_best_count) round_best_count = count, round_best = V;
      }
      // Keep ARAP's result only where it reduced the inverted triangles.
      V = round_best;
    }
    // Gauss-Seidel kernel moves of the released vertices with inverted incident triangles.
    // Each vertex stays within a box of 1.5 shortest incident edge lengths around where the sweeps
    // found it, so that it cannot walk away.
    const Points2 start = V;
    for (int sweep = 0; sweep < 30; ++sweep) {
      bool moved = false;
      for (int v : act) {
        bool bad = false;
        for (int f : incident[v]) bad = bad || inverted(V, f);
        if (bad) moved = kernel_move(V, v, start.row(v).transpose(), 1.5 * local_edge[v]) || moved;
      }
      if (!moved) break;
    }
    const int count = count_inverted(V);
    if (count < best_count) {
      best_count = count;
      best = V;
      best_released = released;
    }
    if (count == 0) break;
  }
  V = best;
  released = best_released;
  return rounds;
}

std::vector<std::pair<int, int>> PoseDeformer::Impl::overlaps(const Points2& V,
                                                              const Eigen::VectorXi& part) const {
  const TriangleGrid grid(V, F, 2.0 * mean_edge);
  std::array<std::array<double, kBodyPartCount>, kBodyPartCount> area{};
  auto triangle = [&](Eigen::Index f) {
    std::array<Vec2, 3> t = {V.row(F(f, 0)).transpose(), V.row(F(f, 1)).transpose(),
                             V.row(F(f, 2)).transpose()};
    if (orient2(t[0], t[1], t[2]) < 0) std::swap(t[1], t[2]);
    return t;
  };
  auto box = [&](Eigen::Index f) {
    Eigen::Vector4d b(kInf, kInf, -kInf, -kInf);
    for (int k = 0; k < 3; ++k) {
      b[0] = std::min(b[0], V(F(f, k), 0)), b[1] = std::min(b[1], V(F(f, k), 1));
      b[2] = std::max(b[2], V(F(f, k), 0)), b[3] = std::max(b[3], V(F(f, k), 1));
    }
    return b;
  };
  std::vector<Eigen::Vector4d> boxes(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) boxes[f] = box(f);
  for (int r = 0; r < grid.ny(); ++r) {
    for (int c = 0; c < grid.nx(); ++c) {
      const std::vector<int>& in = grid.cell(c, r);
      for (std::size_t i = 0; i < in.size(); ++i) {
        for (std::size_t k = i + 1; k < in.size(); ++k) {
          const int f = in[i], g = in[k];
          int a = part[f], b = part[g];
          if (a == b) continue;
          if (a > b) std::swap(a, b);
          if (area[a][b] > options.overlap_area) continue;
          const Eigen::Vector4d &bf = boxes[f], &bg = boxes[g];
          const double x0 = std::max(bf[0], bg[0]), y0 = std::max(bf[1], bg[1]);
          if (x0 >= std::min(bf[2], bg[2]) || y0 >= std::min(bf[3], bg[3])) continue;
          // Each pair is examined only in the cell holding the corner of its box overlap.
          if (grid.col(x0) != c || grid.row(y0) != r) continue;
          area[a][b] += intersection_area(triangle(f), triangle(g));
        }
      }
    }
  }
  std::vector<std::pair<int, int>> out;
  for (int a = 0; a < kBodyPartCount; ++a)
    for (int b = a + 1; b < kBodyPartCount; ++b)
      if (area[a][b] > options.overlap_area) out.emplace_back(a, b);
  return out;
}

PoseDeformer::PoseDeformer(Points2 rest, Triangles F, const Joints2& rest_joints,
                           PoseDeformOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.rest = std::move(rest);
  m.F = std::move(F);
  m.rest_joints = rest_joints;
  m.options = options;
  m.check();
  m.bind();
  m.factorise();
  m.prepare_untangling();
}

PoseDeformer::~PoseDeformer() = default;
PoseDeformer::PoseDeformer(PoseDeformer&&) noexcept = default;
PoseDeformer& PoseDeformer::operator=(PoseDeformer&&) noexcept = default;

const Eigen::VectorXi& PoseDeformer::triangle_parts() const { return impl_->triangle_part; }
const Eigen::VectorXi& PoseDeformer::triangle_bones() const { return impl_->triangle_bone; }
const Eigen::VectorXi& PoseDeformer::rigid_bone() const { return impl_->rigid; }

PoseDeformation PoseDeformer::deform(
    const Joints2& posed_joints, const Eigen::Matrix<double, kJointCount, 1>& joint_depth) const {
  const Impl& m = *impl_;
  if (!posed_joints.allFinite() || !joint_depth.allFinite()) {
    throw InvalidInput("posed joints or joint depths are not finite");
  }
  std::array<BoneMap, kJointCount> map;
  bool all_identity = true;
  for (int j = 1; j < kJointCount; ++j) {
    const int p = kJointParent[j];
    const Vec2 a = m.rest_joints.row(p), b = m.rest_joints.row(j);
    const Vec2 a2 = posed_joints.row(p), b2 = posed_joints.row(j);
    const Vec2 d = b - a, d2 = b2 - a2;
    // A bone seen end-on has no direction; it keeps its rest one.
    const double angle = d2.squaredNorm() > 0 ? std::atan2(cross2(d, d2), d.dot(d2)) : 0.0;
    BoneMap& bm = map[j];
    bm.c = std::cos(angle);
    bm.s = std::sin(angle);
    const Vec2 mid = 0.5 * (a + b), mid2 = 0.5 * (a2 + b2);
    bm.t = mid2 - Vec2(bm.c * mid.x() - bm.s * mid.y(), bm.s * mid.x() + bm.c * mid.y());
    bm.identity = bm.c == 1 && bm.s == 0 && bm.t.x() == 0 && bm.t.y() == 0;
    all_identity = all_identity && bm.identity;
  }

  const int nv = static_cast<int>(m.rest.rows());
  PoseDeformation out;
  out.vertices.resize(nv, 2);
  for (int v = 0; v < nv; ++v) {
    const Vec2 p = m.rest.row(v).transpose();
    if (m.rigid[v] > 0) {
      out.vertices.row(v) = map[m.rigid[v]].apply(p).transpose();
    } else {
      const double w = m.weight1[v];
      out.vertices.row(v) =
          (p + w * map[m.bone1[v]].displacement(p) + (1.0 - w) * map[m.bone2[v]].displacement(p))
              .transpose();
    }
  }

  if (!all_identity && !m.free_vertices.empty() && m.options.arap_iterations > 0) {
    const int n = static_cast<int>(m.free_vertices.size());
    std::vector<double> rc(nv), rs(nv);
    for (int v = 0; v < nv; ++v) {
      if (m.rigid[v] > 0) rc[v] = map[m.rigid[v]].c, rs[v] = map[m.rigid[v]].s;
    }
    const Points2 skinned = out.vertices;
    Eigen::Matrix<double, Eigen::Dynamic, 2> rhs(n, 2);
    for (int it = 0; it < m.options.arap_iterations; ++it) {
      // Local step: the rotation best fitting each free vertex's one-ring (2D Procrustes).
      for (int v : m.free_vertices) {
        double sd = 0, sc = 0;
        for (const Neighbour& nb : m.neighbours[v]) {
          const Vec2 e = m.rest.row(nb.vertex) - m.rest.row(v);
          const Vec2 e2 = out.vertices.row(nb.vertex) - out.vertices.row(v);
          sd += nb.weight * e.dot(e2);
          sc += nb.weight * cross2(e, e2);
        }
        const double angle = std::atan2(sc, sd);
        rc[v] = std::cos(angle), rs[v] = std::sin(angle);
      }
      // Global step: sum_j w_ij (p_i - p_j) = sum_j w_ij (R_i + R_j) / 2 (r_i - r_j).
      for (int i = 0; i < n; ++i) {
        const int v = m.free_vertices[i];
        Vec2 b = m.regulariser * Vec2(skinned.row(v).transpose());
        for (const Neighbour& nb : m.neighbours[v]) {
          const int u = nb.vertex;
          const Vec2 e = m.rest.row(v) - m.rest.row(u);
          const double c = 0.5 * (rc[v] + rc[u]), s = 0.5 * (rs[v] + rs[u]);
          b += nb.weight * Vec2(c * e.x() - s * e.y(), s * e.x() + c * e.y());
          if (m.free_index[u] < 0) b += nb.weight * Vec2(out.vertices.row(u).transpose());
        }
        rhs.row(i) = b.transpose();
      }
      const Eigen::Matrix<double, Eigen::Dynamic, 2> x = m.solver.solve(rhs);
      if (m.solver.info() != Eigen::Success) throw SolverError("pose deformer: ARAP solve failed");
      for (int i = 0; i < n; ++i) out.vertices.row(m.free_vertices[i]) = x.row(i);
    }
  }

  out.inverted_before_untangle = m.count_inverted(out.vertices);
  out.rigid = m.rigid;
  if (out.inverted_before_untangle > 0) {
    std::vector<char> released;
    std::array<double, kJointCount> bone_angle{};
    for (int j = 1; j < kJointCount; ++j) bone_angle[j] = std::atan2(map[j].s, map[j].c);
    out.untangle_rounds = m.untangle(out.vertices, bone_angle, released);
    for (int v = 0; v < nv; ++v) {
      if (released[v]) {
        out.rigid[v] = 0;
        ++out.released_vertices;
      }
    }
  }

  const Eigen::Index nf = m.F.rows();
  out.part = m.triangle_part;
  out.depth.resize(nf);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int j = m.triangle_bone[f];
    out.depth[f] = 0.5 * (joint_depth[j] + joint_depth[kJointParent[j]]);
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    if (!(orient2(out.vertices.row(a), out.vertices.row(b), out.vertices.row(c)) > 0)) {
      ++out.inverted;
      if (out.rigid[a] > 0 && out.rigid[a] == out.rigid[b] && out.rigid[a] == out.rigid[c]) {
        ++out.inverted_inside_part;
      }
    }
  }
  out.overlapping_parts = m.overlaps(out.vertices, out.part);
  return out;
}

}  // namespace morphkit
