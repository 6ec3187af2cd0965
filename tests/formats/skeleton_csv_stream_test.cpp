// SPDX-License-Identifier: GPL-3.0-or-later
// Row-by-row skeleton CSV: reliability columns, NaN only when allowed, line numbers in errors.
#include "formats/skeleton_csv_stream.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "core/posture/random.h"
#include "formats/format_test_support.h"

using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

std::string rows(bool states, bool reliability, int n) {
  Random r(4);
  std::ostringstream o;
  SkeletonCsvWriter w(o, states, reliability);
  for (int i = 0; i < n; ++i) {
    SkeletonRow row;
    row.frame = i, row.time = i / 30.0;
    for (int j = 0; j < kJointCount; ++j)
      for (int c = 0; c < 3; ++c) row.skeleton(j, c) = r.normal();
    row.states.setConstant(i % 3);
    for (int j = 0; j < kJointCount; ++j) row.reliability[j] = r.uniform();
    w.write(row);
  }
  return o.str();
}

}  // namespace

TEST_CASE("skeleton csv stream: reliability and state columns read back exactly",
          "[formats][posture]") {
  ScratchDir dir;
  for (bool states : {false, true}) {
    for (bool reliability : {false, true}) {
      const std::string text = rows(states, reliability, 5);
      test::write_file(dir.path("a.csv"), text);
      SkeletonCsvReader reader(dir.path("a.csv"));
      CHECK(reader.has_states() == states);
      CHECK(reader.has_reliability() == reliability);
      std::ostringstream again;
      SkeletonCsvWriter w(again, states, reliability);
      SkeletonRow row;
      int n = 0;
      while (reader.next(&row)) w.write(row), ++n;
      CHECK(n == 5);
      CHECK(again.str() == text);
    }
  }
}

TEST_CASE("skeleton csv stream: nan only with allow_nan, and errors name the line",
          "[formats][posture]") {
  ScratchDir dir;
  std::string text = rows(true, false, 4);
  const std::size_t line3 = text.find('\n', text.find('\n', text.find('\n') + 1) + 1) + 1;
  const std::size_t field = text.find(',', text.find(',', line3) + 1) + 1;  // HipCenter_x, row 3
  text.replace(field, text.find(',', field) - field, "nan");
  test::write_file(dir.path("n.csv"), text);
  CHECK_THAT(format_error_message([&] {
               SkeletonCsvReader r(dir.path("n.csv"));
               SkeletonRow row;
               while (r.next(&row)) {
               }
             }),
             Catch::Contains("n.csv: line 4: column 3 (HipCenter_x): not a finite number"));
  SkeletonCsvReader r(dir.path("n.csv"), true);
  SkeletonRow row;
  int n = 0;
  while (r.next(&row)) {
    CHECK(std::isnan(row.skeleton(0, 0)) == (n == 2));
    ++n;
  }
  CHECK(n == 4);
  // An empty line before another row is a short row; empty lines at the end are fine.
  std::string gap = rows(false, false, 3);
  gap.insert(gap.find('\n') + 1, "\n");
  test::write_file(dir.path("g.csv"), gap);
  CHECK_THAT(format_error_message([&] {
               SkeletonCsvReader g(dir.path("g.csv"));
               while (g.next(&row)) {
               }
             }),
             Catch::Contains("g.csv: line 2: expected 62 fields, got 1"));
  test::write_file(dir.path("e.csv"), rows(false, false, 2) + "\n\n");
  SkeletonCsvReader e(dir.path("e.csv"));
  n = 0;
  while (e.next(&row)) ++n;
  CHECK(n == 2);
}
