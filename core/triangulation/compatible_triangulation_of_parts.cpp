// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/triangulation/compatible_triangulation_of_parts.h"

#include <algorithm>
#include <string>

#include "core/errors.h"
#include "core/geometry/parts_problem.h"

namespace morphkit {
namespace {

Eigen::Index input_rows(const PolygonWithHoles& S) {
  Eigen::Index n = S.outer.rows();
  for (const Points2& h : S.holes) n += h.rows();
  return n;
}

}  // namespace

CompatibleMesh compatible_triangulation_of_parts(const std::vector<PolygonWithHoles>& P,
                                                 const std::vector<PolygonWithHoles>& Q,
                                                 const CompatibleTriangulationOptions& options,
                                                 CompatibleTriangulationStats* stats,
                                                 CompatibleCutStats* cut_stats) {
  if (P.size() != Q.size() || P.empty()) {
    throw InvalidInput("source has " + std::to_string(P.size()) + " parts, target has " +
                       std::to_string(Q.size()));
  }
  if (P.size() == 1)
    return compatible_triangulation_with_holes(P[0], Q[0], options, stats, cut_stats);
  if (auto problem = parts_problem(P)) throw InvalidInput("source: " + *problem);
  if (auto problem = parts_problem(Q)) throw InvalidInput("target: " + *problem);

  Eigen::Index total_input = 0, total = 0;
  for (const PolygonWithHoles& part : P) total_input += input_rows(part);
  std::vector<CompatibleMesh> meshes;
  CompatibleTriangulationStats sum;
  CompatibleCutStats cuts;
  double done = 0.0;
  for (std::size_t k = 0; k < P.size(); ++k) {
    const double share = static_cast<double>(input_rows(P[k])) / static_cast<double>(total_input);
    CompatibleTriangulationOptions piece = options;
    piece.progress = nullptr;
    if (options.progress) {
      piece.progress = [&options, done, share](double x) {
        options.progress(std::min(1.0, done + share * x));
      };
    }
    CompatibleTriangulationStats s;
    CompatibleCutStats c;
    try {
      meshes.push_back(compatible_triangulation_with_holes(P[k], Q[k], piece, &s, &c));
    } catch (const InvalidInput& e) {
      throw InvalidInput("part " + std::to_string(k) + ": " + e.what());
    }
    sum += s;
    cuts.straight_cuts += c.straight_cuts;
    cuts.link_cuts += c.link_cuts;
    cuts.cut_steiner += c.cut_steiner;
    done += share;
    total += meshes.back().source.rows();
  }

  CompatibleMesh out;
  out.source.resize(total, 2);
  out.target.resize(total, 2);
  Eigen::Index faces = 0;
  for (const CompatibleMesh& m : meshes) faces += m.triangles.rows();
  out.triangles.resize(faces, 3);
  // Part k's input rows go to [input, input + N_k), its Steiner points to [steiner, ...).
  int input = 0, steiner = static_cast<int>(total_input);
  Eigen::Index f0 = 0;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const CompatibleMesh& m = meshes[k];
    const int n = m.num_input_vertices;
    std::vector<int> id(static_cast<std::size_t>(m.source.rows()));
    for (int v = 0; v < static_cast<int>(id.size()); ++v)
      id[v] = v < n ? input + v : steiner + v - n;
    for (int v = 0; v < static_cast<int>(id.size()); ++v) {
      out.source.row(id[v]) = m.source.row(v);
      out.target.row(id[v]) = m.target.row(v);
    }
    for (Eigen::Index f = 0; f < m.triangles.rows(); ++f) {
      for (int j = 0; j < 3; ++j) out.triangles(f0 + f, j) = id[m.triangles(f, j)];
    }
    f0 += m.triangles.rows();
    const auto renumber = [&id](const std::vector<int>& loop) {
      std::vector<int> r;
      for (const int v : loop) r.push_back(id[v]);
      return r;
    };
    (k == 0 ? out.boundary : out.holes.emplace_back()) = renumber(m.boundary);
    for (const std::vector<int>& hole : m.holes) out.holes.push_back(renumber(hole));
    input += n;
    steiner += static_cast<int>(m.source.rows()) - n;
  }
  out.num_input_vertices = input;
  if (options.progress) options.progress(1.0);
  if (stats) *stats = sum;
  if (cut_stats) *cut_stats = cuts;
  return out;
}

}  // namespace morphkit
