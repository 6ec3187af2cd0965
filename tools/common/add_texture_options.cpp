// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/add_texture_options.h"

#include "tools/common/input_file.h"
#include "tools/common/parse_size.h"

namespace morphkit::tools {

void add_texture_options(CLI::App& app, std::string& source_image, std::string& target_image,
                         std::string& image_frame) {
  app.add_option("--source-image", source_image, "Texture of the source mesh (its pixel frame)")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("--target-image", target_image, "Texture of the target mesh (its pixel frame)")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("--image-frame", image_frame,
                 "Size of the mesh's pixel frame (the silhouettes'); textures of another size are "
                 "scaled onto it")
      ->type_name("WxH")
      ->check(CLI::Validator([](std::string& s) { return parse_size(s), std::string(); }, ""));
}

}  // namespace morphkit::tools
