// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj_sequence.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "formats/format_error.h"
#include "formats/obj_material.h"
#include "formats/write_file_atomically.h"

namespace morphkit {

void write_obj_sequence(const std::string& dir, const MorphFrames& morph, const ObjOptions& options,
                        const std::string& texture) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw OutputError(dir, "cannot create the folder" + (error ? ": " + error.message() : ""));
  }
  ObjOptions obj = options;
  if (!texture.empty()) {
    obj.mtllib = "morph.mtl";
    write_obj_material((fs::path(dir) / obj.mtllib).string(), texture);
  }
  for (std::size_t i = 0; i < morph.frames.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.obj", i);
    write_file_atomically((fs::path(dir) / name).string(), [&](std::ostream& out) {
      write_obj(out, morph.frames[i].vertices, morph.triangles, obj);
    });
  }
}

}  // namespace morphkit
