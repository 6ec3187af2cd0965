// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Internal to formats/ writers: locale-independent, deterministic number text.
#include <string>

namespace morphkit {

/// The shortest decimal text that reads back as exactly `value` (at most 17 significant digits),
/// e.g. "0.1", "3", "-2.5e-07", independent of the C locale. Negative zero is written "0".
/// @param value  finite; callers check and report non-finite values themselves.
std::string format_number(double value);

}  // namespace morphkit
