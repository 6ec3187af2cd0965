// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/mesh_file_frame.h"

namespace morphkit {

double MeshFileFrame::y(double mesh_y) const { return flip_y ? -mesh_y : mesh_y; }

std::array<int, 3> MeshFileFrame::corners() const {
  return flip_y ? std::array<int, 3>{0, 2, 1} : std::array<int, 3>{0, 1, 2};
}

MeshFileFrame mesh_file_frame(bool pixel_mesh, bool keep_pixels) {
  return MeshFileFrame{pixel_mesh && !keep_pixels};
}

}  // namespace morphkit
