// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/histogram_picture.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/errors.h"
#include "formats/bgr_png.h"
#include "formats/format_error.h"
#include "formats/write_file_atomically.h"

namespace morphkit {
namespace {

const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kBar(200, 140, 60);
const cv::Scalar kAxis(40, 40, 40);
const cv::Scalar kMean(60, 60, 220);
const cv::Scalar kP90(60, 170, 240);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale) {
  cv::putText(img, s, at, kFont, scale, kAxis, 1, cv::LINE_AA);
}

}  // namespace

void write_histogram_picture(const std::string& path, const Distribution& d,
                             const HistogramPictureOptions& o) {
  if (o.width < 200 || o.width > 8192 || o.height < 150 || o.height > 8192)
    throw InvalidInput("histogram picture: size " + std::to_string(o.width) + "x" +
                       std::to_string(o.height) + " out of range");
  if (d.counts.empty() || !(d.bin_width > 0.0))
    throw InvalidInput("histogram picture: the histogram has no bins");
  cv::Mat img(o.height, o.width, CV_8UC3, kBackground);
  const double scale = o.width / 1100.0;
  const int left = o.width / 12, right = o.width - o.width / 24;
  const int top = o.height / 8, bottom = o.height - o.height / 6;
  const int total = std::accumulate(d.counts.begin(), d.counts.end(), 0);
  const int peak = std::max(1, *std::max_element(d.counts.begin(), d.counts.end()));
  const int bins = static_cast<int>(d.counts.size());
  const double range = d.bin_width * bins;
  const auto x_of = [&](double v) {
    return left + static_cast<int>(std::clamp(v / range, 0.0, 1.0) * (right - left));
  };
  for (int i = 0; i < bins; ++i) {
    const int h = static_cast<int>(static_cast<double>(d.counts[i]) / peak * (bottom - top));
    const int x0 = left + i * (right - left) / bins, x1 = left + (i + 1) * (right - left) / bins;
    if (h > 0) cv::rectangle(img, {x0 + 1, bottom - h}, {x1 - 1, bottom}, kBar, cv::FILLED);
  }
  cv::line(img, {left, bottom}, {right, bottom}, kAxis, 1, cv::LINE_AA);
  cv::line(img, {left, top}, {left, bottom}, kAxis, 1, cv::LINE_AA);
  const int mean_x = x_of(d.mean), p90_x = x_of(d.p90);
  cv::line(img, {mean_x, top}, {mean_x, bottom}, kMean, 2, cv::LINE_AA);
  cv::line(img, {p90_x, top}, {p90_x, bottom}, kP90, 2, cv::LINE_AA);
  const int line = static_cast<int>(30 * scale) + 8;
  text(img, "0", {left - 4, bottom + line}, scale);
  text(img, number(range) + "+", {right - line, bottom + line}, scale);
  text(img,
       o.x_label + "   mean " + number(d.mean) + " (red)   p90 " + number(d.p90) +
           "   (orange)   max " + number(d.max),
       {left, bottom + 2 * line}, scale);
  const double pct = total > 0 ? 100.0 * peak / total : 0.0;
  text(img, number(pct) + "%", {2, top + line / 2}, scale);
  if (!o.title.empty()) text(img, o.title, {left, top - line / 2}, scale);
  write_bytes_atomically(path, encode_bgr_png(img));
}

}  // namespace morphkit
