// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj.h"

#include "core/errors.h"
#include "formats/format_number.h"

namespace morphkit {

void write_obj(std::ostream& out, const Points2& V, const Triangles& F) {
  if (!V.array().isFinite().all()) throw InvalidInput("write_obj: non-finite vertex coordinate");
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows())) {
    throw InvalidInput("write_obj: triangle vertex index out of range");
  }
  out << "# morphkit: " << V.rows() << " vertices, " << F.rows() << " triangles\n";
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    out << "v " << format_number(V(i, 0)) << ' ' << format_number(V(i, 1)) << " 0\n";
  }
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    out << "f " << F(f, 0) + 1 << ' ' << F(f, 1) + 1 << ' ' << F(f, 2) + 1 << '\n';
  }
}

}  // namespace morphkit
