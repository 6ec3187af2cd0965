// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools {

CLI::Option* add_verbosity_flag(CLI::App& app, int& verbosity) {
  return app.add_flag("-v,--verbose", verbosity,
                      "Explain the steps on stderr (with a progress bar on a terminal); repeat "
                      "(-vv) for more detail");
}

}  // namespace morphkit::tools
