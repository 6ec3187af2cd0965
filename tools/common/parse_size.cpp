// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/parse_size.h"

#include <CLI/CLI.hpp>
#include <cstdio>

namespace morphkit::tools {

std::vector<int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || (x != 'x' && x != 'X') ||
      w < 1 || h < 1 || w > 16384 || h > 16384) {
    throw CLI::ValidationError(text, "expected WxH with W and H in 1..16384");
  }
  return {w, h};
}

}  // namespace morphkit::tools
