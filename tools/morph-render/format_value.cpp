// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/morph-render/format_value.h"

#include <cstdio>

namespace morphkit::tools::morph_render {

std::string format_value(const char* f, double v) {
  char text[64];
  std::snprintf(text, sizeof text, f, v);
  return text;
}

}  // namespace morphkit::tools::morph_render
