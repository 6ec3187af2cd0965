// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/bmp_decoder.h"

#include <array>
#include <cstdlib>

#include "formats/format_error.h"

namespace morphkit {
namespace {

std::uint32_t le(const std::string& b, std::size_t at, int n) {
  std::uint32_t v = 0;
  for (int i = n - 1; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(b[at + i]);
  return v;
}

// The shift of an 8-bit-wide mask (0xFF << shift), or -1.
int mask_shift(std::uint32_t mask) {
  for (int s = 0; s <= 24; s += 8) {
    if (mask == 0xFFu << s) return s;
  }
  return -1;
}

}  // namespace

DecodedImage decode_bmp(const std::string& b, const std::string& name, ImageMode mode) {
  const auto fail = [&](const std::string& what) -> void {
    throw FormatError(name, "cannot decode image (BMP: " + what + ")");
  };
  if (b.size() < 26 || b.compare(0, 2, "BM") != 0) fail("file too short");
  const std::uint32_t offset = le(b, 10, 4), header = le(b, 14, 4);
  const bool core = header == 12;  // OS/2 BITMAPCOREHEADER: 16-bit sizes, 3-byte colour table
  if (!core && header < 40) fail("unknown header size " + std::to_string(header));
  if (b.size() < 14 + static_cast<std::size_t>(core ? 12 : 40)) fail("file too short");
  // Signed 32-bit in a BITMAPINFOHEADER; each branch made long long, or the ternary's common
  // type (uint32_t) would turn a top-down bitmap's negative height into 4 billion rows.
  const long long width = core ? static_cast<long long>(le(b, 18, 2))
                               : static_cast<long long>(static_cast<std::int32_t>(le(b, 18, 4)));
  const long long signed_height =
      core ? static_cast<long long>(le(b, 20, 2))
           : static_cast<long long>(static_cast<std::int32_t>(le(b, 22, 4)));
  const unsigned bpp = le(b, core ? 24 : 28, 2);
  const std::uint32_t compression = core ? 0 : le(b, 30, 4);
  const long long height = std::llabs(signed_height);
  const bool top_down = signed_height < 0;
  if (width <= 0 || height == 0) fail("zero or negative width or height");
  if (width * height > kMaxDecodedPixels) {
    throw FormatError(name, "image of " + std::to_string(width) + " by " + std::to_string(height) +
                                " pixels is too large to decode");
  }
  if (bpp != 1 && bpp != 4 && bpp != 8 && bpp != 16 && bpp != 24 && bpp != 32) {
    fail(std::to_string(bpp) + " bits a pixel");
  }
  // BI_BITFIELDS masks: in the header (size >= 52) or right after a 40-byte one.
  int shift[4] = {16, 8, 0, -1};  // R, G, B, A in a little-endian 32-bit pixel
  if (compression == 3 && bpp == 32) {
    if (b.size() < 14 + 40 + 12) fail("file too short");
    for (int c = 0; c < 3; ++c) shift[c] = mask_shift(le(b, 54 + 4 * c, 4));
    shift[3] = header >= 56 && b.size() >= 70 ? mask_shift(le(b, 66, 4)) : -1;
    if (shift[0] < 0 || shift[1] < 0 || shift[2] < 0) fail("colour masks other than 8 bits");
  } else if (compression != 0) {
    fail("compression " + std::to_string(compression) + " (only uncompressed bitmaps are read)");
  }
  std::array<std::array<std::uint8_t, 3>, 256> palette{};  // R, G, B
  if (bpp <= 8) {
    const std::size_t entry = core ? 3 : 4, start = 14 + header;
    std::size_t colours = core ? 0 : le(b, 46, 4);
    if (colours == 0 || colours > (1u << bpp)) colours = 1u << bpp;
    if (b.size() < start + colours * entry) fail("truncated colour table");
    for (std::size_t i = 0; i < colours; ++i) {
      const std::size_t at = start + i * entry;
      palette[i] = {static_cast<std::uint8_t>(b[at + 2]), static_cast<std::uint8_t>(b[at + 1]),
                    static_cast<std::uint8_t>(b[at])};
    }
  }
  const std::size_t stride = (static_cast<std::size_t>(width) * bpp + 31) / 32 * 4;
  if (offset > b.size() || (b.size() - offset) / stride < static_cast<std::size_t>(height)) {
    fail("truncated pixel data");
  }
  DecodedImage image;
  image.width = static_cast<int>(width), image.height = static_cast<int>(height);
  const int channels = shift[3] >= 0 ? 4 : 3;
  image.channels = mode == ImageMode::kGrey ? 1 : channels;
  image.pixels.resize(static_cast<std::size_t>(width) * height * image.channels);
  std::uint8_t* out = image.pixels.data();
  for (long long y = 0; y < height; ++y) {
    const std::size_t row =
        offset + stride * static_cast<std::size_t>(top_down ? y : height - 1 - y);
    const auto* p = reinterpret_cast<const unsigned char*>(b.data() + row);
    for (long long x = 0; x < width; ++x) {
      unsigned r, g, bl, a = 255;
      if (bpp <= 8) {
        const std::size_t bit = static_cast<std::size_t>(x) * bpp;
        const unsigned index = p[bit / 8] >> (8 - bpp - bit % 8) & ((1u << bpp) - 1);
        r = palette[index][0], g = palette[index][1], bl = palette[index][2];
      } else if (bpp == 16) {
        const unsigned v = p[2 * x] | p[2 * x + 1] << 8;
        r = (v >> 10 & 31) << 3, g = (v >> 5 & 31) << 3, bl = (v & 31) << 3;  // as OpenCV
      } else if (bpp == 24) {
        r = p[3 * x + 2], g = p[3 * x + 1], bl = p[3 * x];
      } else {
        const std::uint32_t v = le(b, row + 4 * static_cast<std::size_t>(x), 4);
        r = v >> shift[0] & 255, g = v >> shift[1] & 255, bl = v >> shift[2] & 255;
        if (shift[3] >= 0) a = v >> shift[3] & 255;
      }
      if (image.channels == 1) {
        *out++ = rgb_to_grey(static_cast<int>(r), static_cast<int>(g), static_cast<int>(bl));
        continue;
      }
      *out++ = static_cast<std::uint8_t>(r), *out++ = static_cast<std::uint8_t>(g);
      *out++ = static_cast<std::uint8_t>(bl);
      if (image.channels == 4) *out++ = static_cast<std::uint8_t>(a);
    }
  }
  return image;
}

}  // namespace morphkit
