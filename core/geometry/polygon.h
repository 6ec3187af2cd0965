// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Planar point sets and polygons as Eigen matrices, libigl style.
#include <Eigen/Core>

namespace morphkit {

/// #V by 2 matrix of planar points, one row per point (x, y). Units are the caller's
/// (pixels for silhouettes). Row-major so that a row is contiguous.
using Points2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

/// #F by 3 matrix of vertex indices, one row per triangle.
using Triangles = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// Twice the signed area of the closed polygon P (#P by 2): positive when P is counter-clockwise.
double signed_area2(const Points2& P);

}  // namespace morphkit
