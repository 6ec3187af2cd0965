// SPDX-License-Identifier: GPL-3.0-or-later
// ASF/AMC reader (formats/asf_amc.h): the input up to its first NUL byte is the ASF skeleton, the
// rest the AMC motion (no NUL: both are the whole input).
#include <algorithm>

#include "core/errors.h"
#include "formats/asf_amc.h"
#include "formats/format_error.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::uint8_t* nul = std::find(data, data + size, std::uint8_t{0});
  const std::size_t asf_size = static_cast<std::size_t>(nul - data);
  const std::string asf = morphkit::fuzz::input_file(data, asf_size, "skeleton.asf");
  const std::string amc =
      nul == data + size ? morphkit::fuzz::input_file(data, size, "motion.amc")
                         : morphkit::fuzz::input_file(nul + 1, size - asf_size - 1, "motion.amc");
  try {
    (void)morphkit::read_asf_amc_skeletons(asf, amc);
  } catch (const morphkit::FormatError&) {
  } catch (const morphkit::InvalidInput&) {
  }
  return 0;
}
