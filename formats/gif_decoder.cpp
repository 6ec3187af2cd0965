// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/gif_decoder.h"

#include <algorithm>
#include <array>
#include <cstddef>

#include "formats/format_error.h"

namespace morphkit {
namespace {

constexpr int kMaxCodes = 4096;  // LZW codes are at most 12 bits (GIF89a appendix F)
constexpr long long kMaxPixels = 1LL << 28;

class ByteReader {
public:
  ByteReader(const std::string& bytes, const std::string& name) : bytes_(bytes), name_(name) {}
  [[noreturn]] void fail(const std::string& problem) const {
    throw FormatError(name_, "GIF: " + problem + " (at byte " + std::to_string(pos_) + ")");
  }
  int byte() {
    if (pos_ >= bytes_.size()) fail("unexpected end of file");
    return static_cast<unsigned char>(bytes_[pos_++]);
  }
  int word() {
    const int lo = byte();
    return lo | (byte() << 8);
  }
  // Concatenates a chain of data sub-blocks (length byte, data, ..., 0).
  std::string sub_blocks() {
    std::string data;
    for (int n = byte(); n != 0; n = byte()) {
      if (bytes_.size() - pos_ < static_cast<std::size_t>(n)) fail("truncated data sub-block");
      data.append(bytes_, pos_, static_cast<std::size_t>(n));
      pos_ += static_cast<std::size_t>(n);
    }
    return data;
  }

private:
  const std::string& bytes_;
  const std::string& name_;
  std::size_t pos_ = 0;
};

std::vector<std::uint8_t> read_colour_table(ByteReader& in, int packed) {
  std::vector<std::uint8_t> luma(std::size_t{2} << (packed & 7));
  for (std::uint8_t& l : luma) {
    const int r = in.byte(), g = in.byte(), b = in.byte();
    l = static_cast<std::uint8_t>((299 * r + 587 * g + 114 * b + 500) / 1000);
  }
  return luma;
}

// Variable-width LZW (GIF89a appendix F): codes packed least significant bit first.
std::vector<std::uint8_t> decode_lzw(const std::string& data, int min_code_size,
                                     std::size_t pixel_count, const ByteReader& in) {
  const int clear = 1 << min_code_size, end = clear + 1;
  std::array<std::uint16_t, kMaxCodes> prefix{};
  std::array<std::uint8_t, kMaxCodes> suffix{}, first{};
  std::array<std::uint16_t, kMaxCodes> length{};
  for (int c = 0; c < clear; ++c) {
    suffix[c] = first[c] = static_cast<std::uint8_t>(c);
    length[c] = 1;
  }
  std::vector<std::uint8_t> out;
  out.reserve(pixel_count);
  int code_size = min_code_size + 1, next = clear + 2, prev = -1;
  std::size_t bit = 0;
  const std::size_t total_bits = data.size() * 8;
  while (out.size() < pixel_count && bit + static_cast<std::size_t>(code_size) <= total_bits) {
    int code = 0;
    for (int k = 0; k < code_size; ++k, ++bit) {
      code |= ((static_cast<unsigned char>(data[bit >> 3]) >> (bit & 7)) & 1) << k;
    }
    if (code == clear) {
      code_size = min_code_size + 1;
      next = clear + 2;
      prev = -1;
      continue;
    }
    if (code == end) break;
    if (code > next || (code == next && prev < 0) || (prev < 0 && code >= clear)) {
      in.fail("corrupt LZW data (code " + std::to_string(code) + ")");
    }
    if (prev >= 0 && next < kMaxCodes) {
      // For code == next (the KwKwK case) the new entry is prev + first(prev), which is the string.
      prefix[next] = static_cast<std::uint16_t>(prev);
      first[next] = first[prev];
      suffix[next] = code == next ? first[prev] : first[code];
      length[next] = static_cast<std::uint16_t>(length[prev] + 1);
      ++next;
      if (next == (1 << code_size) && code_size < 12) ++code_size;
    }
    const std::size_t start = out.size();
    out.resize(start + length[code]);
    for (int c = code, i = length[code] - 1; i >= 0; c = prefix[c], --i) {
      out[start + static_cast<std::size_t>(i)] = suffix[c];
    }
    prev = code;
  }
  if (out.size() < pixel_count) in.fail("image data ends before the last pixel");
  out.resize(pixel_count);
  return out;
}

// Row order of an interlaced image: every 8th row from 0, every 8th from 4, every 4th from 2,
// every 2nd from 1.
std::vector<int> row_order(int height, bool interlaced) {
  std::vector<int> rows;
  rows.reserve(static_cast<std::size_t>(height));
  if (!interlaced) {
    for (int y = 0; y < height; ++y) rows.push_back(y);
    return rows;
  }
  const int start[] = {0, 4, 2, 1}, step[] = {8, 8, 4, 2};
  for (int pass = 0; pass < 4; ++pass) {
    for (int y = start[pass]; y < height; y += step[pass]) rows.push_back(y);
  }
  return rows;
}

}  // namespace

GreyImage decode_gif(const std::string& bytes, const std::string& name) {
  ByteReader in(bytes, name);
  if (bytes.compare(0, 6, "GIF87a") != 0 && bytes.compare(0, 6, "GIF89a") != 0) {
    throw FormatError(name, "not a GIF file (no GIF87a/GIF89a signature)");
  }
  for (int i = 0; i < 6; ++i) in.byte();
  const int screen_width = in.word(), screen_height = in.word(), screen_flags = in.byte();
  in.byte();  // background colour index: the background is 0 for silhouettes
  in.byte();  // pixel aspect ratio
  std::vector<std::uint8_t> global_table;
  if (screen_flags & 0x80) global_table = read_colour_table(in, screen_flags);

  int transparent = -1;
  for (;;) {
    const int block = in.byte();
    if (block == 0x3B) in.fail("no image in the file");
    if (block == 0x21) {
      const int label = in.byte();
      const std::string data = in.sub_blocks();
      if (label == 0xF9 && data.size() >= 4) {
        transparent = (data[0] & 1) ? static_cast<unsigned char>(data[3]) : -1;
      }
      continue;
    }
    if (block != 0x2C) in.fail("unexpected block type " + std::to_string(block));

    const int left = in.word(), top = in.word(), width = in.word(), height = in.word();
    const int flags = in.byte();
    if (width == 0 || height == 0) in.fail("image of size 0");
    const std::vector<std::uint8_t> table =
        (flags & 0x80) ? read_colour_table(in, flags) : global_table;
    if (table.empty()) in.fail("no colour table");
    const int min_code_size = in.byte();
    if (min_code_size < 2 || min_code_size > 11) {
      in.fail("invalid LZW minimum code size " + std::to_string(min_code_size));
    }
    GreyImage image;
    image.width = std::max(screen_width, left + width);
    image.height = std::max(screen_height, top + height);
    if (static_cast<long long>(image.width) * image.height > kMaxPixels) in.fail("image too large");
    image.pixels.assign(static_cast<std::size_t>(image.width) * image.height, 0);

    const std::vector<std::uint8_t> indices =
        decode_lzw(in.sub_blocks(), min_code_size, static_cast<std::size_t>(width) * height, in);
    const std::vector<int> rows = row_order(height, (flags & 0x40) != 0);
    for (int r = 0; r < height; ++r) {
      for (int x = 0; x < width; ++x) {
        const int index = indices[static_cast<std::size_t>(r) * width + x];
        if (index == transparent || index >= static_cast<int>(table.size())) continue;
        image.pixels[static_cast<std::size_t>(top + rows[r]) * image.width + left + x] =
            table[index];
      }
    }
    return image;
  }
}

}  // namespace morphkit
