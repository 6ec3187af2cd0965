// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/refuse_holes.h"

#include "formats/format_error.h"

namespace morphkit::tools {

void refuse_holes(const CompatibleMesh& mesh, const std::string& file, const std::string& tool) {
  if (mesh.holes.empty()) return;
  throw FormatError(file, "the mesh has " + std::to_string(mesh.holes.size()) +
                              (mesh.holes.size() == 1 ? " hole" : " holes") +
                              ": holes are not supported by " + tool + " yet");
}

}  // namespace morphkit::tools
