// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/contact_sheet.h"

#include <catch2/catch.hpp>

#include "core/errors.h"

using namespace morphkit;

TEST_CASE("contact sheet: cells in a grid over the background, captions below", "[sheet]") {
  const std::vector<RgbaImage> cells(5, RgbaImage(100, 80, {200, 0, 0, 255}));
  const RgbaImage sheet =
      make_contact_sheet(cells, {"t = 0", "t = 0.25", "t = 0.5", "t = 0.75", "t = 1"}, 3);
  const int strip = 14, gap = 4;  // max(14, 80 / 10) and the fixed gap
  CHECK(sheet.width == 3 * (100 + gap) + gap);
  CHECK(sheet.height == 2 * (80 + strip) + gap);
  CHECK(sheet.at(gap + 50, gap + 40) == Rgba8{200, 0, 0, 255});                 // cell 0
  CHECK(sheet.at(gap + 104 + 50, gap + 94 + 40) == Rgba8{200, 0, 0, 255});      // cell 4
  CHECK(sheet.at(gap + 208 + 50, gap + 94 + 40) == Rgba8{255, 255, 255, 255});  // no cell 5
  int ink = 0;  // caption pixels under cell 0
  for (int y = gap + 80; y < gap + 80 + strip; ++y)
    for (int x = gap; x < gap + 100; ++x) ink += sheet.at(x, y).r < 128;
  CHECK(ink > 10);
  CHECK_THROWS_AS(make_contact_sheet(cells, {"one"}, 3), InvalidInput);
}

TEST_CASE("contact sheet: a title strip above the cells", "[sheet]") {
  const std::vector<RgbaImage> cells(3, RgbaImage(100, 80, {200, 0, 0, 255}));
  const std::vector<std::string> captions{"t = 0", "t = 0.5", "t = 1"};
  const RgbaImage plain = make_contact_sheet(cells, captions, 3);
  const RgbaImage titled =
      make_contact_sheet(cells, captions, 3, {255, 255, 255, 255}, 0, "MLS rigid");
  const int header = contact_sheet_title_height(80), gap = 4;
  CHECK(header == 14 + 12);
  CHECK(titled.width == plain.width);
  CHECK(titled.height == plain.height + header);
  // The cells and captions move down by the strip, unchanged.
  bool same = true;
  for (int y = 0; y < plain.height; ++y)
    for (int x = 0; x < plain.width; ++x) same &= plain.at(x, y) == titled.at(x, y + header);
  CHECK(same);
  int ink = 0, right = 0;  // dark title pixels, left-aligned in the strip
  for (int y = 0; y < header + gap; ++y)
    for (int x = 0; x < titled.width; ++x) {
      const bool dark = titled.at(x, y).r < 128;
      ink += dark, right += dark && x > titled.width / 2;
    }
  CHECK(ink > 20);
  CHECK(right == 0);
  // A long title is shrunk into the sheet's width; a line break is refused.
  const RgbaImage long_title =
      make_contact_sheet(cells, captions, 3, {255, 255, 255, 255}, 0, std::string(200, 'W'));
  CHECK(long_title.width == plain.width);
  CHECK_THROWS_AS(make_contact_sheet(cells, captions, 3, {255, 255, 255, 255}, 0, "a\nb"),
                  InvalidInput);
}
