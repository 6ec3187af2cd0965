// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/premultiplied_texture.h"

#include "core/errors.h"

namespace morphkit {

PremultipliedTexture premultiplied_texture(const RgbaImage& image, const std::string& what) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() != 4 * static_cast<std::size_t>(image.width) * image.height) {
    throw InvalidInput(what + " image is empty or its size does not match its pixels");
  }
  PremultipliedTexture t;
  t.width = image.width, t.height = image.height;
  t.max_u = static_cast<float>(t.width - 1), t.max_v = static_cast<float>(t.height - 1);
  t.last_x = std::max(0, t.width - 2), t.last_y = std::max(0, t.height - 2);
  t.step_x = t.width > 1 ? 4 : 0, t.step_y = t.height > 1 ? 4 * t.width : 0;
  t.texels.resize(image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
    const unsigned a = image.pixels[i + 3];
    for (int q = 0; q < 3; ++q) {
      t.texels[i + q] = static_cast<std::uint8_t>((image.pixels[i + q] * a + 127) / 255);
    }
    t.texels[i + 3] = static_cast<std::uint8_t>(a);
  }
  return t;
}

}  // namespace morphkit
