// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/silhouette.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/gif_decoder.h"
#include "formats/output_file.h"

namespace morphkit {
namespace {

using Contour = std::vector<cv::Point>;

long long cross(const cv::Point& a, const cv::Point& b, const cv::Point& c) {
  return static_cast<long long>(b.x - a.x) * (c.y - b.y) -
         static_cast<long long>(b.y - a.y) * (c.x - b.x);
}

// One linear pass with a stack whose consecutive pairs and triples are always clean: no repeated
// point, no spike (a, b, a), and with remove_collinear no collinear triple.
Contour clean_pass(const Contour& points, bool remove_collinear) {
  Contour s;
  s.reserve(points.size());
  for (const cv::Point& p : points) {
    for (;;) {
      if (!s.empty() && s.back() == p) break;
      const std::size_t n = s.size();
      if (n >= 2 && (s[n - 2] == p || (remove_collinear && cross(s[n - 2], s[n - 1], p) == 0))) {
        s.pop_back();
        continue;
      }
      s.push_back(p);
      break;
    }
  }
  return s;
}

// Repeats passes, rotating by half a turn each time so the cyclic seam of one pass lies inside the
// next, until a pass after the first removes nothing: then every cyclic neighbourhood is clean.
Contour clean_cyclic(Contour points, bool remove_collinear) {
  for (int pass = 0;; ++pass) {
    const std::size_t before = points.size();
    points = clean_pass(points, remove_collinear);
    while (points.size() >= 2 && points.front() == points.back()) points.pop_back();
    if (points.size() < 3 || (pass > 0 && points.size() == before)) return points;
    std::rotate(points.begin(), points.begin() + static_cast<long>(points.size() / 2),
                points.end());
  }
}

long long area2(const Contour& c) {
  long long a = 0;
  for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++) {
    a += static_cast<long long>(c[j].x) * c[i].y - static_cast<long long>(c[i].x) * c[j].y;
  }
  return a;
}

// A pixel the contour visits twice (a bridge one pixel wide, or two parts touching diagonally)
// splits it into loops that share a vertex, which no simple polygon can. Cut off each loop as its
// end is reached (a stack, so O(n log n) even for a checkerboard) and keep the largest.
Contour without_pinches(const Contour& contour) {
  Contour stack, best;
  long long best_area = -1;
  std::map<std::pair<int, int>, std::size_t> position;  // of each point on the stack
  const auto key = [](const cv::Point& p) { return std::pair{p.x, p.y}; };
  const auto consider = [&](Contour loop) {
    const long long area = std::abs(area2(loop));
    if (area > best_area) {
      best_area = area;
      best = std::move(loop);
    }
  };
  for (const cv::Point& p : contour) {
    const auto it = position.find(key(p));
    if (it == position.end()) {
      position.emplace(key(p), stack.size());
      stack.push_back(p);
      continue;
    }
    const auto start = static_cast<long>(it->second);
    consider(Contour(stack.begin() + start, stack.end()));
    for (auto k = stack.begin() + start + 1; k != stack.end(); ++k) position.erase(key(*k));
    stack.erase(stack.begin() + start + 1, stack.end());
  }
  consider(stack);
  return clean_cyclic(best, false);
}

int orientation(const cv::Point& a, const cv::Point& b, const cv::Point& c) {
  const long long v = cross(a, b, c);
  return (v > 0) - (v < 0);
}

bool on_segment(const cv::Point& a, const cv::Point& b, const cv::Point& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_meet(const cv::Point& a, const cv::Point& b, const cv::Point& c, const cv::Point& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

// Exact O(n^2) test that no two non-adjacent edges meet (integer coordinates); the cleaned
// contours it sees after simplification have a few hundred vertices.
bool is_simple(const Contour& c) {
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (segments_meet(c[i], c[i + 1], c[j], c[(j + 1) % n])) return false;
    }
  }
  return true;
}

// Douglas-Peucker can cut across a narrow part; halve the tolerance until the result is simple.
// Below a quarter pixel it keeps the (simple, pinch-free) traced contour.
Contour simplified(const Contour& traced, double tolerance) {
  for (; tolerance >= 0.25; tolerance /= 2) {
    Contour c;
    cv::approxPolyDP(traced, c, tolerance, true);
    c = clean_cyclic(c, true);
    if (c.size() >= 3 && is_simple(c)) return c;
  }
  return clean_cyclic(traced, true);
}

const Contour& largest_contour(const std::vector<Contour>& contours) {
  std::size_t best = 0;
  double best_area = -1.0;
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const double area = cv::contourArea(contours[i]);
    if (area > best_area || (area == best_area && contours[i].size() > contours[best].size())) {
      best = i;
      best_area = area;
    }
  }
  return contours[best];
}

