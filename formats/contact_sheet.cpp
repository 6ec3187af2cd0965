// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/contact_sheet.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"

namespace morphkit {

namespace {

int caption_strip(int cell_height) { return std::max(14, cell_height / 10); }

}  // namespace

int contact_sheet_title_height(int cell_height) { return caption_strip(cell_height) + 12; }

RgbaImage make_contact_sheet(const std::vector<RgbaImage>& cells,
                             const std::vector<std::string>& captions, int columns,
                             Rgba8 background, int footer, const std::string& title) {
  if (cells.empty() || captions.size() != cells.size() || columns < 1 || footer < 0) {
    throw InvalidInput("make_contact_sheet: needs cells, one caption per cell and columns >= 1");
  }
  if (title.find_first_of("\r\n") != std::string::npos) {
    throw InvalidInput("make_contact_sheet: the title must be one line");
  }
  const int w = cells[0].width, h = cells[0].height;
  for (const RgbaImage& c : cells) {
    if (c.width != w || c.height != h || c.pixels.size() != 4 * static_cast<std::size_t>(w) * h) {
      throw InvalidInput("make_contact_sheet: cells differ in size");
    }
  }
  const int n = static_cast<int>(cells.size()), cols = std::min(columns, n);
  const int rows = (n + cols - 1) / cols, strip = caption_strip(h), gap = 4;
  const int cell_w = w + gap, cell_h = h + strip;
  const int header = title.empty() ? 0 : contact_sheet_title_height(h);
  background.a = 255;
  RgbaImage sheet(cols * cell_w + gap, header + rows * cell_h + gap + footer, background);
  cv::Mat canvas(sheet.height, sheet.width, CV_8UC4, sheet.pixels.data());
  if (!title.empty()) {
    // A little larger than the captions, shrunk to fit the sheet's width.
    double scale = std::clamp(strip / 26.0, 0.35, 1.7);
    int base = 0;
    cv::Size text = cv::getTextSize(title, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
    if (text.width > sheet.width - 2 * gap) {
      scale *= static_cast<double>(sheet.width - 2 * gap) / text.width;
      text = cv::getTextSize(title, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
    }
    // Centred in the strip below the top gap, descenders included.
    const int top = gap + std::max(0, (header - gap - text.height - base) / 2);
    cv::putText(canvas, title, cv::Point(gap, top + text.height), cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(30, 30, 30, 255), 1, cv::LINE_AA);
  }
  for (int i = 0; i < n; ++i) {
    const int x0 = gap + (i % cols) * cell_w, y0 = header + gap + (i / cols) * cell_h;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const Rgba8 c = cells[i].at(x, y), b = background;
        const auto over = [&](int s, int d) { return (s * c.a + d * (255 - c.a) + 127) / 255; };
        sheet.set(
            x0 + x, y0 + y,
            {static_cast<std::uint8_t>(over(c.r, b.r)), static_cast<std::uint8_t>(over(c.g, b.g)),
             static_cast<std::uint8_t>(over(c.b, b.b)), 255});
      }
    }
    const double scale = std::clamp(strip / 30.0, 0.3, 1.5);
    int base = 0;
    const cv::Size text = cv::getTextSize(captions[i], cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
    const cv::Point at(x0 + std::max(0, (w - text.width) / 2), y0 + h + (strip + text.height) / 2);
    cv::putText(canvas, captions[i], at, cv::FONT_HERSHEY_SIMPLEX, scale,
                cv::Scalar(30, 30, 30, 255), 1, cv::LINE_AA);
  }
  return sheet;
}

}  // namespace morphkit
