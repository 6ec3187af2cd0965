// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace morphkit {

/// The largest smallest angle two compatible fans can have at one boundary corner: the corner has
/// interior angle `a` in one mesh and `b` in the other (degrees, > 0), both meshes have the same
/// number k of triangles there with k * 180 > max(a, b); in a mesh with angle X the smallest
/// corner is at most X / k and the triangle with the largest corner has another angle at most
/// (180 - X / k) / 2. @return max over k of min(a / k, b / k, (180 - a / k) / 2,
/// (180 - b / k) / 2), degrees (k from its smallest value through 64 more).
double compatible_corner_angle(double a, double b);

}  // namespace morphkit
