// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

namespace morphkit {

/// The name of an input file in messages and reports: `path` itself, or "<stdin>" for "-" (the
/// standard input of every reader and tool).
std::string input_name(const std::string& path);

}  // namespace morphkit
