// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/geometry/polygon_with_holes.h"

namespace morphkit {

/// How to turn a silhouette image into a polygon.
struct SilhouetteOptions {
  /// Douglas-Peucker tolerance in pixels for simplifying the traced contour (0 keeps every
  /// boundary pixel centre of the contour). Default 1.0.
  double simplify_tolerance = 1.0;
  /// Grey level above which a pixel is inside the shape (white shape on black). Default 127.
  int threshold = 127;
  /// Holes and further parts whose traced polygon (through boundary pixel centres) encloses less
  /// than this many square pixels are ignored, each named in PolygonInput::notes. Default 8
  /// (a hole of about 2 by 2 pixels or less).
  double min_area = 8.0;
};

/// A polygon read from a file, with where it came from.
struct PolygonInput {
  Points2 polygon;  ///< #P by 2, in the file's order (JSON), or for images in the pixel
                    ///< frame (x right, y down, pixel centres at integers, origin at the
                    ///< top-left pixel's centre) with signed_area2() > 0 on those numbers
  std::vector<Points2> holes;  ///< one loop per hole: JSON in file order; images clockwise in
                               ///< the raw numbers (opposite to `polygon`), sorted by top-most
                               ///< then left-most vertex, each starting there
  /// Further parts (part 0 is `polygon` and `holes`): JSON version 3 "components" after the
  /// first, in file order; images every part of at least min_area besides the largest, sorted
  /// by top-most, then left-most vertex, oriented like `polygon` and `holes`
  std::vector<PolygonWithHoles> more_parts;
  /// What was ignored, one line each, for the caller to print (always, not only with -v):
  /// images: holes and parts below min_area.
  std::vector<std::string> notes;
  std::string kind;      ///< "json" or "image"
  int image_width = 0;   ///< for images: width in pixels
  int image_height = 0;  ///< for images: height in pixels
};

/// Largest image file read_polygon() reads (the decoded size has its own limits, see
/// formats/silhouette.h; JSON files are limited by kMaxPolygonJsonBytes).
constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t{256} << 20;

/// Reads a polygon from a JSON file (`{"polygon": [[x, y], ...], "holes": [...]}` or several
/// "components", see docs/formats.md) or from a silhouette image (.png, .gif, .pgm, .bmp...):
/// every outer contour of the thresholded mask of at least min_area, with its holes
/// (read_silhouette()).
/// The format is chosen by extension; "-" reads JSON from stdin.
/// @throws FormatError naming the file and the problem (missing, not JSON, wrong field types,
///   empty image, no shape in the image, a file over the size limits, ...). Geometric validity is
///   NOT checked here (see validate_polygon()).
PolygonInput read_polygon(const std::string& path, const SilhouetteOptions& options = {});

}  // namespace morphkit
