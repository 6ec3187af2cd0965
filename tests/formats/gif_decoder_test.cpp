// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/gif_decoder.h"

#include <catch2/catch.hpp>
#include <map>
#include <random>

#include "formats/format_test_support.h"
#include "formats/read_polygon.h"
#include "formats/silhouette.h"

using namespace morphkit;

namespace {

struct Rgb {
  int r, g, b;
};

// A minimal GIF encoder for the tests: real LZW with code growth to 12 bits and, when the table is
// full, either a clear code or (deferred_clear) no new entries.
class GifEncoder {
public:
  std::vector<Rgb> palette;  // size a power of two, 4..256
  bool interlaced = false;
  bool local_table = false;  // put the palette in the image descriptor instead of the header
  bool deferred_clear = false;
  int transparent = -1;
  int screen_width = 0, screen_height = 0, left = 0, top = 0;  // 0: the image size, at 0, 0

  std::string encode(int width, int height, const std::vector<std::uint8_t>& indices) const {
    int bits = 1;
    while ((1 << bits) < static_cast<int>(palette.size())) ++bits;
    const int table_flags = 0x80 | (bits - 1);
    std::string out = "GIF89a";
    word(out, screen_width ? screen_width : width);
    word(out, screen_height ? screen_height : height);
    out += static_cast<char>(local_table ? 0 : table_flags);
    out += '\0';
    out += '\0';
    if (!local_table) table(out);
    if (transparent >= 0) {
      out += "\x21\xF9\x04\x01";
      word(out, 0);
      out += static_cast<char>(transparent);
      out += '\0';
    }
    out += "\x21\xFE\x05hello";  // a comment extension to skip
    out += '\0';
    out += '\x2C';
    word(out, left);
    word(out, top);
    word(out, width);
    word(out, height);
    out += static_cast<char>((local_table ? table_flags : 0) | (interlaced ? 0x40 : 0));
    if (local_table) table(out);
    const int min_code_size = std::max(2, bits);
    out += static_cast<char>(min_code_size);
    const std::string data = lzw(stored_order(width, height, indices), min_code_size);
    for (std::size_t i = 0; i < data.size(); i += 255) {
      const std::string block = data.substr(i, 255);
      out += static_cast<char>(block.size());
      out += block;
    }
    out += '\0';
    out += '\x3B';
    return out;
  }

private:
  static void word(std::string& out, int v) {
    out += static_cast<char>(v & 0xFF);
    out += static_cast<char>(v >> 8);
  }
  void table(std::string& out) const {
    for (const Rgb& c : palette) {
      out += static_cast<char>(c.r);
      out += static_cast<char>(c.g);
      out += static_cast<char>(c.b);
    }
  }
  std::vector<std::uint8_t> stored_order(int width, int height,
                                         const std::vector<std::uint8_t>& indices) const {
    if (!interlaced) return indices;
    std::vector<std::uint8_t> rows;
    const int start[] = {0, 4, 2, 1}, step[] = {8, 8, 4, 2};
    for (int pass = 0; pass < 4; ++pass) {
      for (int y = start[pass]; y < height; y += step[pass]) {
        rows.insert(rows.end(), indices.begin() + y * width, indices.begin() + (y + 1) * width);
      }
    }
    return rows;
  }
  std::string lzw(const std::vector<std::uint8_t>& symbols, int min_code_size) const {
    std::string out;
    int bit = 0;
    const auto emit = [&](int code, int size) {
      for (int k = 0; k < size; ++k, ++bit) {
        if (bit % 8 == 0) out += '\0';
        if ((code >> k) & 1) out.back() = static_cast<char>(out.back() | (1 << (bit % 8)));
      }
    };
    const int clear = 1 << min_code_size;
    std::map<std::pair<int, int>, int> dictionary;
    int next = clear + 2, size = min_code_size + 1, prefix = -1;
    // The decoder learns each entry one code late, hence "next - 1".
    const auto grow = [&] {
      if (next - 1 == (1 << size) && size < 12) ++size;
    };
    emit(clear, size);
    for (int c : symbols) {
      if (prefix < 0) {
        prefix = c;
        continue;
      }
      const auto it = dictionary.find({prefix, c});
      if (it != dictionary.end()) {
        prefix = it->second;
        continue;
      }
      emit(prefix, size);
      if (next < 4096) {
        dictionary[{prefix, c}] = next++;
        grow();
      }
      if (next == 4096 && !deferred_clear) {
        emit(clear, size);
        dictionary.clear();
        next = clear + 2;
        size = min_code_size + 1;
      }
      prefix = c;
    }
    emit(prefix, size);
    ++next;
    grow();
    emit(clear + 1, size);
    return out;
  }
};

std::vector<Rgb> grey_palette(int n) {
  std::vector<Rgb> p;
  for (int i = 0; i < n; ++i)
    p.push_back({i * 255 / (n - 1), i * 255 / (n - 1), i * 255 / (n - 1)});
  return p;
}

std::vector<std::uint8_t> noise(int count, int colours, unsigned seed, int runs) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> v;
  while (static_cast<int>(v.size()) < count) {
    const auto c = static_cast<std::uint8_t>(rng() % colours);
    for (int k = 1 + static_cast<int>(rng() % runs); k > 0 && static_cast<int>(v.size()) < count;
         --k) {
      v.push_back(c);
    }
  }
  return v;
}

}  // namespace

