// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/report.h"

#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>

#include "core/errors.h"

using namespace morphkit;

TEST_CASE("Report: dotted keys nest, insertion order is kept, values are replaced in place") {
  Report report;
  report.set("tool", "ct-triangulate");
  report.set("source.min_angle", 12.5);
  report.set("source.vertices", 120);
  report.set("ok", true);
  report.set("source.min_angle", 13.25);
  report.set("target.steiner", std::size_t{7});
  report.set("target.rows", Eigen::Index{-3});
  CHECK(report.to_json() == R"({
  "version": 1,
  "tool": "ct-triangulate",
  "source": {
    "min_angle": 13.25,
    "vertices": 120
  },
  "ok": true,
  "target": {
    "steiner": 7,
    "rows": -3
  }
}
)");
}

TEST_CASE("Report: doubles keep 10 significant digits and non-finite values become null") {
  Report report;
  report.set("a", 0.1 + 0.2);
  report.set("b", M_PI);
  report.set("c", 1.0 / 3.0 * 1e-20);
  report.set("d", NAN);
  report.set("e", 2.0);
  CHECK(report.to_json() ==
        "{\n  \"version\": 1,\n  \"a\": 0.3,\n  \"b\": 3.141592654,\n"
        "  \"c\": 3.333333333e-21,\n  \"d\": null,\n"
        "  \"e\": 2.0\n}\n");
}

TEST_CASE("Report: bad keys throw InvalidInput and change nothing") {
  Report report;
  report.set("a", 1);
  CHECK_THROWS_AS(report.set("a.b", 2), InvalidInput);
  CHECK_THROWS_AS(report.set("x..y", 2), InvalidInput);
  CHECK_THROWS_AS(report.set("", 2), InvalidInput);
  CHECK_THROWS_AS(report.set("z.", 2), InvalidInput);
  const std::string expected = "{\n  \"version\": 1,\n  \"a\": 1\n}\n";
  CHECK(report.to_json() == expected);
  Report moved(std::move(report));
  CHECK(moved.to_json() == expected);
  CHECK(Report().to_json() == "{\n  \"version\": 1\n}\n");
}
