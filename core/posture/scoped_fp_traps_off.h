// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#if defined(__GLIBC__)
#include <fenv.h>
#endif

namespace morphkit {

/// Turns floating-point traps off for its lifetime and restores them after (glibc; elsewhere a
/// no-op). Debug test runs enable traps (tests/main.cpp) so that our own NaN and Inf crash; the
/// L-BFGS-B line search of LBFGSpp can divide by a zero gradient difference on a degenerate
/// step (seen in its quadratic interpolation on simulated posture data) and recovers from the
/// Inf by itself, so it runs with the traps off. Our results are checked for
/// finiteness after it (the best point seen comes from a finite evaluation).
class ScopedFpTrapsOff {
public:
  ScopedFpTrapsOff() {
#if defined(__GLIBC__)
    saved_ = fegetexcept();
    if (saved_ != 0) fedisableexcept(saved_);
#endif
  }
  ~ScopedFpTrapsOff() {
#if defined(__GLIBC__)
    feclearexcept(FE_ALL_EXCEPT);
    if (saved_ != 0) feenableexcept(saved_);
#endif
  }
  ScopedFpTrapsOff(const ScopedFpTrapsOff&) = delete;
  ScopedFpTrapsOff& operator=(const ScopedFpTrapsOff&) = delete;

private:
  int saved_ = 0;
};

}  // namespace morphkit
