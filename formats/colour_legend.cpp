// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/colour_legend.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace morphkit {

namespace {

struct Layout {
  int pad, bar_w, bar_h, line;
  double font;
  int box_w() const { return bar_w + 2 * pad; }
  int box_h() const { return bar_h + 2 * line + 3 * pad; }
};

Layout layout(int width) {
  Layout l;
  l.pad = std::max(4, width / 64), l.bar_w = width / 3, l.bar_h = std::max(6, width / 40);
  l.font = std::clamp(width / 1400.0, 0.3, 1.2);
  int base = 0;
  l.line = cv::getTextSize("0", cv::FONT_HERSHEY_SIMPLEX, l.font, 1, &base).height + 4;
  return l;
}

}  // namespace

int colour_legend_height(int width) { return layout(width).box_h() + 2 * layout(width).pad; }

void draw_colour_legend(RgbaImage& image, ColorScale scale, const std::string& lo,
                        const std::string& hi, const std::string& title) {
  if (image.width < 64 || image.height < 64) return;
  cv::Mat canvas(image.height, image.width, CV_8UC4, image.pixels.data());
  const Layout l = layout(image.width);
  const int pad = l.pad, bar_w = l.bar_w, bar_h = l.bar_h, line = l.line;
  const double font = l.font;
  int base = 0;
  const int box_w = l.box_w(), box_h = l.box_h();
  const int x0 = pad, y0 = image.height - pad - box_h;
  cv::rectangle(canvas, cv::Rect(x0, y0, box_w, box_h), cv::Scalar(255, 255, 255, 230), cv::FILLED);
  const int bx = x0 + pad, by = y0 + pad + line + pad / 2;
  for (int x = 0; x < bar_w; ++x) {
    const double s = static_cast<double>(x) / std::max(1, bar_w - 1);
    const Rgba8 c = colormap(scale, scale == ColorScale::diverging ? 2 * s - 1 : s);
    cv::line(canvas, {bx + x, by}, {bx + x, by + bar_h - 1}, cv::Scalar(c.r, c.g, c.b, 255));
  }
  const cv::Scalar ink(30, 30, 30, 255);
  cv::putText(canvas, title, {bx, by - pad / 2 - 2}, cv::FONT_HERSHEY_SIMPLEX, font, ink, 1,
              cv::LINE_AA);
  const int ty = by + bar_h + line;
  cv::putText(canvas, lo, {bx, ty}, cv::FONT_HERSHEY_SIMPLEX, font, ink, 1, cv::LINE_AA);
  const int hw = cv::getTextSize(hi, cv::FONT_HERSHEY_SIMPLEX, font, 1, &base).width;
  cv::putText(canvas, hi, {bx + bar_w - hw, ty}, cv::FONT_HERSHEY_SIMPLEX, font, ink, 1,
              cv::LINE_AA);
}

}  // namespace morphkit
