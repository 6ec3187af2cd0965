// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/png_image.h"

#include <fcntl.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/gif_decoder.h"
#include "formats/output_file.h"

namespace morphkit {
namespace {

// libpng prints warnings (e.g. "iCCP: known incorrect sRGB profile") straight to stderr, which
// would break the one-line error contract of the tools: silence fd 2 while decoding.
class QuietStderr {
public:
  QuietStderr() : saved_(::dup(2)) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    if (saved_ >= 0) ::dup2(saved_, 2), ::close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

private:
  int saved_;
};

cv::Mat decode_quietly(const std::string& bytes) {
  if (bytes.empty()) return {};
  const cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8UC1,
                        const_cast<char*>(bytes.data()));
  const QuietStderr quiet;
  return cv::imdecode(encoded, cv::IMREAD_UNCHANGED);
}

}  // namespace

RgbaImage read_rgba_image(const std::string& path) {
  const std::string bytes = read_text_file(path);
  const std::string name = path == "-" ? "<stdin>" : path;
  RgbaImage image;
  if (bytes.compare(0, 4, "GIF8") == 0) {
    const GreyImage grey = decode_gif(bytes, name);
    image = RgbaImage(grey.width, grey.height);
    for (std::size_t i = 0; i < grey.pixels.size(); ++i) {
      const std::uint8_t v = grey.pixels[i];
      image.pixels[4 * i] = image.pixels[4 * i + 1] = image.pixels[4 * i + 2] = v;
      image.pixels[4 * i + 3] = 255;
    }
    return image;
  }
  cv::Mat decoded = decode_quietly(bytes);
  if (decoded.empty()) throw FormatError(name, "cannot decode image");
  if (decoded.depth() == CV_16U) decoded.convertTo(decoded, CV_8U, 1.0 / 257);
  if (decoded.depth() != CV_8U) throw FormatError(name, "unsupported pixel type (not 8 or 16 bit)");
  cv::Mat rgba;
  switch (decoded.channels()) {
    case 1:
      cv::cvtColor(decoded, rgba, cv::COLOR_GRAY2RGBA);
      break;
    case 3:
      cv::cvtColor(decoded, rgba, cv::COLOR_BGR2RGBA);
      break;
    case 4:
      cv::cvtColor(decoded, rgba, cv::COLOR_BGRA2RGBA);
      break;
    default:
      throw FormatError(name, "unsupported number of channels");
  }
  image.width = rgba.cols, image.height = rgba.rows;
  image.pixels.resize(4 * rgba.total());
  for (int y = 0; y < rgba.rows; ++y) {
    std::copy_n(rgba.ptr<std::uint8_t>(y), 4 * rgba.cols, image.pixels.data() + 4 * y * rgba.cols);
  }
  return image;
}

std::string encode_png(const RgbaImage& image, int compression) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() != 4 * static_cast<std::size_t>(image.width) * image.height) {
    throw InvalidInput("encode_png: empty image or pixel count not 4 * width * height");
  }
  if (compression < 0 || compression > 9) throw InvalidInput("encode_png: level must be 0..9");
  const cv::Mat rgba(image.height, image.width, CV_8UC4,
                     const_cast<std::uint8_t*>(image.pixels.data()));
  cv::Mat bgra;
  cv::cvtColor(rgba, bgra, cv::COLOR_RGBA2BGRA);
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgra, png,
                    {cv::IMWRITE_PNG_COMPRESSION, compression, cv::IMWRITE_PNG_STRATEGY,
                     cv::IMWRITE_PNG_STRATEGY_RLE})) {
    throw InvalidInput("encode_png: OpenCV could not encode the image");
  }
  return std::string(png.begin(), png.end());
}

void write_png(const std::string& path, const RgbaImage& image, int compression) {
  write_bytes_atomically(path, encode_png(image, compression));
}

}  // namespace morphkit
