// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The exit codes shared by every morphkit tool (README.md, docs/man/*.md "EXIT STATUS").
///
// clang-format off
/// | code | meaning                                      | raised by                             |
/// |------|----------------------------------------------|---------------------------------------|
/// | 0    | success, also `--help` and `--version`       |                                       |
/// | 1    | processing failed                            | SolverError, any other std::exception |
/// | 2    | usage error (bad or missing arguments)       | CLI::ParseError                       |
/// | 3    | an input is missing, unreadable or malformed | FormatError, InvalidInput             |
/// | 4    | an output could not be written               | OutputError                           |
// clang-format on

namespace morphkit::tools {

enum ExitCode : int {
  kExitOk = 0,
  kExitFailed = 1,
  kExitUsage = 2,
  kExitBadInput = 3,
  kExitOutput = 4,
};

}  // namespace morphkit::tools
