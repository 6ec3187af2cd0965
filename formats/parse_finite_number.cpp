// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/parse_finite_number.h"

#include <cmath>
#include <exception>

namespace morphkit {

bool parse_finite_number(const std::string& word, double& value) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(word, &used);
  } catch (const std::exception&) {
    return false;
  }
  if (word.empty() || used != word.size() || !std::isfinite(v)) return false;
  value = v;
  return true;
}

}  // namespace morphkit
