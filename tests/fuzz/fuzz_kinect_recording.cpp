// SPDX-License-Identifier: GPL-3.0-or-later
// Kinect recording readers (formats/kinect_recording.h): the first input byte picks the format
// (utkinect, msr-action3d, kinect2, azure, by its value modulo 4), the rest is the file.
#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/kinect_recording.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kFormats[] = {"utkinect", "msr-action3d", "kinect2", "azure"};
  morphkit::KinectRecordingOptions options;
  options.from = kFormats[data[0] % 4];
  const std::string path = morphkit::fuzz::input_file(data + 1, size - 1, "recording.txt");
  try {
    (void)morphkit::read_kinect_recording(path, options);
  } catch (const morphkit::FormatError&) {
  } catch (const morphkit::InvalidInput&) {
  }
  return 0;
}
