// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "core/triangulation/mesh_evaluation.h"

namespace morphkit {

/// How to draw a histogram.
struct HistogramPictureOptions {
  int width = 640;      ///< picture width in pixels (200..8192). Default 640.
  int height = 400;     ///< picture height in pixels (150..8192). Default 400.
  std::string title;    ///< one line above the bars ("" = none)
  std::string x_label;  ///< below the axis, e.g. "edge deformation E"
};

/// Writes a PNG bar chart of `d.counts` (bin i spans [i w, (i + 1) w), w = d.bin_width), as
/// percentages of the total, with the axis range, mean and p90 marked (thesis Fig. 3.8).
/// Atomic (temporary file + rename). @throws OutputError if it cannot be written.
/// @throws InvalidInput for a size out of range or a histogram without bins.
void write_histogram_picture(const std::string& path, const Distribution& d,
                             const HistogramPictureOptions& options = {});

}  // namespace morphkit
