// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

namespace morphkit {

/// One curve: y[i] is drawn at x = i (frame index).
struct LineSeries {
  std::string label;      ///< legend entry
  std::vector<double> y;  ///< finite values
  bool dashed = false;    ///< drawn as dots (a reference such as the truth)
  int colour = -1;        ///< palette index; -1 = the series' own index
};

struct LineChartOptions {
  int width = 900;      ///< pixels (200..8192)
  int height = 420;     ///< pixels (150..8192)
  std::string title;    ///< one line above the plot ("" = none)
  std::string x_label;  ///< e.g. "frame"
  std::string y_label;  ///< e.g. "error (cm)"
};

/// Writes a PNG line chart of several series on shared axes (thesis Figs. 5.8, 5.9): the y range
/// spans every value, the x range the longest series; colours follow the series order, with a
/// legend. Atomic (temporary file + rename).
/// @throws InvalidInput for a size out of range, no series, an empty or non-finite series.
/// @throws OutputError if it cannot be written.
void write_line_chart_picture(const std::string& path, const std::vector<LineSeries>& series,
                              const LineChartOptions& options = {});

}  // namespace morphkit
