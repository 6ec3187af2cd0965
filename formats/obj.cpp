// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj.h"

#include "core/errors.h"
#include "formats/format_number.h"
#include "formats/obj_material.h"

namespace morphkit {

void write_obj(std::ostream& out, const Points2& V, const Triangles& F, const ObjOptions& options) {
  if (!V.array().isFinite().all()) throw InvalidInput("write_obj: non-finite vertex coordinate");
  if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows())) {
    throw InvalidInput("write_obj: triangle vertex index out of range");
  }
  const Points2& uv = options.uv;
  const bool textured = uv.size() > 0;
  if (textured && (uv.rows() != V.rows() || !uv.array().isFinite().all())) {
    throw InvalidInput("write_obj: texture coordinates are not #V by 2 and finite");
  }
  out << "# morphkit: " << V.rows() << " vertices, " << F.rows() << " triangles\n";
  if (!options.mtllib.empty()) out << "mtllib " << options.mtllib << '\n';
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    out << "v " << format_number(V(i, 0)) << ' ' << format_number(options.frame.y(V(i, 1)))
        << " 0\n";
  }
  for (Eigen::Index i = 0; textured && i < V.rows(); ++i) {
    out << "vt " << format_number(uv(i, 0)) << ' ' << format_number(1 - uv(i, 1)) << '\n';
  }
  if (!options.mtllib.empty()) out << "usemtl " << kObjMaterial << '\n';
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    out << 'f';
    for (const int k : options.frame.corners()) {
      out << ' ' << F(f, k) + 1;
      if (textured) out << '/' << F(f, k) + 1;
    }
    out << '\n';
  }
}

}  // namespace morphkit
