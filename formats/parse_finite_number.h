// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

namespace morphkit {

/// Whether `word` is exactly one finite number in std::stod's syntax (nothing before or after
/// it, not inf or nan); if so, its value goes to `value`. The text readers of formats/ share it,
/// each with its own error message.
bool parse_finite_number(const std::string& word, double& value);

}  // namespace morphkit
