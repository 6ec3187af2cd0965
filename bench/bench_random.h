// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A fixed, portable random sequence for the benchmarks' generated polygons (std:: distributions
/// differ between standard libraries, so they would not give the same figures everywhere).
#include <cstdint>

namespace morphkit::bench {

constexpr double kPi = 3.14159265358979323846;

/// splitmix64.
class Random {
public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  double uniform(double lo, double hi) {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
  }

private:
  std::uint64_t state_;
};

}  // namespace morphkit::bench
