// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/interpolation/rotation_assignment.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/geometry/pi.h"

namespace morphkit {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

struct Adjacency {
  std::vector<std::vector<int>> neighbours;
  std::vector<bool> on_boundary;
};

Adjacency adjacency(const Triangles& F) {
  std::map<std::pair<int, int>, std::vector<int>> edges;
  for (int f = 0; f < F.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      edges[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  }
  Adjacency adj{std::vector<std::vector<int>>(F.rows()), std::vector<bool>(F.rows(), false)};
  for (const auto& [edge, faces] : edges) {
    if (faces.size() == 1) adj.on_boundary[faces[0]] = true;
    for (int f : faces) {
      for (int g : faces) {
        if (f != g) adj.neighbours[f].push_back(g);
      }
    }
  }
  for (auto& n : adj.neighbours) std::sort(n.begin(), n.end());
  return adj;
}

// beta + 2 pi k nearest to ref.
double wrap_near(double beta, double ref) {
  return beta + kTwoPi * std::round((ref - beta) / kTwoPi);
}

// Smallest |beta| among the candidates accepted by `ok`, lowest index on ties; -1 if none.
template <class Ok>
int steadiest(const Eigen::VectorXd& beta, Ok ok) {
  int best = -1;
  for (int f = 0; f < beta.size(); ++f) {
    if (ok(f) && (best < 0 || std::abs(beta[f]) < std::abs(beta[best]))) best = f;
  }
  return best;
}

}  // namespace

RotationAssignment assign_rotations(const Triangles& F, const Eigen::VectorXd& beta,
                                    const Eigen::VectorXd& min_angle,
                                    const RotationAssignmentOptions& options) {
  const int n = static_cast<int>(F.rows());
  if (n == 0) throw InvalidInput("assign_rotations: no triangles");
  if (beta.size() != n || min_angle.size() != n) {
    throw InvalidInput("assign_rotations: " + std::to_string(n) + " triangles but " +
                       std::to_string(beta.size()) + " angles and " +
                       std::to_string(min_angle.size()) + " minimum angles");
  }
  if (options.start_triangle < -1 || options.start_triangle >= n) {
    throw InvalidInput("start triangle " + std::to_string(options.start_triangle) +
                       " out of range [0, " + std::to_string(n - 1) + "]");
  }
  RotationAssignment out;
  out.angles = beta;
  const Adjacency adj = adjacency(F);
  if (options.method != RotationMethod::naive) {
    const bool bfs = options.method == RotationMethod::bfs;
    std::vector<bool> thin(n, false);
    if (bfs) {
      for (int f = 0; f < n; ++f) thin[f] = min_angle[f] < options.thin_angle_deg;
    }
    std::vector<bool> visited(n, false);
    int start = options.start_triangle;
    if (start < 0) start = steadiest(beta, [&](int f) { return adj.on_boundary[f] && !thin[f]; });
    if (start < 0) start = steadiest(beta, [&](int f) { return adj.on_boundary[f]; });
    out.start_triangle = start;
    if (options.turn_deg) out.angles[start] = wrap_near(beta[start], *options.turn_deg * kPi / 180);

    // Breadth first (deque as queue) or depth first (deque as stack); each triangle is wrapped
    // once, against the triangle that discovered it.
    std::deque<int> pending;
    const auto seed = [&](int f) {
      visited[f] = true;
      pending.push_back(f);
    };
    seed(start);
    for (;;) {
      while (!pending.empty()) {
        int f;
        if (bfs) {
          f = pending.front();
          pending.pop_front();
        } else {
          f = pending.back();
          pending.pop_back();
        }
        for (int g : adj.neighbours[f]) {
          if (visited[g]) continue;
          visited[g] = true;
          if (std::abs(beta[g] - out.angles[f]) > kPi)
            out.angles[g] = wrap_near(beta[g], out.angles[f]);
          if (!thin[g]) pending.push_back(g);
        }
      }
      // Left over: a region behind thin triangles, entered through the steadiest unvisited
      // triangle next to a visited one (a triangle that is not thin if there is one, else a thin
      // one as a last resort), wrapped against that neighbour; or else a separate part.
      const auto touches_visited = [&](int f) {
        if (visited[f]) return false;
        for (int g : adj.neighbours[f]) {
          if (visited[g]) return true;
        }
        return false;
      };
      int next = steadiest(beta, [&](int f) { return !thin[f] && touches_visited(f); });
      if (next < 0) next = steadiest(beta, touches_visited);
      if (next >= 0) {
        for (int g : adj.neighbours[next]) {
          if (visited[g]) {
            if (std::abs(beta[next] - out.angles[g]) > kPi) {
              out.angles[next] = wrap_near(beta[next], out.angles[g]);
            }
            break;
          }
        }
        seed(next);
        continue;
      }
      next = steadiest(beta, [&](int f) { return !visited[f]; });
      if (next < 0) break;
      seed(next);
    }
  }
  for (int f = 0; f < n; ++f) {
    out.total_rotation += std::abs(out.angles[f]);
    if (out.angles[f] != beta[f]) ++out.changed;
    for (int g : adj.neighbours[f]) {
      out.largest_jump = std::max(out.largest_jump, std::abs(out.angles[f] - out.angles[g]));
    }
  }
  return out;
}

}  // namespace morphkit
