// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/line_chart_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "formats/bgr_png.h"
#include "formats/format_error.h"
#include "formats/write_file_atomically.h"

namespace morphkit {
namespace {

const cv::Scalar kAxis(40, 40, 40);
const cv::Scalar kColours[] = {{200, 120, 40}, {60, 60, 220},  {60, 160, 60}, {40, 160, 230},
                               {160, 60, 160}, {140, 140, 40}, {90, 90, 90},  {20, 100, 200}};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

}  // namespace

void write_line_chart_picture(const std::string& path, const std::vector<LineSeries>& series,
                              const LineChartOptions& o) {
  if (o.width < 200 || o.width > 8192 || o.height < 150 || o.height > 8192)
    throw InvalidInput("line chart: size " + std::to_string(o.width) + "x" +
                       std::to_string(o.height) + " out of range");
  if (series.empty()) throw InvalidInput("line chart: no series");
  double lo = INFINITY, hi = -INFINITY;
  std::size_t n = 0;
  for (const LineSeries& s : series) {
    if (s.y.empty()) throw InvalidInput("line chart: series '" + s.label + "' is empty");
    for (double v : s.y) {
      if (!std::isfinite(v)) throw InvalidInput("line chart: series '" + s.label + "' not finite");
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    n = std::max(n, s.y.size());
  }
  if (hi - lo < 1e-12) hi = lo + 1;
  cv::Mat img(o.height, o.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const double scale = o.width / 1100.0;
  const int line = static_cast<int>(30 * scale) + 8;
  const int left = o.width / 10, right = o.width - o.width / 5;
  const int top = o.height / 8 + line, bottom = o.height - o.height / 6;
  const auto at = [&](std::size_t i, double v) {
    const double fx = n > 1 ? static_cast<double>(i) / (n - 1) : 0.5;
    return cv::Point(left + static_cast<int>(fx * (right - left)),
                     bottom - static_cast<int>((v - lo) / (hi - lo) * (bottom - top)));
  };
  const auto text = [&](const std::string& s, cv::Point p, const cv::Scalar& c) {
    cv::putText(img, s, p, kFont, scale, c, 1, cv::LINE_AA);
  };
  cv::line(img, {left, bottom}, {right, bottom}, kAxis, 1, cv::LINE_AA);
  cv::line(img, {left, top}, {left, bottom}, kAxis, 1, cv::LINE_AA);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const int c = series[k].colour >= 0 ? series[k].colour : static_cast<int>(k);
    const cv::Scalar& colour = kColours[c % std::size(kColours)];
    const std::vector<double>& y = series[k].y;
    for (std::size_t i = 0; i < y.size(); ++i) {
      if (series[k].dashed) {
        cv::circle(img, at(i, y[i]), 1, colour, cv::FILLED, cv::LINE_AA);
      } else if (i > 0) {
        cv::line(img, at(i - 1, y[i - 1]), at(i, y[i]), colour, 1, cv::LINE_AA);
      }
    }
    if (y.size() == 1) cv::circle(img, at(0, y[0]), 2, colour, cv::FILLED, cv::LINE_AA);
    const int ly = top + static_cast<int>(k) * line;
    cv::line(img, {right + 10, ly - line / 4}, {right + 30, ly - line / 4}, colour, 2, cv::LINE_AA);
    text(series[k].label, {right + 36, ly}, colour);
  }
  text(number(hi), {2, top + line / 3}, kAxis);
  text(number(lo), {2, bottom}, kAxis);
  text("0", {left - 4, bottom + line}, kAxis);
  text(number(static_cast<double>(n - 1)), {right - line, bottom + line}, kAxis);
  text(o.x_label, {(left + right) / 2 - line, bottom + line}, kAxis);
  text(o.y_label, {left, top - line / 3}, kAxis);
  if (!o.title.empty()) text(o.title, {left, top - line - line / 3}, kAxis);
  write_bytes_atomically(path, encode_bgr_png(img));
}

}  // namespace morphkit
