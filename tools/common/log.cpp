// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/log.h"

#include <unistd.h>

#include <iostream>
#include <utility>

namespace morphkit::tools {

Log::Log(std::string tool, int verbosity)
    : Log(std::move(tool), verbosity, std::cerr, isatty(STDERR_FILENO) == 1) {}

Log::Log(std::string tool, int verbosity, std::ostream& err, bool is_tty)
    : tool_(std::move(tool)), verbosity_(verbosity), err_(&err), is_tty_(is_tty) {}

void Log::info(const std::string& message) const {
  if (verbosity_ >= 1) *err_ << tool_ << ": " << message << '\n' << std::flush;
}

void Log::warn(const std::string& message) const {
  *err_ << tool_ << ": warning: " << message << '\n' << std::flush;
}

void Log::detail(const std::string& message) const {
  if (verbosity_ >= 2) *err_ << tool_ << ": " << message << '\n' << std::flush;
}

}  // namespace morphkit::tools
