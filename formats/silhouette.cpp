// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/silhouette.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <locale>
#include <map>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/geometry/polygon_problem.h"
#include "core/geometry/polygon_with_holes_problem.h"
#include "formats/format_error.h"
#include "formats/image_decoder.h"
#include "formats/read_text_file.h"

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

// Exact (integer coordinates are exact doubles); the cleaned contours it sees after
// simplification have a few hundred vertices.
bool is_simple(const Contour& c) {
  Points2 P(static_cast<Eigen::Index>(c.size()), 2);
  for (std::size_t i = 0; i < c.size(); ++i) P.row(static_cast<Eigen::Index>(i)) << c[i].x, c[i].y;
  return !polygon_problem(P);
}

// Douglas-Peucker can cut across a narrow part; halve the tolerance until the result is simple.
// Below a quarter pixel it keeps the (simple, pinch-free) traced contour.
Contour simplified_once(const Contour& traced, double tolerance) {
  if (tolerance <= 0.0) return clean_cyclic(traced, true);
  Contour c;
  cv::approxPolyDP(traced, c, tolerance, true);
  return clean_cyclic(c, true);
}

Contour simplified(const Contour& traced, double tolerance) {
  for (; tolerance >= 0.25; tolerance /= 2) {
    Contour c = simplified_once(traced, tolerance);
    if (c.size() >= 3 && is_simple(c)) return c;
  }
  return simplified_once(traced, 0.0);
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

unsigned long long big_endian(const std::string& b, std::size_t at, int n) {
  unsigned long long v = 0;
  for (int i = 0; i < n; ++i) v = v << 8 | static_cast<unsigned char>(b[at + i]);
  return v;
}

unsigned long long little_endian(const std::string& b, std::size_t at, int n) {
  unsigned long long v = 0;
  for (int i = n - 1; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(b[at + i]);
  return v;
}

// Width and height from the header of a PNG, GIF, BMP, PNM or JPEG file without decoding it, so
// that a decompression bomb (a small file declaring a huge image) is refused before any pixel
// buffer is allocated. {0, 0} when the header is not one of these or too short (the decoder then
// reports it, and the size is checked after decoding).
std::pair<unsigned long long, unsigned long long> header_size(const std::string& b) {
  const std::size_t n = b.size();
  if (n >= 24 && b.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0) {
    return {big_endian(b, 16, 4), big_endian(b, 20, 4)};
  }
  if (n >= 10 && b.compare(0, 4, "GIF8") == 0)
    return {little_endian(b, 6, 2), little_endian(b, 8, 2)};
  if (n >= 26 && b.compare(0, 2, "BM") == 0) {
    // Signed 32-bit fields; a negative height means rows stored top-down.
    const long long w = static_cast<std::int32_t>(little_endian(b, 18, 4));
    const long long h = static_cast<std::int32_t>(little_endian(b, 22, 4));
    return {static_cast<unsigned long long>(std::llabs(w)),
            static_cast<unsigned long long>(std::llabs(h))};
  }
  if (n >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6') {
    unsigned long long v[2] = {0, 0};
    std::size_t i = 2;
    for (unsigned long long& x : v) {
      for (;;) {  // whitespace and # comments
        while (i < n && std::isspace(static_cast<unsigned char>(b[i]))) ++i;
        if (i < n && b[i] == '#') {
          while (i < n && b[i] != '\n') ++i;
        } else {
          break;
        }
      }
      if (i >= n || !std::isdigit(static_cast<unsigned char>(b[i]))) return {0, 0};
      for (; i < n && std::isdigit(static_cast<unsigned char>(b[i])) && x < (1ULL << 40); ++i) {
        x = x * 10 + static_cast<unsigned>(b[i] - '0');
      }
    }
    return {v[0], v[1]};
  }
  if (n >= 4 && static_cast<unsigned char>(b[0]) == 0xFF &&
      static_cast<unsigned char>(b[1]) == 0xD8) {
    for (std::size_t i = 2; i + 9 <= n;) {  // markers up to the first start-of-frame
      if (static_cast<unsigned char>(b[i]) != 0xFF) return {0, 0};
      const unsigned m = static_cast<unsigned char>(b[i + 1]);
      if (m == 0xFF) {
        ++i;
        continue;
      }
      if (m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC) {
        return {big_endian(b, i + 7, 2), big_endian(b, i + 5, 2)};
      }
      i += 2 + big_endian(b, i + 2, 2);
    }
  }
  return {0, 0};
}

void check_image_size(unsigned long long width, unsigned long long height,
                      const std::string& path) {
  if (width > kMaxImageSide || height > kMaxImageSide ||
      width * height > static_cast<unsigned long long>(kMaxImagePixels)) {
    throw FormatError(path, "image of " + std::to_string(width) + " by " + std::to_string(height) +
                                " pixels is over the limit (" + std::to_string(kMaxImageSide) +
                                " pixels a side, " + std::to_string(kMaxImagePixels) + " in all)");
  }
}

GreyImage decode_silhouette_image(const std::string& bytes, const std::string& path) {
  const auto [declared_width, declared_height] = header_size(bytes);
  check_image_size(declared_width, declared_height, path);
  DecodedImage decoded = decode_image(bytes, path, ImageMode::kGrey);
  check_image_size(decoded.width, decoded.height, path);
  GreyImage image;
  image.width = decoded.width;
  image.height = decoded.height;
  image.pixels = std::move(decoded.pixels);
  return image;
}

// Oriented (signed area2 positive, or negative for holes) and started at the top-most, then
// left-most point, as Points2.
Points2 to_points(Contour contour, bool positive) {
  if ((area2(contour) > 0) != positive) std::reverse(contour.begin(), contour.end());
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

std::string area_text(double area) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s << std::fixed << std::setprecision(1) << area;
  return s.str();
}

std::string where(const Contour& c) {
  const auto top_left = std::min_element(
      c.begin(), c.end(), [](auto& a, auto& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  return "(" + std::to_string(top_left->x) + ", " + std::to_string(top_left->y) + ")";
}

// A further part: its outer contour and holes, cleaned like the largest part's.
struct TracedPart {
  Contour outer;
  std::vector<Contour> holes;
};

// The holes of the largest part (RETR_CCOMP: the children of the largest top-level contour),
// cleaned like the outer contour; with `others`, every further part of at least min_area too
// (islands in holes included: RETR_CCOMP puts them at the top level). Every ignored part and
// hole goes to `notes`.
std::vector<Contour> traced_holes(const cv::Mat& padded, double min_area,
                                  std::vector<std::string>* notes,
                                  std::vector<TracedPart>* others = nullptr) {
  std::vector<Contour> all;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(padded, all, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE,
                   cv::Point(-1, -1));
  std::vector<Contour> top;
  std::vector<int> top_index;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (hierarchy[i][3] < 0) {
      top.push_back(all[i]);
      top_index.push_back(static_cast<int>(i));
    }
  }
  if (top.empty()) return {};
  const int chosen = top_index[static_cast<std::size_t>(&largest_contour(top) - top.data())];
  const auto note = [&](const std::string& line) {
    if (notes) notes->push_back(line);
  };
  const auto holes_of = [&](int part) {
    std::vector<Contour> holes;
    for (int i = hierarchy[part][2]; i >= 0; i = hierarchy[i][0]) {
      const double area = cv::contourArea(all[i]);
      Contour hole = without_pinches(clean_cyclic(all[i], false));
      if (area < min_area || hole.size() < 3) {
        note("ignored a hole of " + area_text(area) + " px^2 at " + where(all[i]) +
             " (below the minimum area of " + area_text(min_area) + " px^2)");
        continue;
      }
      holes.push_back(std::move(hole));
    }
    return holes;
  };
  for (const int i : top_index) {
    if (i == chosen) continue;
    const double area = cv::contourArea(all[i]);
    Contour outer = without_pinches(clean_cyclic(all[i], false));
    if (others && area >= min_area && outer.size() >= 3) {
      others->push_back({std::move(outer), holes_of(i)});
      continue;
    }
    note("ignored a part of " + area_text(area) + " px^2 at " + where(all[i]) +
         (area < min_area || others
              ? " (below the minimum area of " + area_text(min_area) + " px^2)"
              : " (only the largest part is kept: several parts are not supported yet)"));
  }
  return holes_of(chosen);
}

// Outer loop and holes simplified with one tolerance, halved until the whole shape is valid
// (below a quarter pixel: only collinear points dropped, which the tool then checks).
PolygonWithHoles simplified_shape(const Contour& outer, const std::vector<Contour>& holes,
                                  double tolerance) {
  for (double t = tolerance;; t = t / 2 >= 0.25 ? t / 2 : 0.0) {
    PolygonWithHoles shape;
    const Contour o = simplified_once(outer, t);
    bool ok = o.size() >= 3;
    if (ok) shape.outer = to_points(o, true);
    for (const Contour& h : holes) {
      const Contour c = simplified_once(h, t);
      ok = ok && c.size() >= 3;
      if (ok) shape.holes.push_back(to_points(c, false));
    }
    if (t == 0.0 || (ok && !polygon_with_holes_problem(shape))) return shape;
  }
}

// Loops sorted by their first (top-most, then left-most) vertex.
bool top_left_first(const Points2& a, const Points2& b) {
  return a(0, 1) != b(0, 1) ? a(0, 1) < b(0, 1) : a(0, 0) < b(0, 0);
}

}  // namespace

Points2 trace_silhouette(const GreyImage& image, const SilhouetteOptions& options,
                         const std::string& name, std::vector<Points2>* holes,
                         std::vector<std::string>* notes,
                         std::vector<PolygonWithHoles>* more_parts) {
  if (!(options.simplify_tolerance >= 0.0)) {
    throw InvalidInput("silhouette simplify tolerance must be >= 0");
  }
  if (options.threshold < 0 || options.threshold > 255) {
    throw InvalidInput("silhouette threshold must be in 0..255");
  }
  if (!(options.min_area >= 0.0)) throw InvalidInput("silhouette minimum area must be >= 0");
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
  const Contour traced = without_pinches(clean_cyclic(largest_contour(contours), false));
  std::vector<TracedPart> others;
  const std::vector<Contour> hole_contours =
      holes ? traced_holes(padded, options.min_area, notes, more_parts ? &others : nullptr)
            : std::vector<Contour>();
  if (more_parts) {
    for (const TracedPart& part : others) {
      PolygonWithHoles shape = simplified_shape(part.outer, part.holes, options.simplify_tolerance);
      std::sort(shape.holes.begin(), shape.holes.end(), top_left_first);
      more_parts->push_back(std::move(shape));
    }
    std::sort(more_parts->begin(), more_parts->end(),
              [](const PolygonWithHoles& a, const PolygonWithHoles& b) {
                return top_left_first(a.outer, b.outer);
              });
  }
  if (!hole_contours.empty() && traced.size() >= 3) {
    PolygonWithHoles shape = simplified_shape(traced, hole_contours, options.simplify_tolerance);
    *holes = std::move(shape.holes);
    std::sort(holes->begin(), holes->end(), top_left_first);
    return shape.outer;
  }
  Contour contour = traced;
  if (options.simplify_tolerance > 0.0 && contour.size() >= 3) {
    contour = simplified(contour, options.simplify_tolerance);
  }
  if (contour.size() < 3) {
    throw FormatError(name, "largest shape is too thin: its contour has " +
                                std::to_string(contour.size()) + " distinct points");
  }
  return to_points(contour, true);
}

PolygonInput read_silhouette(const std::string& path, const SilhouetteOptions& options) {
  const GreyImage image = decode_silhouette_image(read_text_file(path, kMaxImageFileBytes), path);
  PolygonInput input;
  input.polygon =
      trace_silhouette(image, options, path, &input.holes, &input.notes, &input.more_parts);
  input.kind = "image";
  input.image_width = image.width;
  input.image_height = image.height;
  return input;
}

}  // namespace morphkit
