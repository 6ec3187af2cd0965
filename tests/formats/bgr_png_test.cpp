// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/bgr_png.h"

#include <catch2/catch.hpp>

#include "core/errors.h"
#include "formats/image_test_support.h"
#include "formats/png_decoder.h"

using namespace morphkit;

namespace {

DecodedImage decoded(const cv::Mat& picture) {
  return decode_png(encode_bgr_png(picture), "picture.png", ImageMode::kNative);
}

}  // namespace

TEST_CASE("bgr png: an OpenCV BGR picture decodes to the same colours as RGB", "[formats][png]") {
  cv::Mat picture(2, 3, CV_8UC3, cv::Scalar(255, 255, 255));
  picture.at<cv::Vec3b>(0, 0) = {255, 0, 0};  // blue
  picture.at<cv::Vec3b>(0, 2) = {0, 0, 255};  // red
  picture.at<cv::Vec3b>(1, 1) = {10, 20, 30};
  const DecodedImage image = decoded(picture);
  REQUIRE((image.width == 3 && image.height == 2 && image.channels == 3));
  CHECK(test::pixel(image, 0, 0) == std::vector<int>{0, 0, 255});
  CHECK(test::pixel(image, 2, 0) == std::vector<int>{255, 0, 0});
  CHECK(test::pixel(image, 1, 1) == std::vector<int>{30, 20, 10});
  CHECK(test::pixel(image, 1, 0) == std::vector<int>{255, 255, 255});
}

TEST_CASE("bgr png: grey and BGRA pictures, random pixels, exact", "[formats][png]") {
  cv::setRNGSeed(31);
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4}) {
    cv::Mat picture(17, 23, type);
    cv::randu(picture, 0, 256);
    const DecodedImage image = decoded(picture);
    REQUIRE(image.channels == picture.channels());
    bool same = true;
    for (int y = 0; y < picture.rows; ++y)
      for (int x = 0; x < picture.cols; ++x) {
        const std::vector<int> p = test::pixel(image, x, y);
        const std::uint8_t* q = picture.ptr<std::uint8_t>(y) + x * picture.channels();
        for (int c = 0; c < picture.channels(); ++c) {
          const int k = picture.channels() >= 3 && c < 3 ? 2 - c : c;  // B, G, R -> R, G, B
          same &= p[c] == q[k];
        }
      }
    CHECK(same);
  }
}

TEST_CASE("bgr png: a region of a larger picture uses its own rows only", "[formats][png]") {
  cv::Mat big(10, 10, CV_8UC3, cv::Scalar(0, 0, 0));
  big(cv::Rect(2, 3, 4, 5)).setTo(cv::Scalar(1, 2, 3));
  const cv::Mat region = big(cv::Rect(2, 3, 4, 5));
  REQUIRE_FALSE(region.isContinuous());
  const DecodedImage image = decoded(region);
  REQUIRE((image.width == 4 && image.height == 5));
  std::vector<std::uint8_t> expected;
  for (int i = 0; i < 20; ++i) expected.insert(expected.end(), {3, 2, 1});
  CHECK(image.pixels == expected);
}

TEST_CASE("bgr png: cv::imencode's settings: Sub filter on every row, deterministic",
          "[formats][png]") {
  cv::Mat picture(6, 8, CV_8UC3);
  cv::randu(picture, 0, 256);
  const std::string png = encode_bgr_png(picture);
  CHECK(test::png_row_filters(png, 8 * 3) == std::vector<int>(6, 1));
  CHECK(encode_bgr_png(picture) == png);
}

TEST_CASE("bgr png: empty pictures and other types are InvalidInput", "[formats][png]") {
  CHECK_THROWS_WITH(encode_bgr_png(cv::Mat()), "encode_bgr_png: not an 8-bit picture");
  CHECK_THROWS_AS(encode_bgr_png(cv::Mat(4, 4, CV_16UC3, cv::Scalar(0))), InvalidInput);
  CHECK_THROWS_AS(encode_bgr_png(cv::Mat(4, 4, CV_32FC1, cv::Scalar(0))), InvalidInput);
  CHECK_THROWS_AS(encode_bgr_png(cv::Mat(4, 4, CV_8UC2, cv::Scalar(0))), InvalidInput);
  const int sizes[] = {2, 2, 2};
  CHECK_THROWS_AS(encode_bgr_png(cv::Mat(3, sizes, CV_8UC1, cv::Scalar(0))), InvalidInput);
}
