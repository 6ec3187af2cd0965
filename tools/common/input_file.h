// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <CLI/CLI.hpp>

namespace morphkit::tools {

/// Validator for input file arguments: accepts "-" (stdin) or an existing regular file.
/// Unlike CLI::ExistingFile, a missing or unreadable input throws FormatError (exit code 3,
/// "input missing") instead of a usage error, because the command line itself was well formed.
CLI::Validator input_file();

}  // namespace morphkit::tools
