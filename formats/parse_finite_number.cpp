// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/parse_finite_number.h"

#include <cmath>
#include <exception>

#include "core/posture/scoped_fp_traps_off.h"

namespace morphkit {

bool parse_finite_number(const std::string& word, double& value) {
  std::size_t used = 0;
  double v = 0;
  // A number beyond the double range ("1e999") is bad input to refuse, not a fault of ours:
  // its overflow must not trap where the tests enable floating-point traps.
  const ScopedFpTrapsOff no_traps;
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
