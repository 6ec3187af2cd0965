// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/require_one_dash.h"

#include <catch2/catch.hpp>

#include <CLI/CLI.hpp>

using morphkit::tools::Dash;
using morphkit::tools::require_one_dash;

TEST_CASE("require_one_dash: one - or none passes, two or more are a usage error") {
  CHECK_NOTHROW(require_one_dash(Dash::stdout_output, "-o, --report", {}));
  CHECK_NOTHROW(require_one_dash(Dash::stdout_output, "-o, --report", {"-", ""}));
  CHECK_NOTHROW(require_one_dash(Dash::stdin_input, "A, B", {"a.json", "b.json", "-"}));
  CHECK_THROWS_AS(require_one_dash(Dash::stdin_input, "A, B", {"-", "x", "-"}),
                  CLI::ValidationError);
  CHECK_THROWS_WITH(require_one_dash(Dash::stdout_output, "-o, --report", {"-", "-"}),
                    "-o, --report: at most one of them can be - (stdout)");
  CHECK_THROWS_WITH(require_one_dash(Dash::stdin_input, "A, B", {"-", "-", "-"}),
                    "A, B: at most one of them can be - (stdin)");
  // A file named like a dash is not stdin.
  CHECK_NOTHROW(require_one_dash(Dash::stdin_input, "A, B", {"./-", "-"}));
}
