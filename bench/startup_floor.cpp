// SPDX-License-Identifier: GPL-3.0-or-later
// The start-up floor for bench/startup.py: a program that does nothing. Built twice: startup_floor
// (the C++ runtime only) and startup_floor_opencv (also linked to OpenCV's core and imgproc, which
// the tools drawing pictures or tracing silhouettes load), so the benchmark shows what loading
// OpenCV costs by itself.
#ifdef MORPHKIT_FLOOR_OPENCV
#include <opencv2/imgproc.hpp>
#endif

int main(int argc, char**) {
#ifdef MORPHKIT_FLOOR_OPENCV
  if (argc > 1000) {  // never true: a reference, so that --as-needed keeps the libraries
    cv::Mat m(1, 1, CV_8UC1);
    cv::threshold(m, m, 0, 255, cv::THRESH_BINARY);
  }
#endif
  return argc > 1000;
}
