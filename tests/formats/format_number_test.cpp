// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/format_number.h"

#include <catch2/catch.hpp>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

using namespace morphkit;

namespace {

double parsed(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

}  // namespace

TEST_CASE("format_number: shortest text of known values", "[formats]") {
  CHECK(format_number(0.1) == "0.1");
  CHECK(format_number(3) == "3");
  CHECK(format_number(-2.5e-7) == "-2.5e-07");
  CHECK(format_number(1.0 / 3) == "0.3333333333333333");
  CHECK(format_number(123456789012) == "123456789012");
  CHECK(format_number(1e21) == "1e+21");
  CHECK(format_number(0.5) == "0.5");
  CHECK(format_number(-1) == "-1");
  CHECK(format_number(std::numeric_limits<double>::max()) == "1.7976931348623157e+308");
  CHECK(format_number(std::numeric_limits<double>::denorm_min()) == "5e-324");
  CHECK(format_number(std::numeric_limits<double>::lowest()) == "-1.7976931348623157e+308");
}

TEST_CASE("format_number: zero and negative zero are both \"0\"", "[formats]") {
  CHECK(format_number(0.0) == "0");
  CHECK(format_number(-0.0) == "0");
}

TEST_CASE("format_number: random doubles read back exactly in at most 17 digits", "[formats]") {
  std::mt19937_64 rng(1234);
  std::uniform_real_distribution<double> unit(-1, 1);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    // Half of them from random bit patterns (every exponent), half of ordinary size.
    double v = unit(rng) * 1000;
    if (i % 2) {
      const std::uint64_t bits = rng();
      // Infinities and NaNs (all exponent bits set) are skipped before they become doubles: a
      // signalling NaN would trip the floating-point traps of the Debug build.
      if ((bits >> 52 & 0x7FF) == 0x7FF) continue;
      std::memcpy(&v, &bits, sizeof v);
    }
    const std::string text = format_number(v);
    INFO(text);
    REQUIRE(parsed(text) == v);
    char g17[32];
    std::snprintf(g17, sizeof g17, "%.17g", v);
    REQUIRE(text.size() <= std::strlen(g17));
    // Fractions and exponents carry at most 17 significant digits; an integer of 18 or more
    // digits is written whole when that is shorter than its exponent form.
    std::string digits;  // the significant ones: no sign, point, leading or trailing zeros
    for (const char c : text.substr(0, text.find('e'))) {
      if (c >= '0' && c <= '9') digits += c;
    }
    digits.erase(0, digits.find_first_not_of('0'));
    digits.erase(digits.find_last_not_of('0') + 1);
    const bool integer = text.find_first_of(".e") == std::string::npos;
    REQUIRE((digits.size() <= 17 || (integer && std::abs(v) >= 1e17)));
    REQUIRE(text.find(',') == std::string::npos);
    ++checked;
  }
  CHECK(checked > 19000);
}

TEST_CASE("format_number: the C locale's decimal separator does not change the text", "[formats]") {
  const std::string before = format_number(-1234.5678);
  const char* comma = nullptr;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"}) {
    if (std::setlocale(LC_NUMERIC, name) != nullptr) {
      comma = name;
      break;
    }
  }
  const std::string during = format_number(-1234.5678);
  std::setlocale(LC_NUMERIC, "C");
  CHECK(before == "-1234.5678");
  CHECK(during == before);
  if (comma == nullptr) WARN("no locale with a decimal comma is installed; checked in C only");
}
