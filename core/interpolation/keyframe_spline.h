// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A C1 cubic through keyframe values: what smooth keyframe interpolation splines per triangle.
#include <Eigen/Core>
#include <vector>

namespace morphkit {

/// Piecewise cubic Hermite interpolation of C channels through n >= 2 knots (t_j, p_j). The
/// tangent at an inner knot is the Bessel one, the slope at t_j of the parabola through the knots
/// j - 1, j, j + 1: m_j = (h_j d_{j-1} + h_{j-1} d_j) / (h_{j-1} + h_j), with h_j = t_{j+1} - t_j
/// and d_j = (p_{j+1} - p_j) / h_j, so the curve is C1 and passes through every p_j. Open ends:
/// natural, m_0 = (3 d_0 - m_1) / 2 (zero second derivative; two knots give the straight line).
/// Periodic: the last knot repeats the first one shifted by the offset D = p_{n-1} - p_0 (a
/// rotation angle that gains whole turns over a loop), and the end tangents are the inner tangent
/// of the periodic extension (p_{-1} = p_{n-2} - D at t_{-1} = t_{n-2} - (t_{n-1} - t_0)), so the
/// velocity at the end of the loop equals the velocity at its start.
class KeyframeSpline {
public:
  /// @param knots   n >= 2 strictly increasing finite times.
  /// @param values  C by n: column j holds the channels at knot j.
  /// @param periodic  closes the curve as described above (needs n >= 3).
  /// @throws InvalidInput for fewer knots, times not increasing, or a column count that differs.
  KeyframeSpline(std::vector<double> knots, Eigen::MatrixXd values, bool periodic);

  /// The C channels at t, clamped to [t_0, t_{n-1}], into out (resized); exactly p_j at t_j.
  void evaluate(double t, Eigen::VectorXd& out) const;
  /// The C channels' derivatives d/dt at t (one-sided from the right at a knot, from the left at
  /// the last one).
  Eigen::VectorXd derivative(double t) const;

  /// The segment j of `knots` with knots[j] <= t < knots[j + 1] (the last one for t at or past
  /// the end, the first one before the start).
  static int segment(const std::vector<double>& knots, double t);

private:
  std::vector<double> knots_;
  Eigen::MatrixXd values_;    // C by n
  Eigen::MatrixXd tangents_;  // C by n
};

}  // namespace morphkit
