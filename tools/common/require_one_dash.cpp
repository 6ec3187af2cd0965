// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/require_one_dash.h"

#include <algorithm>

#include <CLI/CLI.hpp>

namespace morphkit::tools {

void require_one_dash(Dash dash, const std::string& options,
                      const std::vector<std::string>& paths) {
  if (std::count(paths.begin(), paths.end(), "-") > 1) {
    throw CLI::ValidationError(options, dash == Dash::stdin_input
                                            ? "at most one of them can be - (stdin)"
                                            : "at most one of them can be - (stdout)");
  }
}

}  // namespace morphkit::tools
