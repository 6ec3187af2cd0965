// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace morphkit::tools {

/// The one catch ladder of the project: every tool's main() is `return run_tool(...)`.
/// Sets the C locale, creates a CLI::App named `name` with `description`, `--help` and
/// `--version` (which prints "<name> (morphkit) <version>"), lets `setup` add the options, parses,
/// then calls `run`. Every exception is mapped to an ExitCode (tools/common/exit_code.h) and
/// printed as one line on stderr, "<name>: error: <message>", with " (hint: ...)" when there is
/// one; nothing is printed on stdout on error. `--help`/`--version` print on stdout and return 0.
/// @return the exit code for main().
int run_tool(const char* name, const char* description, int argc, char** argv,
             const std::function<void(CLI::App&)>& setup, const std::function<int()>& run);

/// The version string printed by --version: "<name> (morphkit) 0.1.0".
std::string version_string(const char* name);

}  // namespace morphkit::tools
