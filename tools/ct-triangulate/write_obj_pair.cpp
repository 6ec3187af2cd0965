// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-triangulate/write_obj_pair.h"

#include <filesystem>

#include "formats/obj.h"
#include "formats/obj_material.h"
#include "formats/texture_coordinates.h"
#include "formats/write_file_atomically.h"
#include "tools/common/load_texture.h"

namespace morphkit::tools::ct_triangulate {

void write_obj_pair(const Args& a, const CompatibleMesh& mesh, bool pixel_mesh) {
  const Texture textures[2] = {load_texture(a.source_image, a.image_frame, mesh.source),
                               load_texture(a.target_image, a.image_frame, mesh.target)};
  const std::string images[2] = {a.source_image, a.target_image};
  const char* sides[2] = {"source", "target"};
  const std::string prefix = a.obj_prefix + (a.obj_prefix.back() == '/' ? "" : "_");
  for (int side = 0; side < 2; ++side) {
    const Points2& V = side == 0 ? mesh.source : mesh.target;
    const Texture& t = textures[side];
    ObjOptions obj;
    obj.frame = mesh_file_frame(pixel_mesh, a.pixel_frame);
    if (t.image) {
      obj.uv = texture_coordinates(V, t.frame_width, t.frame_height);
      obj.mtllib = std::filesystem::path(prefix + sides[side] + ".mtl").filename().string();
      write_obj_material(prefix + sides[side] + ".mtl", images[side]);
    }
    write_file_atomically(prefix + sides[side] + ".obj",
                          [&](std::ostream& o) { write_obj(o, V, mesh.triangles, obj); });
  }
}

}  // namespace morphkit::tools::ct_triangulate
