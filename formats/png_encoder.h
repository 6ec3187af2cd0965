// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// PNG encoding with libpng, byte for byte what OpenCV's cv::imencode(".png") wrote before
/// morphkit dropped OpenCV's imgcodecs (the same libpng and zlib, the same settings).
#include <cstddef>
#include <cstdint>
#include <string>

namespace morphkit {

/// Pixel rows to encode: `height` rows of `width` pixels of `channels` bytes (1 grey, 3 RGB,
/// 4 RGBA; with `bgr` the colour bytes are stored B, G, R as in an OpenCV matrix), each row
/// `stride` bytes after the previous one.
struct PngPixels {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int channels = 4;
  std::size_t stride = 0;
  bool bgr = false;
};

/// The PNG bytes of `pixels` (8 bits per channel, not interlaced, no ancillary chunk).
/// @param compression  zlib level 0..9 with the run-length strategy and libpng's adaptive row
///   filters (what cv::imencode did with IMWRITE_PNG_COMPRESSION and IMWRITE_PNG_STRATEGY_RLE),
///   or -1: level 1, the run-length strategy and the Sub filter on every row (cv::imencode without
///   parameters). Deterministic: the same pixels give the same bytes.
/// @throws InvalidInput for an empty image, channels not 1, 3 or 4, a stride shorter than a row
///   or a level outside -1..9.
std::string encode_png_pixels(const PngPixels& pixels, int compression);

}  // namespace morphkit
