// SPDX-License-Identifier: GPL-3.0-or-later
// BVH reader (formats/bvh.h) with the built-in joint maps.
#include "core/errors.h"
#include "formats/bvh.h"
#include "formats/format_error.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = morphkit::fuzz::input_file(data, size, "motion.bvh");
  try {
    (void)morphkit::read_bvh_skeletons(path);
  } catch (const morphkit::FormatError&) {
  } catch (const morphkit::InvalidInput&) {
  }
  return 0;
}