GreyImage decode_image(const std::string& bytes, const std::string& path) {
  if (bytes.compare(0, 4, "GIF8") == 0) return decode_gif(bytes, path);
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1,
                        const_cast<char*>(bytes.data()));
  const cv::Mat grey = bytes.empty() ? cv::Mat() : cv::imdecode(encoded, cv::IMREAD_GRAYSCALE);
  if (grey.empty()) throw FormatError(path, "cannot decode image");
  GreyImage image;
  image.width = grey.cols;
  image.height = grey.rows;
  image.pixels.resize(grey.total());
  for (int y = 0; y < grey.rows; ++y) {
    std::copy_n(grey.ptr<std::uint8_t>(y), grey.cols, image.pixels.data() + y * grey.cols);
  }
  return image;
}

}  // namespace

Points2 trace_silhouette(const GreyImage& image, const SilhouetteOptions& options,
                         const std::string& name) {
  if (!(options.simplify_tolerance >= 0.0)) {
    throw InvalidInput("silhouette simplify tolerance must be >= 0");
  }
  if (options.threshold < 0 || options.threshold > 255) {
    throw InvalidInput("silhouette threshold must be in 0..255");
  }
  if (image.width <= 0 || image.height <= 0) throw FormatError(name, "empty image");
  if (image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) {
    throw InvalidInput("trace_silhouette: pixel count is not width * height");
  }
  const cv::Mat grey(image.height, image.width, CV_8UC1,
                     const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat mask, padded;
  cv::threshold(grey, mask, options.threshold, 255, cv::THRESH_BINARY);
  // A zero border lets shapes touching the image edge trace like any other.
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  std::vector<Contour> contours;
  cv::findContours(padded, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, cv::Point(-1, -1));
  if (contours.empty()) {
    throw FormatError(name, "no foreground pixel (grey level > " +
                                std::to_string(options.threshold) + ") in the image");
  }
  Contour contour = without_pinches(clean_cyclic(largest_contour(contours), false));
  if (options.simplify_tolerance > 0.0 && contour.size() >= 3) {
    contour = simplified(contour, options.simplify_tolerance);
  }
  if (contour.size() < 3) {
    throw FormatError(name, "largest shape is too thin: its contour has " +
                                std::to_string(contour.size()) + " distinct points");
  }
  if (area2(contour) < 0) std::reverse(contour.begin(), contour.end());
  const auto top_left = std::min_element(contour.begin(), contour.end(), [](auto& a, auto& b) {
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
  std::rotate(contour.begin(), top_left, contour.end());
  Points2 P(static_cast<Eigen::Index>(contour.size()), 2);
  for (std::size_t i = 0; i < contour.size(); ++i) {
    P(static_cast<Eigen::Index>(i), 0) = contour[i].x;
    P(static_cast<Eigen::Index>(i), 1) = contour[i].y;
  }
  return P;
}

PolygonInput read_silhouette(const std::string& path, const SilhouetteOptions& options) {
  const GreyImage image = decode_image(read_text_file(path), path);
  PolygonInput input;
  input.polygon = trace_silhouette(image, options, path);
  input.kind = "image";
  input.image_width = image.width;
  input.image_height = image.height;
  return input;
}

}  // namespace morphkit
