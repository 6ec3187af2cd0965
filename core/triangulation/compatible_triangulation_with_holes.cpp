// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/compatible_triangulation_with_holes.h"

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/geometry/polygon_with_holes_problem.h"
#include "core/geometry/vec2.h"

namespace morphkit {
namespace {

using std::to_string;

// Times the loop edges are halved, at most, when the cuts run out of free vertices.
constexpr int kMaxSubdivisions = 2;

// S with every loop edge split into `parts` equal pieces.
PolygonWithHoles subdivided(const PolygonWithHoles& S, int parts) {
  const auto split = [parts](const Points2& L) {
    Points2 out(L.rows() * parts, 2);
    for (Eigen::Index k = 0; k < L.rows(); ++k) {
      for (int j = 0; j < parts; ++j) {
        const double t = static_cast<double>(j) / parts;
        out.row(k * parts + j) = (1 - t) * L.row(k) + t * L.row((k + 1) % L.rows());
      }
    }
    return out;
  };
  PolygonWithHoles out{split(S.outer), {}};
  for (const Points2& h : S.holes) out.holes.push_back(split(h));
  return out;
}

void check_inputs(const PolygonWithHoles& P, const PolygonWithHoles& Q) {
  if (auto problem = polygon_with_holes_problem(P)) throw InvalidInput("source: " + *problem);
  if (auto problem = polygon_with_holes_problem(Q)) throw InvalidInput("target: " + *problem);
  if (P.holes.size() != Q.holes.size()) {
    throw InvalidInput("source has " + to_string(P.holes.size()) + " holes, target has " +
                       to_string(Q.holes.size()));
  }
  for (std::size_t l = 0; l <= P.holes.size(); ++l) {
    const Points2& A = l == 0 ? P.outer : P.holes[l - 1];
    const Points2& B = l == 0 ? Q.outer : Q.holes[l - 1];
    const std::string what = l == 0 ? "outer loop" : "hole " + to_string(l - 1);
    if (A.rows() != B.rows()) {
      throw InvalidInput(what + " has " + to_string(A.rows()) + " vertices in the source, " +
                         to_string(B.rows()) + " in the target");
    }
    if ((signed_area2(A) > 0) != (signed_area2(B) > 0)) {
      throw InvalidInput(what + " has opposite orientations in the source and the target");
    }
  }
}

// Faces of the domain cut along the cuts, as cycles of global vertex ids with the domain on the
// left. At a loop vertex the walk arriving along its loop turns into the cut that starts there
// (the cut leaves into the domain, the leftmost turn); arriving along a cut it goes on along the
// loop. The rule depends only on the combinatorics, so both shapes have the same faces.
std::vector<std::vector<int>> cut_faces(const std::vector<int>& next,
                                        const std::vector<std::vector<int>>& cut_paths) {
  const int n = static_cast<int>(next.size());
  std::vector<int> cut_at(static_cast<std::size_t>(n), -1);
  for (std::size_t c = 0; c < cut_paths.size(); ++c) {
    cut_at[cut_paths[c].front()] = static_cast<int>(c);
    cut_at[cut_paths[c].back()] = static_cast<int>(c);
  }
  std::vector<char> done(static_cast<std::size_t>(n), 0);  // loop edge v -> next[v] walked
  std::vector<std::vector<int>> faces;
  for (int start = 0; start < n; ++start) {
    if (done[start]) continue;
    std::vector<int> face;
    for (int v = start; !done[v];) {
      face.push_back(v);
      done[v] = 1;
      const int w = next[v];
      if (cut_at[w] < 0) {
        v = w;
        continue;
      }
      const std::vector<int>& path = cut_paths[static_cast<std::size_t>(cut_at[w])];
      if (path.front() == w) {
        face.insert(face.end(), path.begin(), path.end() - 1);
      } else {
        face.insert(face.end(), path.rbegin(), path.rend() - 1);
      }
      v = path.front() == w ? path.back() : path.front();
    }
    faces.push_back(std::move(face));
  }
  return faces;
}

}  // namespace

CompatibleMesh compatible_triangulation_with_holes(const PolygonWithHoles& P,
                                                   const PolygonWithHoles& Q,
                                                   const CompatibleTriangulationOptions& options,
                                                   CompatibleTriangulationStats* stats,
                                                   CompatibleCutStats* cut_stats) {
  check_inputs(P, Q);
  if (P.holes.empty()) {
    if (cut_stats) *cut_stats = {};
    return compatible_triangulation(P.outer, Q.outer, options, stats);
  }
  // Small loops can run out of free vertices for the cuts: then every loop edge is split.
  std::vector<CompatibleCut> cuts;
  int parts = 1;
  PolygonWithHoles Ps, Qs;
  for (int level = 0;; ++level, parts *= 2) {
    try {
      Ps = subdivided(P, parts);
      Qs = subdivided(Q, parts);
      cuts = compatible_cuts(Ps, Qs, cut_stats);
      break;
    } catch (const SolverError&) {
      if (level == kMaxSubdivisions) throw;
    }
  }

  // Global vertices: the input loops, then the points splitting loop edges, then the cuts'
  // Steiner points. sub_id maps compatible_cuts()'s numbering of the split loops to them.
  std::vector<Vec2> S, T;
  for (std::size_t l = 0; l <= P.holes.size(); ++l) {
    const Points2& A = l == 0 ? P.outer : P.holes[l - 1];
    const Points2& B = l == 0 ? Q.outer : Q.holes[l - 1];
    for (Eigen::Index k = 0; k < A.rows(); ++k) {
      S.emplace_back(A(k, 0), A(k, 1));
      T.emplace_back(B(k, 0), B(k, 1));
    }
  }
  CompatibleMesh mesh;
  mesh.num_input_vertices = static_cast<int>(S.size());
  std::vector<int> sub_id, next;
  int input = 0;
  for (std::size_t l = 0; l <= P.holes.size(); ++l) {
    const Points2& A = l == 0 ? P.outer : P.holes[l - 1];
    const Points2& As = l == 0 ? Ps.outer : Ps.holes[l - 1];
    const Points2& Bs = l == 0 ? Qs.outer : Qs.holes[l - 1];
    const int n = static_cast<int>(A.rows());
    std::vector<int> loop;
    for (int k = 0; k < n; ++k) {
      loop.push_back(input + k);
      for (int j = 1; j < parts; ++j) {
        loop.push_back(static_cast<int>(S.size()));
        S.emplace_back(As(k * parts + j, 0), As(k * parts + j, 1));
        T.emplace_back(Bs(k * parts + j, 0), Bs(k * parts + j, 1));
      }
    }
    input += n;
    sub_id.insert(sub_id.end(), loop.begin(), loop.end());
    const bool forward = (signed_area2(A) > 0) == (l == 0);  // domain on the left
    next.resize(S.size(), -1);
    const std::size_t m = loop.size();
    for (std::size_t k = 0; k < m; ++k) {
      next[loop[k]] = forward ? loop[(k + 1) % m] : loop[(k + m - 1) % m];
    }
    (l == 0 ? mesh.boundary : mesh.holes.emplace_back()) = loop;
  }
  std::vector<std::vector<int>> cut_paths;
  for (const CompatibleCut& cut : cuts) {
    std::vector<int> path{sub_id[cut.a]};
    for (Eigen::Index k = 0; k < cut.source_path.rows(); ++k) {
      path.push_back(static_cast<int>(S.size()));
      S.emplace_back(cut.source_path(k, 0), cut.source_path(k, 1));
      T.emplace_back(cut.target_path(k, 0), cut.target_path(k, 1));
    }
    path.push_back(sub_id[cut.b]);
    cut_paths.push_back(std::move(path));
  }
  const std::vector<std::vector<int>> faces = cut_faces(next, cut_paths);

  double total = 0.0;
  for (const auto& f : faces) total += static_cast<double>(f.size() - 2);
  double base = 0.0;
  CompatibleTriangulationStats sum;
  std::vector<std::array<int, 3>> triangles;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const std::vector<int>& face = faces[i];
    const int m = static_cast<int>(face.size());
    Points2 Pf(m, 2), Qf(m, 2);
    for (int k = 0; k < m; ++k) {
      Pf.row(k) = S[static_cast<std::size_t>(face[k])].transpose();
      Qf.row(k) = T[static_cast<std::size_t>(face[k])].transpose();
    }
    const double share = static_cast<double>(m - 2) / total;
    const bool last = i + 1 == faces.size();
    CompatibleTriangulationOptions piece = options;
    piece.progress = nullptr;
    if (options.progress) {
      piece.progress = [&options, base, share, last](double x) {
        options.progress(last && x == 1.0 ? 1.0 : std::min(1.0, base + share * x));
      };
    }
    CompatibleTriangulationStats s;
    const CompatibleMesh part = compatible_triangulation(Pf, Qf, piece, &s);
    sum += s;
    base += share;
    std::vector<int> id(face);
    for (Eigen::Index v = m; v < part.source.rows(); ++v) {
      id.push_back(static_cast<int>(S.size()));
      S.emplace_back(part.source(v, 0), part.source(v, 1));
      T.emplace_back(part.target(v, 0), part.target(v, 1));
    }
    for (Eigen::Index f = 0; f < part.triangles.rows(); ++f) {
      triangles.push_back(
          {id[part.triangles(f, 0)], id[part.triangles(f, 1)], id[part.triangles(f, 2)]});
    }
  }
  mesh.source.resize(static_cast<Eigen::Index>(S.size()), 2);
  mesh.target.resize(static_cast<Eigen::Index>(S.size()), 2);
  for (std::size_t v = 0; v < S.size(); ++v) {
    mesh.source.row(static_cast<Eigen::Index>(v)) = S[v].transpose();
    mesh.target.row(static_cast<Eigen::Index>(v)) = T[v].transpose();
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    for (int k = 0; k < 3; ++k) mesh.triangles(static_cast<Eigen::Index>(f), k) = triangles[f][k];
  }
  if (stats) *stats = sum;
  return mesh;
}

}  // namespace morphkit
