// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/format_number.h"

#include <charconv>

namespace morphkit {

std::string format_number(double value) {
  if (value == 0.0) return "0";  // also for -0, which JSON readers turn into the integer 0
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

}  // namespace morphkit
