// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

namespace morphkit {

/// The element of rank size / 2 (the upper median for an even count); 0 for no values.
double median(std::vector<double> values);

}  // namespace morphkit
