// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <CLI/CLI.hpp>

namespace morphkit::tools {

/// Validator for output file arguments: accepts "-" (stdout), a new or existing file, or a device
/// or FIFO (written directly, see write_file_atomically()). A folder throws OutputError (exit 4).
CLI::Validator output_file();

}  // namespace morphkit::tools
