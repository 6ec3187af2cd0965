// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/mesh_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/geometry/triangle_min_angle.h"
#include "core/triangulation/mesh_loops.h"
#include "formats/bgr_png.h"
#include "formats/format_error.h"
#include "formats/write_file_atomically.h"

namespace morphkit {
namespace {

constexpr int kShift = 4;  // sub-pixel bits for OpenCV drawing
constexpr double kSubpixel = 1 << kShift;

const cv::Scalar kBackground(255, 255, 255);
const cv::Scalar kFill(228, 228, 228);
const cv::Scalar kThin(110, 110, 240);        // red: smallest angle <= half the threshold
const cv::Scalar kRatherThin(110, 195, 255);  // orange: <= the threshold
const cv::Scalar kEdge(110, 110, 110);
const cv::Scalar kBoundary(40, 40, 40);
const cv::Scalar kSteiner(200, 110, 20);  // blue
const cv::Scalar kText(30, 30, 30);

// Colour ramp for a value in [0, max]: light yellow, orange, dark red (BGR).
cv::Scalar ramp(double value, double max) {
  const double t = std::isfinite(value) ? std::clamp(value / max, 0.0, 1.0) : 1.0;
  const double stops[3][3] = {{190, 250, 255}, {40, 150, 250}, {30, 20, 140}};
  const int i = t < 0.5 ? 0 : 1;
  const double u = t < 0.5 ? 2 * t : 2 * t - 1;
  return cv::Scalar(stops[i][0] + u * (stops[i + 1][0] - stops[i][0]),
                    stops[i][1] + u * (stops[i + 1][1] - stops[i][1]),
                    stops[i][2] + u * (stops[i + 1][2] - stops[i][2]));
}

// Smallest interior angle of triangle (a, b, c) in degrees; 0 for a degenerate triangle.
double min_angle_deg(const Points2& V, int a, int b, int c) {
  return triangle_min_angle(V.row(a).transpose(), V.row(b).transpose(), V.row(c).transpose()) *
         (180.0 / kPi);
}

// Maps mesh coordinates into a box of the picture, keeping the aspect ratio, centred.
class PanelTransform {
public:
  PanelTransform(const Points2& V, const cv::Rect2d& box, bool y_down)
      : box_(box), y_down_(y_down) {
    if (V.rows() == 0) return;
    lo_ = V.colwise().minCoeff();
    const Eigen::RowVector2d extent = V.colwise().maxCoeff() - lo_;
    const double sx = extent.x() > 0 ? box.width / extent.x() : HUGE_VAL;
    const double sy = extent.y() > 0 ? box.height / extent.y() : HUGE_VAL;
    scale_ = std::isfinite(std::min(sx, sy)) ? std::min(sx, sy) : 1.0;
    pad_ = {(box.width - extent.x() * scale_) / 2, (box.height - extent.y() * scale_) / 2};
  }
  cv::Point operator()(const Points2& V, int i) const {
    const double x = box_.x + pad_.x() + (V(i, 0) - lo_.x()) * scale_;
    const double t = pad_.y() + (V(i, 1) - lo_.y()) * scale_;
    const double y = y_down_ ? box_.y + t : box_.y + box_.height - t;
    return {static_cast<int>(std::lround(x * kSubpixel)),
            static_cast<int>(std::lround(y * kSubpixel))};
  }

private:
  cv::Rect2d box_;
  bool y_down_;
  Eigen::RowVector2d lo_ = Eigen::RowVector2d::Zero(), pad_ = Eigen::RowVector2d::Zero();
  double scale_ = 1.0;
};

void draw_caption(cv::Mat& panel, const std::string& text, int margin) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  double scale = panel.cols / 1100.0;
  int baseline = 0;
  cv::Size size = cv::getTextSize(text, font, scale, 1, &baseline);
  if (size.width > panel.cols - 2 * margin) {
    scale *= static_cast<double>(panel.cols - 2 * margin) / size.width;
    size = cv::getTextSize(text, font, scale, 1, &baseline);
  }
  const cv::Point origin((panel.cols - size.width) / 2, panel.rows - margin / 2 - baseline);
  cv::putText(panel, text, origin, font, scale, kText, 1, cv::LINE_AA);
}

void draw_panel(cv::Mat& panel, const char* title, const Points2& V, const CompatibleMesh& mesh,
                const MeshPictureOptions& options) {
  const int size = panel.cols, margin = std::max(8, size / 20);
  const int caption_height = std::max(16, size / 14);
  const PanelTransform to_pixel(
      V, cv::Rect2d(margin, margin, size - 2 * margin, size - 2 * margin - caption_height),
      options.y_down);
  const auto in_range = [&](int i) { return i >= 0 && i < V.rows(); };

  const bool by_value = !options.triangle_values.empty();
  double min_angle = 180.0, value_sum = 0.0;
  int thin = 0;
  std::vector<std::pair<int, int>> edges;
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    const int a = mesh.triangles(f, 0), b = mesh.triangles(f, 1), c = mesh.triangles(f, 2);
    if (!in_range(a) || !in_range(b) || !in_range(c)) continue;
    const double angle = min_angle_deg(V, a, b, c);
    min_angle = std::min(min_angle, angle);
    thin += angle <= options.thin_angle_deg;
    if (by_value) value_sum += options.triangle_values[f];
    const cv::Scalar colour = by_value ? ramp(options.triangle_values[f], options.value_max)
                              : angle <= options.thin_angle_deg / 2 ? kThin
                              : angle <= options.thin_angle_deg     ? kRatherThin
                                                                    : kFill;
    const cv::Point corners[3] = {to_pixel(V, a), to_pixel(V, b), to_pixel(V, c)};
    cv::fillConvexPoly(panel, corners, 3, colour, cv::LINE_AA, kShift);
    for (const auto& [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}}) {
      edges.emplace_back(std::min(u, v), std::max(u, v));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& [u, v] : edges) {
    cv::line(panel, to_pixel(V, u), to_pixel(V, v), kEdge, 1, cv::LINE_AA, kShift);
  }
  for (const auto& indices : mesh_loops(mesh)) {  // the outer loop, then each hole
    std::vector<cv::Point> loop;
    for (int i : indices) {
      if (in_range(i)) loop.push_back(to_pixel(V, i));
    }
    if (!loop.empty()) cv::polylines(panel, loop, true, kBoundary, 2, cv::LINE_AA, kShift);
  }
  // Dots no wider than a fifth of the mean edge, so dense meshes stay readable.
  double edge_sum = 0.0;
  for (const auto& [u, v] : edges) {
    edge_sum +=
        std::hypot(to_pixel(V, u).x - to_pixel(V, v).x, to_pixel(V, u).y - to_pixel(V, v).y);
  }
  const double mean_edge = edges.empty() ? kSubpixel * size : edge_sum / edges.size();
  const int radius =
      static_cast<int>(std::clamp(0.2 * mean_edge, kSubpixel, kSubpixel * size / 200));
  for (int i = mesh.num_input_vertices; i < V.rows(); ++i) {
    cv::circle(panel, to_pixel(V, i), radius, kSteiner, cv::FILLED, cv::LINE_AA, kShift);
  }

