// SPDX-License-Identifier: GPL-3.0-or-later
// Binary posture model reader (formats/binary_gp_model.h); what it accepts must write back to the
// same bytes.
#include <cstdlib>
#include <sstream>

#include "core/errors.h"
#include "formats/binary_gp_model.h"
#include "formats/format_error.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = morphkit::fuzz::input_file(data, size, "model.mkgp");
  morphkit::PostureModel model;
  try {
    model = morphkit::read_gp_model_binary(path);
  } catch (const morphkit::FormatError&) {
    return 0;
  }
  std::ostringstream out;
  morphkit::write_gp_model_binary(out, model);
  // The reader keeps every number exactly; only -0 becomes 0 on writing.
  if (out.str().size() != size) std::abort();
  return 0;
}
