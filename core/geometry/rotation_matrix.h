// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

namespace morphkit {

/// The 2 by 2 counter-clockwise rotation by `angle` radians: [cos -sin; sin cos].
Eigen::Matrix2d rotation_matrix(double angle);

}  // namespace morphkit
