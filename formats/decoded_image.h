// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// What the image decoders (png_decoder.h, jpeg_decoder.h, pnm_decoder.h, bmp_decoder.h) return:
/// 8-bit pixels with 1 (grey), 3 (RGB) or 4 (RGBA) channels.
#include <cstdint>
#include <vector>

namespace morphkit {

/// How a decoder converts what the file holds.
enum class ImageMode {
  /// Grey levels (1 channel), as OpenCV's IMREAD_GRAYSCALE gave them: colour becomes luma
  /// (0.299 R + 0.587 G + 0.114 B), alpha is dropped, 16-bit samples keep their high byte.
  kGrey,
  /// The file's own channels (1 grey, 3 RGB, 4 RGBA), as OpenCV's IMREAD_UNCHANGED gave them:
  /// grey with alpha becomes RGBA, a palette becomes RGB (RGBA with transparency), 16-bit samples
  /// are scaled to 8 bits and rounded (v / 257).
  kNative,
};

/// width by height pixels of `channels` bytes, row-major from the top-left pixel: pixel (x, y)
/// starts at pixels[channels * (y * width + x)], colour bytes in the order R, G, B (A).
struct DecodedImage {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<std::uint8_t> pixels;  ///< channels * width * height bytes
};

/// Images are refused beyond this many pixels before their pixels are allocated (OpenCV's own cap
/// was the same); silhouettes have a lower limit (silhouette.h).
constexpr long long kMaxDecodedPixels = 1LL << 30;

/// Luma of an 8-bit colour in OpenCV's 14-bit fixed point (cv::COLOR_RGB2GRAY: 0.299 R + 0.587 G
/// + 0.114 B, rounded), what its BMP and PNM readers used for IMREAD_GRAYSCALE.
constexpr std::uint8_t rgb_to_grey(int r, int g, int b) {
  return static_cast<std::uint8_t>((r * 4899 + g * 9617 + b * 1868 + (1 << 13)) >> 14);
}

}  // namespace morphkit
