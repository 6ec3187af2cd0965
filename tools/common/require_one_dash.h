// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

namespace morphkit::tools {

/// What "-" stands for in a list of file arguments.
enum class Dash { stdin_input, stdout_output };

/// The command-line rule of every tool: at most one input can be "-" (there is one standard
/// input) and at most one output can be "-" (two files on stdout could not be told apart).
/// @param options  the options the files come from, as the message names them ("-o, --report").
/// @param paths    their values ("" for an option not given).
/// @throws CLI::ValidationError (exit code 2) "<options>: at most one of them can be - (stdin)",
///   or "(stdout)", when two or more of `paths` are "-".
void require_one_dash(Dash dash, const std::string& options, const std::vector<std::string>& paths);

}  // namespace morphkit::tools