TEST_CASE("decode_gif: noise images decode exactly through code growth and table resets") {
  for (const bool interlaced : {false, true}) {
    for (const bool deferred : {false, true}) {
      for (const int colours : {2, 4, 16, 256}) {
        INFO("interlaced " << interlaced << " deferred clear " << deferred << " colours "
                           << colours);
        GifEncoder gif;
        gif.palette = grey_palette(colours);
        gif.interlaced = interlaced;
        gif.deferred_clear = deferred;
        const int width = 173, height = 61;
        const auto indices = noise(width * height, colours, 7u + colours, colours == 256 ? 2 : 9);
        const GreyImage image = decode_gif(gif.encode(width, height, indices), "noise.gif");
        REQUIRE(image.width == width);
        REQUIRE(image.height == height);
        std::vector<std::uint8_t> expected;
        for (std::uint8_t i : indices)
          expected.push_back(static_cast<std::uint8_t>(gif.palette[i].r));
        CHECK(image.pixels == expected);
      }
    }
  }
}

TEST_CASE("decode_gif: colours become luma; local tables, frame offsets and transparency") {
  GifEncoder gif;
  gif.palette = std::vector<Rgb>{{0, 0, 0}, {255, 255, 255}, {255, 0, 0}, {0, 0, 255}};
  gif.local_table = true;
  gif.transparent = 3;
  gif.screen_width = 6;
  gif.screen_height = 4;
  gif.left = 2;
  gif.top = 1;
  const GreyImage image = decode_gif(gif.encode(3, 2, {1, 2, 3, 3, 0, 1}), "c.gif");
  REQUIRE(image.width == 6);
  REQUIRE(image.height == 4);
  const std::vector<std::uint8_t> expected = {
      0, 0, 0,   0,  0,   0,  //
      0, 0, 255, 76, 0,   0,  // red is 0.299 * 255 = 76; transparent blue is background
      0, 0, 0,   0,  255, 0,  //
      0, 0, 0,   0,  0,   0};
  CHECK(image.pixels == expected);
}

TEST_CASE("decode_gif: bad and truncated files give FormatError") {
  GifEncoder gif;
  gif.palette = grey_palette(4);
  const std::string good = gif.encode(16, 16, noise(256, 4, 3, 3));
  REQUIRE_NOTHROW(decode_gif(good, "g.gif"));
  CHECK_THAT(test::format_error_message([] { decode_gif("PNG...", "g.gif"); }),
             Catch::StartsWith("g.gif: not a GIF file"));
  CHECK_THAT(test::format_error_message([&] { decode_gif(good.substr(0, 40), "g.gif"); }),
             Catch::StartsWith("g.gif: GIF: "));
  CHECK_THAT(
      test::format_error_message([&] { decode_gif(good.substr(0, 13 + 12) + "\x3B", "g.gif"); }),
      Catch::Contains("no image in the file"));
}

TEST_CASE("read_polygon: a .gif silhouette traces like the same grey image") {
  const int width = 48, height = 40;
  std::vector<std::uint8_t> indices(width * height, 0);
  for (int y = 8; y < 30; ++y) {
    for (int x = 10 + y / 4; x < 40; ++x) indices[y * width + x] = 1;
  }
  GifEncoder gif;
  gif.palette = std::vector<Rgb>{{0, 0, 0}, {255, 255, 255}};
  gif.interlaced = true;
  test::ScratchDir scratch;
  test::write_file(scratch.path("shape.gif"), gif.encode(width, height, indices));
  const PolygonInput input = read_polygon(scratch.path("shape.gif"));
  CHECK(input.kind == "image");
  CHECK(input.image_width == width);
  GreyImage grey{width, height, {}};
  for (std::uint8_t i : indices) grey.pixels.push_back(i ? 255 : 0);
  CHECK(input.polygon == trace_silhouette(grey, {}, "x"));
  CHECK(signed_area2(input.polygon) > 0);
}
