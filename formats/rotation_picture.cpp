// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/rotation_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/render/colormap.h"
#include "formats/bgr_png.h"
#include "formats/format_error.h"
#include "formats/write_file_atomically.h"

namespace morphkit {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing

// colormap()'s diverging scale (blue, light grey at 0, red) as an OpenCV BGR colour; s in [-1, 1].
cv::Scalar diverging(double s) {
  const Rgba8 c = colormap(ColorScale::diverging, s);
  return cv::Scalar(c.b, c.g, c.r);
}

}  // namespace

void write_rotation_picture(const std::string& path, const MorphFrames& m,
                            const RotationPictureOptions& o) {
  if (m.frames.empty()) throw InvalidInput("write_rotation_picture: no frames");
  if (o.panels < 2 || o.panels > 32 || o.panel_size < 64 || o.panel_size > 4096) {
    throw InvalidInput("write_rotation_picture: panels must be in 2..32, panel size in 64..4096");
  }
  const Eigen::Index nf = m.triangles.rows(), nv = m.source.rows();
  double largest = 0;
  Eigen::RowVector2d lo = m.source.colwise().minCoeff(), hi = m.source.colwise().maxCoeff();
  for (const MorphFrame& f : m.frames) {
    if (f.vertices.rows() != nv || (f.rotations.size() && f.rotations.size() != nf) ||
        !f.vertices.allFinite()) {
      throw InvalidInput("write_rotation_picture: frame sizes differ from the mesh");
    }
    if (f.rotations.size()) largest = std::max(largest, f.rotations.cwiseAbs().maxCoeff());
    lo = lo.cwiseMin(f.vertices.colwise().minCoeff());
    hi = hi.cwiseMax(f.vertices.colwise().maxCoeff());
  }
  const int size = o.panel_size, margin = size / 16, caption = size / 10;
  const int count = std::min<int>(o.panels, static_cast<int>(m.frames.size()));
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-300});
  const double scale = (size - 2 * margin) / extent;
  cv::Mat picture(size + caption, size * count, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int p = 0; p < count; ++p) {
    const std::size_t index =
        count == 1
            ? 0
            : static_cast<std::size_t>(std::lround(p * (m.frames.size() - 1.0) / (count - 1)));
    const MorphFrame& f = m.frames[index];
    const auto pixel = [&](Eigen::Index i) {
      const double x = p * size + margin + (f.vertices(i, 0) - lo.x()) * scale;
      const double t = margin + (f.vertices(i, 1) - lo.y()) * scale;
      const double y = o.y_down ? t : size - t;
      return cv::Point(static_cast<int>(std::lround(x * (1 << kShift))),
                       static_cast<int>(std::lround(y * (1 << kShift))));
    };
    for (Eigen::Index t = 0; t < nf; ++t) {
      const cv::Point corners[3] = {pixel(m.triangles(t, 0)), pixel(m.triangles(t, 1)),
                                    pixel(m.triangles(t, 2))};
      const Eigen::RowVector2d a = f.vertices.row(m.triangles(t, 0));
      const Eigen::RowVector2d b = f.vertices.row(m.triangles(t, 1)) - a;
      const Eigen::RowVector2d c = f.vertices.row(m.triangles(t, 2)) - a;
      const bool inverted = b.x() * c.y() - b.y() * c.x() <= 0;
      const cv::Scalar fill = inverted ? cv::Scalar(0, 0, 0)
                              : f.rotations.size()
                                  ? diverging(largest > 0 ? f.rotations[t] / largest : 0)
                                  : cv::Scalar(228, 228, 228);
      cv::fillConvexPoly(picture, corners, 3, fill, cv::LINE_AA, kShift);
      cv::polylines(picture, std::vector<std::vector<cv::Point>>{{corners, corners + 3}}, true,
                    cv::Scalar(150, 150, 150), 1, cv::LINE_AA, kShift);
    }
    char text[96];
    std::snprintf(text, sizeof text, "t=%.2f  max |rot| %.0f deg", f.t, largest * 180 / kPi);
    cv::putText(picture, text, cv::Point(p * size + margin, size + caption / 2),
                cv::FONT_HERSHEY_SIMPLEX, size / 900.0, cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
  }
  write_bytes_atomically(path, encode_bgr_png(picture));
}

}  // namespace morphkit
