// SPDX-License-Identifier: GPL-3.0-or-later
// V3D text export reader (formats/v3d.h) with the built-in UMONS joint map.
#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/v3d.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = morphkit::fuzz::input_file(data, size, "motion.v3d");
  try {
    (void)morphkit::read_v3d_skeletons(path);
  } catch (const morphkit::FormatError&) {
  } catch (const morphkit::InvalidInput&) {
  }
  return 0;
}
