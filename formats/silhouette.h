// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

#include "formats/grey_image.h"
#include "formats/read_polygon.h"

namespace morphkit {

/// Traces the silhouette polygon of a grey image: pixels with grey level > options.threshold form
/// the mask; the outer contour of largest area is traced through boundary pixel centres
/// (cv::findContours, RETR_EXTERNAL, CHAIN_APPROX_NONE) and cleaned so that it is a simple polygon:
/// no repeated consecutive vertex, no zero-width spike (a 1-pixel-wide hair), and where the contour
/// visits a pixel twice (a 1-pixel bridge, or parts touching diagonally) only the larger of the two
/// loops is kept. It is then simplified by Douglas-Peucker with options.simplify_tolerance (0 keeps
/// every pixel centre), dropping vertices collinear with their neighbours; should that make the
/// polygon self-intersect, the tolerance is halved until it does not (below 1/4 pixel only the
/// collinear vertices are dropped).
/// @return #P by 2 integer pixel coordinates (x right, y down, origin at the centre of the top-left
///   pixel), ordered so that signed_area2() computed on these raw (x, y) numbers is POSITIVE
///   (counter-clockwise in the mathematical sense; it looks clockwise on a y-down screen),
///   starting at the top-most, then left-most vertex.
/// @param name  file name used in error messages.
/// @param holes  when not null, receives the holes of that largest part (cv::findContours with
///   RETR_CCOMP: the inner contours of its outer contour), each traced through the centres of the
///   shape's pixels around the hole and cleaned the same way, clockwise in the raw numbers
///   (signed_area2() < 0), starting at its top-most, then left-most vertex, sorted by that vertex
///   (y, then x). Holes whose traced contour encloses less than options.min_area square pixels
///   are ignored. With holes the outer loop and the holes are simplified with one tolerance,
///   halved until the whole shape is valid (polygon_with_holes_problem()), down to only dropping
///   collinear vertices (a wall one pixel thick may still leave a hole touching the outer loop:
///   the caller's validation reports it). When null, holes are not traced (the shape is filled).
/// @param notes  when holes is not null: one line per ignored part or hole (area, top-left
///   point, why), for the caller to print.
/// @param more_parts  when not null (with holes not null): receives every further part (top-level
///   contour of RETR_CCOMP besides the largest, islands inside holes included) enclosing at least
///   options.min_area square pixels, each with its holes, traced, cleaned and simplified like
///   the largest (one tolerance per part, halved until that part is valid; the caller checks the
///   parts together), sorted like the holes by their top-most, then left-most vertex. Smaller
///   parts are named in `notes`. When null, only the largest part is kept (the others noted).
/// @throws FormatError for an empty image, no foreground pixel, or a largest shape that leaves
///   fewer than 3 vertices. @throws InvalidInput for a negative tolerance or minimum area or a
///   threshold not in 0..255.
Points2 trace_silhouette(const GreyImage& image, const SilhouetteOptions& options,
                         const std::string& name, std::vector<Points2>* holes = nullptr,
                         std::vector<std::string>* notes = nullptr,
                         std::vector<PolygonWithHoles>* more_parts = nullptr);

/// Limits on silhouette images (decompression bombs): at most kMaxImageSide pixels a side and
/// kMaxImagePixels in all (8192 x 8192), checked from the header before decoding.
constexpr int kMaxImageSide = 32768;
constexpr long long kMaxImagePixels = 1LL << 26;

/// Reads an image file (PNG, JPEG, GIF, BMP or PNM: decode_image() with ImageMode::kGrey) as grey
/// levels and traces it with trace_silhouette(), holes, further parts and notes included.
/// @throws FormatError if the file is missing, cannot be decoded, is over the size limits above,
///   or holds no usable shape.
PolygonInput read_silhouette(const std::string& path, const SilhouetteOptions& options);

}  // namespace morphkit
