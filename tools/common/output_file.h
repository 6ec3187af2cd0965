// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <CLI/CLI.hpp>

namespace morphkit::tools {

/// Validator for output file arguments: accepts "-" (stdout), a new file, or an existing regular
/// file. An existing non-regular file (/dev/null, a FIFO, a folder) throws OutputError (exit code
/// 4): outputs are written to a temporary file renamed into place, which would replace a device
/// node instead of writing to it.
CLI::Validator output_file();

}  // namespace morphkit::tools
