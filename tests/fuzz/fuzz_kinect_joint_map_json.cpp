// SPDX-License-Identifier: GPL-3.0-or-later
// Kinect joint map JSON reader (formats/json_kinect_joint_map.h).
#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/json_kinect_joint_map.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = morphkit::fuzz::input_file(data, size, "map.json");
  try {
    (void)morphkit::read_kinect_joint_map_json(path);
  } catch (const morphkit::FormatError&) {
  } catch (const morphkit::InvalidInput&) {
  }
  return 0;
}
