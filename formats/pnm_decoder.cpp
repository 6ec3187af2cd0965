// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/pnm_decoder.h"

#include <cctype>

#include "formats/format_error.h"

namespace morphkit {
namespace {

class PnmReader {
public:
  PnmReader(const std::string& bytes, const std::string& name) : b_(bytes), name_(name) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw FormatError(name_, "cannot decode image (PNM: " + what + ")");
  }

  // A decimal number after whitespace and # comments (header fields and ASCII samples).
  unsigned long number(const char* what) {
    for (;;) {
      while (at_ < b_.size() && std::isspace(static_cast<unsigned char>(b_[at_]))) ++at_;
      if (at_ < b_.size() && b_[at_] == '#') {
        while (at_ < b_.size() && b_[at_] != '\n') ++at_;
      } else {
        break;
      }
    }
    if (at_ >= b_.size() || !std::isdigit(static_cast<unsigned char>(b_[at_]))) {
      fail(std::string("expected ") + what);
    }
    unsigned long v = 0;
    for (; at_ < b_.size() && std::isdigit(static_cast<unsigned char>(b_[at_])); ++at_) {
      if (v > 100000000UL) fail(std::string(what) + " too large");
      v = v * 10 + static_cast<unsigned>(b_[at_] - '0');
    }
    return v;
  }

  // P1's samples are single digits that need no separator.
  unsigned bit() {
    while (at_ < b_.size() &&
           (std::isspace(static_cast<unsigned char>(b_[at_])) || b_[at_] == '#')) {
      if (b_[at_] == '#') {
        while (at_ < b_.size() && b_[at_] != '\n') ++at_;
      } else {
        ++at_;
      }
    }
    if (at_ >= b_.size() || (b_[at_] != '0' && b_[at_] != '1')) fail("truncated or bad PBM data");
    return static_cast<unsigned>(b_[at_++] - '0');
  }

  // The single whitespace byte between the header and binary data.
  void end_of_header() {
    if (at_ >= b_.size() || !std::isspace(static_cast<unsigned char>(b_[at_]))) {
      fail("no whitespace after the header");
    }
    ++at_;
  }

  unsigned byte() {
    if (at_ >= b_.size()) fail("truncated data");
    return static_cast<unsigned char>(b_[at_++]);
  }

  void need(std::size_t n) const {
    if (b_.size() - at_ < n) fail("truncated data");
  }

private:
  const std::string& b_;
  const std::string& name_;
  std::size_t at_ = 2;
};

}  // namespace

DecodedImage decode_pnm(const std::string& bytes, const std::string& name, ImageMode mode) {
  if (bytes.size() < 3 || bytes[0] != 'P' || bytes[1] < '1' || bytes[1] > '6') {
    throw FormatError(name, "cannot decode image (not a PNM file)");
  }
  const int kind = bytes[1] - '0';
  PnmReader in(bytes, name);
  const unsigned long width = in.number("a width"), height = in.number("a height");
  const bool bitmap = kind == 1 || kind == 4, ascii = kind <= 3;
  const unsigned long maxval = bitmap ? 1 : in.number("a maxval");
  if (width == 0 || height == 0) in.fail("zero width or height");
  if (maxval == 0 || maxval > 65535) in.fail("maxval not in 1..65535");
  if (static_cast<long long>(width) * static_cast<long long>(height) > kMaxDecodedPixels) {
    throw FormatError(name, "image of " + std::to_string(width) + " by " + std::to_string(height) +
                                " pixels is too large to decode");
  }
  if (!ascii) in.end_of_header();
  const int samples = kind == 3 || kind == 6 ? 3 : 1;
  DecodedImage image;
  image.width = static_cast<int>(width), image.height = static_cast<int>(height);
  image.channels = mode == ImageMode::kGrey ? 1 : samples;
  image.pixels.resize(static_cast<std::size_t>(width) * height * image.channels);
  const std::size_t sample_bytes = maxval > 255 ? 2 : 1;
  if (kind == 4) {
    in.need((width + 7) / 8 * height);
  } else if (!ascii) {
    in.need(static_cast<std::size_t>(width) * height * samples * sample_bytes);
  }
  const auto sample = [&]() -> unsigned {
    unsigned long v;
    if (ascii) {
      v = in.number("a sample");
    } else {
      v = in.byte();
      if (sample_bytes == 2) v = v << 8 | in.byte();
    }
    if (v > maxval) in.fail("sample above maxval");
    return static_cast<unsigned>(v * 255 / maxval);
  };
  std::uint8_t* out = image.pixels.data();
  for (unsigned long y = 0; y < height; ++y) {
    unsigned bits = 0;
    for (unsigned long x = 0; x < width; ++x) {
      if (kind == 1) {
        *out++ = in.bit() ? 0 : 255;
      } else if (kind == 4) {
        if (x % 8 == 0) bits = in.byte();
        *out++ = (bits >> (7 - x % 8) & 1) ? 0 : 255;
      } else if (samples == 1) {
        *out++ = static_cast<std::uint8_t>(sample());
      } else {
        const unsigned r = sample(), g = sample(), b = sample();
        if (image.channels == 1) {
          *out++ = rgb_to_grey(static_cast<int>(r), static_cast<int>(g), static_cast<int>(b));
        } else {
          *out++ = static_cast<std::uint8_t>(r), *out++ = static_cast<std::uint8_t>(g);
          *out++ = static_cast<std::uint8_t>(b);
        }
      }
    }
  }
  return image;
}

}  // namespace morphkit
