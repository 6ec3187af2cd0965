// SPDX-License-Identifier: GPL-3.0-or-later
// The only translation unit that includes CGAL (GPL-3.0-or-later).
#include "core/triangulation/cdt_cgal.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <list>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"

namespace morphkit {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<int, Kernel>;
using FaceInfoBase = CGAL::Triangulation_face_base_with_info_2<int, Kernel>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<Kernel, FaceInfoBase>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
using Cdt =
    CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

// Marks each face with its nesting depth: 0 outside, 1 inside the polygon (odd = inside). Only
// constrained edges for which `bounds` is true separate depths.
template <class Bounds>
void mark_domains(Cdt& cdt, const Bounds& bounds) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::list<Cdt::Face_handle> queue{cdt.infinite_face()};
  int level = 0;
  std::list<Cdt::Edge> border;
  while (!queue.empty()) {
    while (!queue.empty()) {
      Cdt::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info() != -1) continue;
      f->info() = level;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info() != -1) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i)) && bounds(Cdt::Edge(f, i)))
          border.emplace_back(f, i);
        else
          queue.push_back(n);
      }
    }
    ++level;
    for (const Cdt::Edge& e : border) {
      Cdt::Face_handle n = e.first->neighbor(e.second);
      if (n->info() == -1) queue.push_back(n);
    }
    border.clear();
  }
}

// Inserts the rows of V, each vertex's info its row. @throws InvalidInput for a repeated point.
std::vector<Cdt::Vertex_handle> insert_points(Cdt& cdt, const Points2& V, const char* who) {
  const int n = static_cast<int>(V.rows());
  std::vector<Cdt::Vertex_handle> handles(n);
  for (int i = 0; i < n; ++i) {
    handles[i] = cdt.insert(Kernel::Point_2(V(i, 0), V(i, 1)));
    handles[i]->info() = i;
  }
  for (int i = 0; i < n; ++i) {
    if (handles[i]->info() != i)
      throw InvalidInput(std::string(who) + ": repeated vertex " + std::to_string(i));
  }
  return handles;
}

}  // namespace

Triangles cdt_polygon(const Points2& V) {
  const int n = static_cast<int>(V.rows());
  if (n < 3) throw InvalidInput("cdt_polygon: polygon has fewer than 3 vertices");
  Cdt cdt;
  const std::vector<Cdt::Vertex_handle> handles = insert_points(cdt, V, "cdt_polygon");
  try {
    for (int i = 0; i < n; ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % n]);
  } catch (const std::exception&) {
    throw InvalidInput("cdt_polygon: polygon edges intersect");
  }
  if (static_cast<int>(cdt.number_of_vertices()) != n)
    throw InvalidInput("cdt_polygon: polygon edges pass through other vertices");
  mark_domains(cdt, [](const Cdt::Edge&) { return true; });
  std::vector<std::array<int, 3>> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() % 2 != 1) continue;
    faces.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  if (static_cast<int>(faces.size()) != n - 2)
    throw InvalidInput("cdt_polygon: polygon is not simple");
  Triangles F(faces.size(), 3);
  for (size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) F(i, k) = faces[i][k];
  return F;
}

Triangles cdt_domain(const Points2& V, const std::vector<std::vector<int>>& loops,
                     const std::vector<std::array<int, 2>>& segments) {
  Cdt cdt;
  const std::vector<Cdt::Vertex_handle> handles = insert_points(cdt, V, "cdt_domain");
  std::set<std::pair<int, int>> loop_edges;
  const auto key = [](int a, int b) { return std::pair{std::min(a, b), std::max(a, b)}; };
  try {
    for (const std::vector<int>& loop : loops) {
      for (std::size_t k = 0; k < loop.size(); ++k) {
        const int a = loop[k], b = loop[(k + 1) % loop.size()];
        cdt.insert_constraint(handles.at(a), handles.at(b));
        loop_edges.insert(key(a, b));
      }
    }
    for (const auto& [a, b] : segments) cdt.insert_constraint(handles.at(a), handles.at(b));
  } catch (const std::out_of_range&) {
    throw InvalidInput("cdt_domain: constraint index out of range");
  } catch (const std::exception&) {
    throw InvalidInput("cdt_domain: constraints intersect");
  }
  mark_domains(cdt, [&](const Cdt::Edge& e) {
    const int a = e.first->vertex(Cdt::cw(e.second))->info();
    const int b = e.first->vertex(Cdt::ccw(e.second))->info();
    return loop_edges.count(key(a, b)) > 0;
  });
  std::vector<std::array<int, 3>> faces;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() % 2 != 1) continue;
    faces.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  }
  Triangles F(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) F(static_cast<Eigen::Index>(i), k) = faces[i][k];
  return F;
}

}  // namespace morphkit
