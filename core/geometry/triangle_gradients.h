// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <Eigen/Core>

#include "core/geometry/vec2.h"

namespace morphkit {

/// The gradients of the three linear (barycentric) basis functions of triangle (a, b, c), as the
/// columns g_a, g_b, g_c of a 2 by 3 matrix G, so that the Jacobian of the affine map taking the
/// triangle to any placement (p_a, p_b, p_c) is [p_a p_b p_c] G^T. With E = [b - a, c - a],
/// g_b and g_c are the rows of E^-1 and g_a = -g_b - g_c (the columns sum to zero).
/// @throws InvalidInput if the triangle is degenerate (det E is 0 or not finite).
Eigen::Matrix<double, 2, 3> triangle_gradients(const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace morphkit
