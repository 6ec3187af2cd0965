// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration-skeleton JSON reader (formats/json_calibration_skeleton.h); what it accepts must
// write back.
#include <sstream>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/json_calibration_skeleton.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  morphkit::CalibrationSkeleton skeleton;
  try {
    skeleton = morphkit::read_calibration_skeleton_json(in, "fuzz.json");
  } catch (const morphkit::FormatError&) {
    return 0;
  }
  // The reader promises all 20 finite joints, so the writer must accept the result.
  std::ostringstream out;
  morphkit::write_calibration_skeleton_json(out, skeleton);
  return 0;
}
