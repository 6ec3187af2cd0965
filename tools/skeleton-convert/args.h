// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// skeleton-convert's command line (docs/man/skeleton-convert.md).
#include <string>

#include <CLI/CLI.hpp>

#include "formats/kinect_recording.h"

namespace morphkit::tools::skeleton_convert {

struct Args {
  std::string input;               ///< IN: the recording ("-" is stdin)
  std::string output = "-";        ///< -o: the skeleton CSV ("-" is stdout)
  KinectRecordingOptions options;  ///< --from, --joint-map, --rate (defaults there)
  int verbosity = 0;
};

/// Adds the options of the command line to `app`, bound to the fields of `a`; the final
/// callback checks the combinations and throws CLI::ValidationError (exit code 2).
void add_args(CLI::App& app, Args& a);

}  // namespace morphkit::tools::skeleton_convert
