// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/validate_polygon.h"

#include "core/errors.h"
#include "core/geometry/polygon_problem.h"

namespace morphkit {

void validate_polygon(const Points2& P, const std::string& name) {
  if (const std::optional<std::string> problem = polygon_problem(P)) {
    throw InvalidInput(name + ": " + *problem);
  }
}

}  // namespace morphkit
