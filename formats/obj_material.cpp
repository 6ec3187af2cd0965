// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj_material.h"

#include "core/errors.h"

namespace morphkit {

void write_obj_material(std::ostream& out, const std::string& texture) {
  if (texture.empty() || texture.find_first_of("\r\n") != std::string::npos) {
    throw InvalidInput("write_obj_material: the texture path is empty or holds a line break");
  }
  out << "# morphkit\nnewmtl " << kObjMaterial << "\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 0\n"
      << "map_Kd " << texture << '\n';
}

}  // namespace morphkit
