// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/png_image.h"

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/image_decoder.h"
#include "formats/input_name.h"
#include "formats/png_encoder.h"
#include "formats/read_text_file.h"
#include "formats/write_file_atomically.h"

namespace morphkit {

RgbaImage read_rgba_image(const std::string& path) {
  const std::string name = input_name(path);
  const DecodedImage decoded = decode_image(read_text_file(path), name, ImageMode::kNative);
  RgbaImage image;
  image.width = decoded.width, image.height = decoded.height;
  const std::size_t count = static_cast<std::size_t>(decoded.width) * decoded.height;
  image.pixels.resize(4 * count);
  const std::uint8_t* in = decoded.pixels.data();
  std::uint8_t* out = image.pixels.data();
  for (std::size_t i = 0; i < count; ++i, out += 4) {
    switch (decoded.channels) {
      case 1:
        out[0] = out[1] = out[2] = *in++, out[3] = 255;
        break;
      case 3:
        out[0] = in[0], out[1] = in[1], out[2] = in[2], out[3] = 255;
        in += 3;
        break;
      default:
        out[0] = in[0], out[1] = in[1], out[2] = in[2], out[3] = in[3];
        in += 4;
    }
  }
  return image;
}

std::string encode_png(const RgbaImage& image, int compression) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() != 4 * static_cast<std::size_t>(image.width) * image.height) {
    throw InvalidInput("encode_png: empty image or pixel count not 4 * width * height");
  }
  if (compression < 0 || compression > 9) throw InvalidInput("encode_png: level must be 0..9");
  PngPixels pixels;
  pixels.data = image.pixels.data();
  pixels.width = image.width, pixels.height = image.height, pixels.channels = 4;
  pixels.stride = 4 * static_cast<std::size_t>(image.width);
  return encode_png_pixels(pixels, compression);
}

void write_png(const std::string& path, const RgbaImage& image, int compression) {
  write_bytes_atomically(path, encode_png(image, compression));
}

}  // namespace morphkit
