// SPDX-License-Identifier: GPL-3.0-or-later
// Morph-frames JSON reader (formats/json_morph_frames.h); what it accepts must write back.
#include <sstream>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/json_morph_frames.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  morphkit::MorphFrames frames;
  try {
    frames = morphkit::read_morph_frames_json(in, "fuzz.json");
  } catch (const morphkit::FormatError&) {
    return 0;
  }
  // The reader promises counts, ranges and finiteness, so the writer must accept the result.
  std::ostringstream out;
  morphkit::write_morph_frames_json(out, frames);
  return 0;
}
