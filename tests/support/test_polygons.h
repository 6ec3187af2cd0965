// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Seeded random simple polygons for property tests.
#include <cstdint>
#include <string>

#include "core/geometry/polygon.h"

namespace morphkit::test {

// All generators return exactly n vertices forming a simple, counter-clockwise polygon without
// repeated vertices (checked by validate_polygon over thousands of seeds, n up to 2000), and are
// deterministic across platforms: std::mt19937_64 with our own conversion to doubles.
// They throw std::invalid_argument for n below the stated minimum.

/// Random star-shaped polygon: n >= 5 vertices at sorted random angles (no gap wider than 90
/// degrees), random radii in [0.2, 1], star-shaped w.r.t. the origin.
Points2 random_star(int n, std::uint64_t seed);
/// Random "spiky" polygon: n >= 5, star-shaped w.r.t. the origin, stratified angles, alternating
/// long spikes (radius 0.6..1) and deep notches (radius 0.03..0.25).
Points2 random_spiky(int n, std::uint64_t seed);
/// Random spiral (a thick Archimedean arm winding 1.2 to 2.5 turns: outer curve out, inner curve
/// back) or comb (a bar with 1..(n-4)/4 teeth of random widths and lengths, spare vertices on a
/// gently curved bottom edge), n >= 8. A spiral needs about n >= 24 to wind 1.2 turns without
/// cutting into itself; below that, and for half of the seeds, the result is a comb.
Points2 random_spiral_or_comb(int n, std::uint64_t seed);
/// One of the three families, chosen by seed % 3 (star, spiky, spiral or comb).
Points2 random_polygon(int n, std::uint64_t seed);

/// Distance from q to the closed polygon P (its edges, not only its vertices).
double distance_to_boundary(const Points2& P, const Eigen::RowVector2d& q);

}  // namespace morphkit::test
