// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/arap-interp/write_mesh_files.h"

#include "formats/gltf_morph.h"
#include "formats/obj_sequence.h"
#include "formats/texture_coordinates.h"
#include "tools/common/load_texture.h"

namespace morphkit::tools::arap_interp {

void write_mesh_files(const Args& a, const MorphFrames& morph, const MeshProvenance& provenance) {
  const bool pixel_mesh = !provenance.source_image.empty();
  const Texture source = load_texture(a.source_image, a.image_frame, morph.source);
  const Texture target = load_texture(a.target_image, a.image_frame, morph.target);
  if (!a.gltf.empty()) {
    GltfMorphOptions gltf;
    gltf.frame = mesh_file_frame(pixel_mesh);
    gltf.source = {source.image.get(), source.frame_width, source.frame_height};
    gltf.target = {target.image.get(), target.frame_width, target.frame_height};
    if (!source.image) {
      gltf.source.frame_width = provenance.source_image_width;
      gltf.source.frame_height = provenance.source_image_height;
    }
    write_gltf_morph(a.gltf, morph, gltf);
  }
  if (!a.obj_dir.empty()) {
    ObjOptions obj;
    obj.frame = mesh_file_frame(pixel_mesh, a.pixel_frame);
    // One texture per OBJ: the source image, or the target image when it is the only one.
    const bool use_target = !source.image && target.image;
    const Texture& t = use_target ? target : source;
    if (t.image) {
      obj.uv = texture_coordinates(use_target ? morph.target : morph.source, t.frame_width,
                                   t.frame_height);
    }
    write_obj_sequence(a.obj_dir, morph, obj,
                       !t.image     ? ""
                       : use_target ? a.target_image
                                    : a.source_image);
  }
}

}  // namespace morphkit::tools::arap_interp