  char caption[256];
  if (by_value) {
    std::snprintf(
        caption, sizeof caption,
        "%s: %d vertices, %d triangles, min angle %.2f deg; colour: %s 0..%g, mean %.3g", title,
        static_cast<int>(V.rows()), static_cast<int>(mesh.triangles.rows()),
        mesh.triangles.rows() ? min_angle : 0.0, options.value_label.c_str(), options.value_max,
        mesh.triangles.rows() ? value_sum / static_cast<double>(mesh.triangles.rows()) : 0.0);
  } else {
    std::snprintf(caption, sizeof caption,
                  "%s: %d vertices (%d Steiner), %d triangles, min angle %.2f deg, %d <= %g deg",
                  title, static_cast<int>(V.rows()),
                  static_cast<int>(V.rows()) - mesh.num_input_vertices,
                  static_cast<int>(mesh.triangles.rows()), mesh.triangles.rows() ? min_angle : 0.0,
                  thin, options.thin_angle_deg);
  }
  draw_caption(panel, caption, margin);
}

}  // namespace

void write_mesh_picture(const std::string& path, const CompatibleMesh& mesh,
                        const MeshPictureOptions& options) {
  if (options.panel_size < 64 || options.panel_size > 8192) {
    throw InvalidInput("mesh picture panel size must be in 64..8192 pixels");
  }
  if (!mesh.source.array().isFinite().all() || !mesh.target.array().isFinite().all()) {
    throw InvalidInput("mesh picture: non-finite vertex coordinate");
  }
  if (!options.triangle_values.empty() &&
      static_cast<Eigen::Index>(options.triangle_values.size()) != mesh.triangles.rows()) {
    throw InvalidInput("mesh picture: triangle_values must hold one value per triangle");
  }
  if (!(options.value_max > 0.0)) throw InvalidInput("mesh picture: value_max must be > 0");
  const int size = options.panel_size;
  cv::Mat picture(size, 2 * size, CV_8UC3, kBackground);
  cv::Mat left = picture(cv::Rect(0, 0, size, size)),
          right = picture(cv::Rect(size, 0, size, size));
  draw_panel(left, "source", mesh.source, mesh, options);
  draw_panel(right, "target", mesh.target, mesh, options);
  cv::line(picture, cv::Point(size, 0), cv::Point(size, size - 1), cv::Scalar(200, 200, 200), 1);

  write_bytes_atomically(path, encode_bgr_png(picture));
}

}  // namespace morphkit
