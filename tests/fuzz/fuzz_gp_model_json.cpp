// SPDX-License-Identifier: GPL-3.0-or-later
// Posture model reader (formats/json_gp_model.h); what it accepts must write back.
#include <sstream>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/json_gp_model.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = morphkit::fuzz::input_file(data, size, "model.json");
  morphkit::PostureModel model;
  try {
    model = morphkit::read_gp_model_json(path);
  } catch (const morphkit::FormatError&) {
    return 0;
  }
  std::ostringstream out;
  morphkit::write_gp_model_json(out, model);
  return 0;
}
