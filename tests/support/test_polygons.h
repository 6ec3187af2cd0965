// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Seeded random simple polygons for property tests.
#include <cstdint>
#include <string>

#include "core/geometry/polygon.h"

namespace morphkit::test {

/// Random star-shaped polygon: n vertices at sorted random angles, random radii in [0.2, 1].
Points2 random_star(int n, std::uint64_t seed);
/// Random "spiky" polygon: star-shaped with alternating long spikes and deep notches.
Points2 random_spiky(int n, std::uint64_t seed);
/// Random spiral (a thick arm winding more than one full turn) or comb (teeth on a bar), n vertices.
Points2 random_spiral_or_comb(int n, std::uint64_t seed);
/// One of the three families, chosen by seed.
Points2 random_polygon(int n, std::uint64_t seed);

}  // namespace morphkit::test
