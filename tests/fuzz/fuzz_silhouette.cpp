// SPDX-License-Identifier: GPL-3.0-or-later
// Silhouette images (formats/silhouette.h): decoding (libpng, libjpeg-turbo, or morphkit's GIF,
// BMP and PNM decoders, chosen by the first bytes) and tracing. The first byte picks the threshold,
// the file type and the simplify tolerance, so every option path is reached; the rest is the file.
// A traced polygon must have at least 3 vertices inside the image.
#include <cstdlib>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/silhouette.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kNames[] = {"image.png", "image.pgm", "image.bmp", "image.gif"};
  morphkit::SilhouetteOptions options;
  options.threshold = (data[0] & 1) ? 127 : 0;
  options.simplify_tolerance = (data[0] & 2) ? 1.0 : 0.0;
  const std::string path = morphkit::fuzz::input_file(data + 1, size - 1, kNames[data[0] >> 6]);
  try {
    const morphkit::PolygonInput input = morphkit::read_silhouette(path, options);
    const morphkit::Points2& P = input.polygon;
    if (P.rows() < 3) std::abort();
    if ((P.col(0).array() < 0).any() || (P.col(0).array() > input.image_width - 1).any() ||
        (P.col(1).array() < 0).any() || (P.col(1).array() > input.image_height - 1).any()) {
      std::abort();
    }
  } catch (const morphkit::FormatError&) {
  }
  return 0;
}
