// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj_sequence.h"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "formats/format_error.h"
#include "formats/obj.h"
#include "formats/write_file_atomically.h"

namespace morphkit {

void write_obj_sequence(const std::string& dir, const MorphFrames& morph) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error || !std::filesystem::is_directory(dir)) {
    throw OutputError(dir, "cannot create the folder" + (error ? ": " + error.message() : ""));
  }
  for (std::size_t i = 0; i < morph.frames.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04zu.obj", i);
    write_file_atomically((std::filesystem::path(dir) / name).string(), [&](std::ostream& out) {
      write_obj(out, morph.frames[i].vertices, morph.triangles);
    });
  }
}

}  // namespace morphkit
