// SPDX-License-Identifier: GPL-3.0-or-later
// Polygon JSON reader (formats/json_polygon.h) and validate_polygon() on what it returns.
#include <sstream>

#include "core/errors.h"
#include "core/geometry/validate_polygon.h"
#include "formats/format_error.h"
#include "formats/json_polygon.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const morphkit::Points2 P = morphkit::read_polygon_json(in, "fuzz.json");
    morphkit::validate_polygon(P, "fuzz");
  } catch (const morphkit::FormatError&) {
  } catch (const morphkit::InvalidInput&) {
  }
  return 0;
}
