// SPDX-License-Identifier: GPL-3.0-or-later
// compatible_triangulation() on polygon pairs decoded from the fuzz bytes. It must return a mesh
// that passes check_compatible_mesh() and keeps both inputs as rows 0..N-1, or throw InvalidInput
// (not simple, orientations differ); anything else, a SolverError included, aborts.
//
// Bytes: [mode] [n] then per polygon its data. n = 3 + byte % 62. Mode bits 0 and 1 choose per
// polygon (P, Q) between raw coordinates (2 signed bytes per vertex, mostly not simple, which
// exercises the refusals) and a star-shaped polygon (angle step and radius byte per vertex, always
// simple, which exercises the triangulation); bit 2 reverses both (clockwise input); bit 3 scales
// Q by 1e6 and bit 4 by 1e-6 (badly scaled pairs). Missing bytes read as 0.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/errors.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/compatible_triangulation.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Bytes {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  int next() { return at < size ? data[at++] : 0; }
};

morphkit::Points2 decode_polygon(Bytes& b, int n, bool star) {
  morphkit::Points2 P(n, 2);
  if (!star) {
    for (int i = 0; i < n; ++i) {
      P(i, 0) = static_cast<std::int8_t>(b.next());
      P(i, 1) = static_cast<std::int8_t>(b.next());
    }
    return P;
  }
  std::vector<double> step(n), radius(n);
  double total = 0;
  for (int i = 0; i < n; ++i) {
    step[i] = 1 + b.next();
    radius[i] = 1 + b.next();
    total += step[i];
  }
  double angle = 0;
  for (int i = 0; i < n; ++i) {
    P(i, 0) = radius[i] * std::cos(angle);
    P(i, 1) = radius[i] * std::sin(angle);
    angle += 2 * kPi * step[i] / total;
  }
  return P;
}

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_triangulation: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes b{data, size};
  const int mode = b.next();
  const int n = 3 + b.next() % 62;
  morphkit::Points2 P = decode_polygon(b, n, mode & 1);
  morphkit::Points2 Q = decode_polygon(b, n, mode & 2);
  if (mode & 4) {
    P = P.colwise().reverse().eval();
    Q = Q.colwise().reverse().eval();
  }
  if (mode & 8) Q *= 1e6;
  if (mode & 16) Q *= 1e-6;
  morphkit::CompatibleTriangulationOptions options;
  options.max_steiner = 20000;
  morphkit::CompatibleMesh mesh;
  try {
    mesh = morphkit::compatible_triangulation(P, Q, options);
  } catch (const morphkit::InvalidInput&) {
    return 0;
  } catch (const morphkit::SolverError& e) {
    finding("SolverError", e.what());
  }
  const morphkit::MeshValidity validity = morphkit::check_compatible_mesh(mesh);
  if (!validity.ok) finding("invalid mesh", validity.problem);
  if (mesh.num_input_vertices != n || mesh.source.topRows(n) != P || mesh.target.topRows(n) != Q) {
    finding("inputs not kept", "rows 0..N-1 differ from the input polygons");
  }
  return 0;
}
