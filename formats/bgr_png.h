// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <opencv2/core.hpp>
#include <string>

namespace morphkit {

/// The PNG bytes of an 8-bit OpenCV picture (CV_8UC1 grey, CV_8UC3 BGR or CV_8UC4 BGRA), as
/// cv::imencode(".png", picture) gave them (encode_png_pixels() with compression -1: level 1, Sub
/// filter, run-length strategy). Used by the drawn pictures (mesh, rotation, histogram, chart).
/// @throws InvalidInput for an empty picture or another type.
std::string encode_bgr_png(const cv::Mat& picture);

}  // namespace morphkit
