// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace morphkit {

/// The cubic smoothstep 3 x^2 - 2 x^3, evaluated as x x (3 - 2 x), of x clamped to [0, 1]:
/// 0 at and below 0, 1 at and above 1, zero slope at both ends, symmetric (s(1 - x) = 1 - s(x)).
double smoothstep(double x);

}  // namespace morphkit
