// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <CLI/CLI.hpp>

namespace morphkit::tools {

/// Adds the common `-v,--verbose` flag: each occurrence adds 1 to `verbosity` (see Log).
CLI::Option* add_verbosity_flag(CLI::App& app, int& verbosity);

}  // namespace morphkit::tools
