// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/gif_encoder.h"

#include <array>
#include <cmath>
#include <cstdint>

#include "core/errors.h"

namespace morphkit {
namespace {

constexpr int kLevels[3] = {6, 7, 6};
constexpr int kBayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};

void put16(std::string& out, int v) {
  out += static_cast<char>(v & 0xff);
  out += static_cast<char>((v >> 8) & 0xff);
}

// LSB-first bit packer emitting GIF data sub-blocks of at most 255 bytes.
class BlockWriter {
public:
  explicit BlockWriter(std::string& out) : out_(out) {}
  void code(int value, int bits) {
    acc_ |= static_cast<std::uint32_t>(value) << nbits_;
    nbits_ += bits;
    while (nbits_ >= 8) {
      byte(static_cast<char>(acc_ & 0xff));
      acc_ >>= 8, nbits_ -= 8;
    }
  }
  void finish() {
    if (nbits_ > 0) byte(static_cast<char>(acc_ & 0xff));
    flush();
    out_ += '\0';
  }

private:
  void byte(char b) {
    block_ += b;
    if (block_.size() == 255) flush();
  }
  void flush() {
    if (block_.empty()) return;
    out_ += static_cast<char>(block_.size());
    out_ += block_;
    block_.clear();
  }
  std::string& out_;
  std::string block_;
  std::uint32_t acc_ = 0;
  int nbits_ = 0;
};

// LZW-compresses 8-bit indices (minimum code size 8) into image data sub-blocks.
void lzw(std::string& out, const std::vector<std::uint8_t>& indices) {
  constexpr int kClear = 256, kEnd = 257, kMax = 4096;
  std::vector<std::int16_t> next(static_cast<std::size_t>(kMax) * 256, -1);  // (prefix, byte)
  out += static_cast<char>(8);
  BlockWriter w(out);
  int free = kEnd + 1, bits = 9;
  w.code(kClear, bits);
  int prefix = indices[0];
  for (std::size_t i = 1; i < indices.size(); ++i) {
    const int k = indices[i];
    const std::int16_t known = next[static_cast<std::size_t>(prefix) * 256 + k];
    if (known >= 0) {
      prefix = known;
      continue;
    }
    w.code(prefix, bits);
    if (free < kMax) {
      next[static_cast<std::size_t>(prefix) * 256 + k] = static_cast<std::int16_t>(free);
      if (free == (1 << bits) && bits < 12) ++bits;  // the decoder widens one code later
      ++free;
    } else {
      w.code(kClear, bits);
      std::fill(next.begin(), next.end(), -1);
      free = kEnd + 1, bits = 9;
    }
    prefix = k;
  }
  w.code(prefix, bits);
  w.code(kEnd, bits);
  w.finish();
}

}  // namespace

std::string encode_gif(const std::vector<RgbaImage>& frames, int delay_cs, Rgba8 background) {
  if (frames.empty()) throw InvalidInput("encode_gif: no frame");
  const int w = frames[0].width, h = frames[0].height;
  if (w < 1 || h < 1 || w > 65535 || h > 65535) throw InvalidInput("encode_gif: bad size");
  if (delay_cs < 1 || delay_cs > 65535) throw InvalidInput("encode_gif: delay must be 1..65535");
  std::string out = "GIF89a";
  put16(out, w), put16(out, h);
  out += static_cast<char>(0xf7), out += '\0', out += '\0';  // global table of 256 entries
  for (int i = 0; i < 256; ++i) {
    int level[3] = {0, 0, 0};
    if (i < 252) level[0] = i / 42, level[1] = (i / 6) % 7, level[2] = i % 6;
    for (int c = 0; c < 3; ++c) {
      out += static_cast<char>(std::lround(level[c] * 255.0 / (kLevels[c] - 1)));
    }
  }
  out += "\x21\xff\x0bNETSCAPE2.0\x03\x01";  // loop forever
  put16(out, 0), out += '\0';
  const int bg[3] = {background.r, background.g, background.b};
  std::vector<std::uint8_t> indices(static_cast<std::size_t>(w) * h);
  for (const RgbaImage& f : frames) {
    if (f.width != w || f.height != h || f.pixels.size() != 4 * indices.size()) {
      throw InvalidInput("encode_gif: frames differ in size");
    }
    out += "\x21\xf9\x04";
    out += static_cast<char>(0x04);  // dispose: do not dispose (every frame is opaque)
    put16(out, delay_cs), out += '\0', out += '\0';
    out += ',';
    put16(out, 0), put16(out, 0), put16(out, w), put16(out, h), out += '\0';
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* p = &f.pixels[4 * (static_cast<std::size_t>(y) * w + x)];
        const double dither = (kBayer[y & 3][x & 3] + 0.5) / 16.0;
        int level[3];
        for (int c = 0; c < 3; ++c) {
          const double v = (p[c] * p[3] + bg[c] * (255 - p[3])) / 255.0;
          const double scaled = v * (kLevels[c] - 1) / 255.0;
          const double base = std::floor(scaled + 1e-9);
          level[c] = static_cast<int>(base) + (scaled - base > dither ? 1 : 0);
          level[c] = std::min(level[c], kLevels[c] - 1);
        }
        indices[static_cast<std::size_t>(y) * w + x] =
            static_cast<std::uint8_t>(level[0] * 42 + level[1] * 6 + level[2]);
      }
    }
    lzw(out, indices);
  }
  out += ';';
  return out;
}

}  // namespace morphkit
