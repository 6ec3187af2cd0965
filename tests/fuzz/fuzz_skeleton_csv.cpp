// SPDX-License-Identifier: GPL-3.0-or-later
// Skeleton CSV reader (formats/skeleton_csv.h), both strict and with allow_nan, row by row.
#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/skeleton_csv.h"
#include "formats/skeleton_csv_stream.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = morphkit::fuzz::input_file(data, size, "skeleton.csv");
  try {
    (void)morphkit::read_skeleton_csv(path);
  } catch (const morphkit::FormatError&) {
  }
  try {
    morphkit::SkeletonCsvReader reader(path, /*allow_nan=*/true);
    morphkit::SkeletonRow row;
    while (reader.next(&row)) {
    }
  } catch (const morphkit::FormatError&) {
  }
  return 0;
}
