// SPDX-License-Identifier: GPL-3.0-or-later
// Catch2 runner. In Debug builds on Linux, floating-point traps turn silent NaN/Inf into crashes.
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <clocale>
#if !defined(NDEBUG) && defined(__linux__)
#include <fenv.h>
#endif

int main(int argc, char* argv[]) {
  std::setlocale(LC_ALL, "C");
#if !defined(NDEBUG) && defined(__linux__)
  feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
#endif
  return Catch::Session().run(argc, argv);
}
