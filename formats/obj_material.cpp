// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj_material.h"

#include <filesystem>

#include "core/errors.h"
#include "formats/write_file_atomically.h"

namespace morphkit {

void write_obj_material(const std::string& path, const std::string& texture) {
  namespace fs = std::filesystem;
  if (texture.empty() || texture.find_first_of("\r\n") != std::string::npos) {
    throw InvalidInput("write_obj_material: the texture path is empty or holds a line break");
  }
  const fs::path folder = fs::absolute(fs::path(path)).parent_path().lexically_normal();
  const fs::path relative = fs::absolute(texture).lexically_normal().lexically_relative(folder);
  write_file_atomically(path, [&](std::ostream& out) {
    out << "# morphkit\nnewmtl " << kObjMaterial
        << "\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nd 1\nillum 0\nmap_Kd "
        << (relative.empty() ? texture : relative.generic_string()) << '\n';
  });
}

}  // namespace morphkit
