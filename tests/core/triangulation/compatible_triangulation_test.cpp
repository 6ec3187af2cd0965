// SPDX-License-Identifier: GPL-3.0-or-later
// Property suite of compatible_triangulation() (thesis ch. 3): every result must pass
// check_compatible_mesh() over seeded random pairs, a hand-made corpus under transforms, and the
// symmetry, determinism and error contracts of the header.
#include "core/triangulation/compatible_triangulation.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <exception>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/geometry/validate_polygon.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/check_helpers.h"
#include "support/test_polygons.h"

namespace {

using morphkit::check_compatible_mesh;
using morphkit::compatible_triangulation;
using morphkit::CompatibleMesh;
using morphkit::CompatibleTriangulationOptions;
using morphkit::CompatibleTriangulationStats;
using morphkit::InvalidInput;
using morphkit::Points2;
using morphkit::test::corpus;
using morphkit::test::corpus_case;
using morphkit::test::CorpusCase;
using morphkit::test::reversed;
using morphkit::test::rotate_start;
using morphkit::test::transformed;

const char* const kFamilies[] = {"star", "spiky", "spiral/comb"};

Points2 family_polygon(int family, int n, std::uint64_t seed) {
  switch (family) {
    case 0:
      return morphkit::test::random_star(n, seed);
    case 1:
      return morphkit::test::random_spiky(n, seed);
    default:
      return morphkit::test::random_spiral_or_comb(n, seed);
  }
}

// One seeded pair of the random suite: sizes 8..300 (skewed towards small sizes, which keeps the
// suite fast and makes failures small), source and target from different families.
struct RandomPair {
  std::string label;
  Points2 source;
  Points2 target;
};

RandomPair random_pair(int i) {
  const int k = (i * 37) % 293;
  const int n = 8 + k * k / 292;
  const int fa = i % 3;
  const int fb = (fa + 1 + (i / 3) % 2) % 3;
  const std::uint64_t seed = static_cast<std::uint64_t>(i);
  std::ostringstream label;
  label << "pair " << i << ": n " << n << ", source " << kFamilies[fa] << " seed " << 2 * seed + 1
        << ", target " << kFamilies[fb] << " seed " << 2 * seed + 2;
  return {label.str(), family_polygon(fa, n, 2 * seed + 1), family_polygon(fb, n, 2 * seed + 2)};
}

// Empty when `m` is a valid compatible triangulation of (P, Q), else the first problem.
std::string result_problem(const CompatibleMesh& m, const Points2& P, const Points2& Q) {
  const auto v = check_compatible_mesh(m);
  if (!v.ok) return v.problem;
  if (m.num_input_vertices != P.rows()) return "num_input_vertices differs from the input size";
  if (m.source.topRows(P.rows()) != P) return "source rows 0..N-1 differ from the input P";
  if (m.target.topRows(Q.rows()) != Q) return "target rows 0..N-1 differ from the input Q";
  return "";
}

// Runs one case and returns "" or "<label>: <problem>" (exceptions included).
std::string run_case(const std::string& label, const Points2& P, const Points2& Q) {
  try {
    morphkit::validate_polygon(P, "test input P");
    morphkit::validate_polygon(Q, "test input Q");
  } catch (const std::exception& e) {
    return label + ": bad test input: " + e.what();
  }
  try {
    const CompatibleMesh m = compatible_triangulation(P, Q);
    const std::string p = result_problem(m, P, Q);
    return p.empty() ? "" : label + ": " + p;
  } catch (const std::exception& e) {
    return label + ": threw " + e.what();
  }
}

std::string summary(const std::vector<std::string>& failures, std::size_t total) {
  std::ostringstream s;
  s << failures.size() << " of " << total << " cases failed";
  for (std::size_t i = 0; i < failures.size() && i < 25; ++i) s << "\n  " << failures[i];
  return s.str();
}

// The corpus transforms: each maps a pair to a pair with the same validity.
struct Transform {
  const char* name;
  std::function<Points2(const Points2&)> apply;
};

std::vector<Transform> transforms(int n) {
  return {
      {"identity", [](const Points2& P) { return P; }},
      {"translate +1e4", [](const Points2& P) { return transformed(P, 0.0, 1.0, 1e4, 1e4); }},
      {"rotate 37 deg", [](const Points2& P) { return transformed(P, 37.0, 1.0, 0.0, 0.0); }},
      {"scale 1e-3", [](const Points2& P) { return transformed(P, 0.0, 1e-3, 0.0, 0.0); }},
      {"scale 1e3", [](const Points2& P) { return transformed(P, 0.0, 1e3, 0.0, 0.0); }},
      {"start shifted by 1", [](const Points2& P) { return rotate_start(P, 1); }},
      {"start shifted by n/2", [n](const Points2& P) { return rotate_start(P, n / 2); }},
      {"reversed orientation", [](const Points2& P) { return reversed(P); }},
      {"rotate 37 deg, translate +1e4, reversed",
       [](const Points2& P) { return reversed(transformed(P, 37.0, 1.0, 1e4, -1e4)); }},
  };
}

bool identical(const CompatibleMesh& a, const CompatibleMesh& b) {
  return a.source == b.source && a.target == b.target && a.triangles == b.triangles &&
         a.boundary == b.boundary && a.num_input_vertices == b.num_input_vertices;
}

// The fractions compatible_triangulation() reports for (P, Q).
std::vector<double> progress_of(const Points2& P, const Points2& Q,
                                CompatibleTriangulationOptions options = {},
                                CompatibleTriangulationStats* stats = nullptr) {
  std::vector<double> reported;
  options.progress = [&](double f) { reported.push_back(f); };
  try {
    compatible_triangulation(P, Q, options, stats);
  } catch (const morphkit::SolverError&) {
    // the caller checks what was reported before the failure
  }
  return reported;
}

// Empty when the fractions are what the header promises for a completed triangulation: at least
// one call, strictly increasing values in (0, 1], the last one exactly 1.
std::string progress_problem(const std::vector<double>& reported) {
  if (reported.empty()) return "the progress callback never fired";
  for (std::size_t i = 0; i < reported.size(); ++i) {
    if (!(reported[i] > 0.0 && reported[i] <= 1.0))
      return "fraction " + std::to_string(reported[i]);
    if (i > 0 && !(reported[i] > reported[i - 1]))
      return "fraction " + std::to_string(i) + " not above the one before";
  }
  if (reported.back() != 1.0) return "the last fraction is " + std::to_string(reported.back());
  return "";
}

}  // namespace

TEST_CASE("compatible_triangulation: 1000 random pairs of different families are valid") {
  std::vector<std::string> failures;
  const int count = 1000;
  for (int i = 0; i < count; ++i) {
    const RandomPair pair = random_pair(i);
    const std::string f = run_case(pair.label, pair.source, pair.target);
    if (!f.empty()) failures.push_back(f);
  }
  INFO(summary(failures, count));
  CHECK(failures.empty());
}

TEST_CASE("compatible_triangulation: the corpus is valid under every transform") {
  const std::vector<CorpusCase> cases = corpus();
  REQUIRE(cases.size() >= 8);
  std::vector<std::string> failures;
  std::size_t total = 0;
  for (const CorpusCase& c : cases) {
    for (const Transform& t : transforms(static_cast<int>(c.source.rows()))) {
      const Points2 P = t.apply(c.source);
      const Points2 Q = t.apply(c.target);
      ++total;
      const std::string f = run_case(c.name + " (" + t.name + ")", P, Q);
      if (!f.empty()) failures.push_back(f);
    }
  }
  INFO(summary(failures, total));
  CHECK(failures.empty());
}

TEST_CASE(
    "compatible_triangulation: the Fig. 3.1 pair has no common diagonal and needs Steiner "
    "points") {
  const std::vector<CorpusCase> cases = corpus();
  const auto it = std::find_if(cases.begin(), cases.end(),
                               [](const CorpusCase& c) { return c.name == "fig31_hexagons"; });
  REQUIRE(it != cases.end());
  const Points2& P = it->source;
  const Points2& Q = it->target;
  REQUIRE(P.rows() == 6);
  int valid_in_p = 0;
  int valid_in_q = 0;
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 2; j < 6; ++j) {
      if (i == 0 && j == 5) continue;
      const bool in_p = morphkit::test::is_valid_diagonal(P, i, j);
      const bool in_q = morphkit::test::is_valid_diagonal(Q, i, j);
      INFO("diagonal " << i << "-" << j);
      CHECK_FALSE((in_p && in_q));
      valid_in_p += in_p;
      valid_in_q += in_q;
    }
  }
  // Each hexagon alone has its 3 fan diagonals (so each is triangulable without Steiner points).
  CHECK(valid_in_p == 3);
  CHECK(valid_in_q == 3);
  CompatibleTriangulationStats stats;
  const CompatibleMesh m = compatible_triangulation(P, Q, {}, &stats);
  CHECK(result_problem(m, P, Q) == "");
  CHECK(m.source.rows() > 6);
  CHECK(stats.link_path_splits >= 1);  // the first split cannot be a common diagonal
}

TEST_CASE("compatible_triangulation: swapping source and target swaps the meshes exactly") {
  std::vector<std::string> failures;
  std::size_t total = 0;
  auto check_pair = [&](const std::string& label, const Points2& P, const Points2& Q) {
    ++total;
    try {
      const CompatibleMesh a = compatible_triangulation(P, Q);
      const CompatibleMesh b = compatible_triangulation(Q, P);
      if (a.triangles != b.triangles) {
        failures.push_back(label + ": different triangles");
      } else if (a.source != b.target || a.target != b.source) {
        failures.push_back(label + ": vertex positions not swapped exactly");
      } else if (a.boundary != b.boundary || a.num_input_vertices != b.num_input_vertices) {
        failures.push_back(label + ": different boundary");
      }
    } catch (const std::exception& e) {
      failures.push_back(label + ": threw " + e.what());
    }
  };
  for (int i = 0; i < 60; ++i) {
    const RandomPair pair = random_pair(i * 17 + 3);
    check_pair(pair.label, pair.source, pair.target);
  }
  for (const CorpusCase& c : corpus()) check_pair(c.name, c.source, c.target);
  INFO(summary(failures, total));
  CHECK(failures.empty());
}

TEST_CASE("compatible_triangulation: deterministic") {
  std::vector<std::string> failures;
  std::size_t total = 0;
  auto check_pair = [&](const std::string& label, const Points2& P, const Points2& Q) {
    ++total;
    try {
      CompatibleTriangulationStats sa;
      CompatibleTriangulationStats sb;
      const CompatibleMesh a = compatible_triangulation(P, Q, {}, &sa);
      const CompatibleMesh b = compatible_triangulation(P, Q, {}, &sb);
      if (!identical(a, b) || sa.link_path_splits != sb.link_path_splits ||
          sa.interior_steiner != sb.interior_steiner) {
        failures.push_back(label + ": two runs differ");
      }
    } catch (const std::exception& e) {
      failures.push_back(label + ": threw " + e.what());
    }
  };
  for (int i = 0; i < 30; ++i) {
    const RandomPair pair = random_pair(i * 31 + 5);
    check_pair(pair.label, pair.source, pair.target);
  }
  for (const CorpusCase& c : corpus()) check_pair(c.name, c.source, c.target);
  INFO(summary(failures, total));
  CHECK(failures.empty());
}

TEST_CASE("compatible_triangulation: bad input throws InvalidInput") {
  const Points2 P = morphkit::test::random_star(20, 1);
  const Points2 Q = morphkit::test::random_spiky(20, 2);
  SECTION("different vertex counts") {
    CHECK_THROWS_AS(compatible_triangulation(P, morphkit::test::random_spiky(21, 2)), InvalidInput);
  }
  SECTION("opposite orientations") {
    CHECK_THROWS_AS(compatible_triangulation(P, reversed(Q)), InvalidInput);
    CHECK_THROWS_AS(compatible_triangulation(reversed(P), Q), InvalidInput);
  }
  SECTION("a self-intersecting polygon") {
    Points2 bad = P;
    bad.row(3) = P.row(10);  // repeated vertex
    CHECK_THROWS_AS(compatible_triangulation(bad, Q), InvalidInput);
    CHECK_THROWS_AS(compatible_triangulation(P, bad), InvalidInput);
    const Points2 bow = morphkit::test::polygon({0, 0, 2, 0, 2, 1, 1, -1, 0, 1});
    const Points2 pentagon = morphkit::test::polygon({0, 0, 2, 0, 2, 1, 1, 2, 0, 1});
    CHECK_THROWS_AS(compatible_triangulation(bow, pentagon), InvalidInput);
    CHECK_THROWS_AS(compatible_triangulation(pentagon, bow), InvalidInput);
  }
  SECTION("too few vertices") {
    const Points2 two = morphkit::test::polygon({0, 0, 1, 0});
    CHECK_THROWS_AS(compatible_triangulation(two, two), InvalidInput);
  }
}

TEST_CASE("compatible_triangulation: a convex pair needs no Steiner point") {
  for (int n : {3, 4, 5, 12, 40, 150}) {
    Points2 regular(n, 2);
    Points2 ellipse(n, 2);
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * 3.14159265358979323846 * i / n;
      regular.row(i) << std::cos(a), std::sin(a);
      const double b = a + 0.4 * std::sin(3.0 * a) / n;  // uneven but increasing angles
      ellipse.row(i) << 3.0 * std::cos(b) + 7.0, 0.5 * std::sin(b) - 2.0;
    }
    INFO("n " << n);
    CompatibleTriangulationStats stats;
    const CompatibleMesh m = compatible_triangulation(regular, ellipse, {}, &stats);
    CHECK(result_problem(m, regular, ellipse) == "");
    CHECK(m.source.rows() == n);
    CHECK(m.triangles.rows() == n - 2);
    CHECK(stats.link_path_steiner == 0);
    CHECK(stats.interior_steiner == 0);
  }
}

TEST_CASE("compatible_triangulation: stats count every Steiner point") {
  std::vector<std::string> failures;
  const int count = 100;
  for (int i = 0; i < count; ++i) {
    const RandomPair pair = random_pair(i * 7 + 1);
    try {
      CompatibleTriangulationStats stats;
      const CompatibleMesh m = compatible_triangulation(pair.source, pair.target, {}, &stats);
      const int steiner = static_cast<int>(m.source.rows()) - m.num_input_vertices;
      if (steiner != stats.link_path_steiner + stats.interior_steiner) {
        failures.push_back(pair.label + ": " + std::to_string(steiner) + " Steiner points, stats " +
                           std::to_string(stats.link_path_steiner) + " + " +
                           std::to_string(stats.interior_steiner));
      }
    } catch (const std::exception& e) {
      failures.push_back(pair.label + ": threw " + e.what());
    }
  }
  INFO(summary(failures, count));
  CHECK(failures.empty());
}

TEST_CASE("compatible_triangulation: the Steiner budget") {
  const CorpusCase fig31 = corpus_case("fig31_hexagons");
  CompatibleTriangulationOptions none;
  none.max_steiner = 0;
  CHECK_THROWS_AS(compatible_triangulation(fig31.source, fig31.target, none),
                  morphkit::SolverError);
  // Progress does not reach 1 when the triangulation fails.
  const auto reported = progress_of(fig31.source, fig31.target, none);
  for (double f : reported) CHECK(f < 1.0);
}

TEST_CASE("compatible_triangulation: progress rises strictly and reaches 1 exactly at the end") {
  std::vector<std::string> failures;
  std::size_t total = 0;
  auto check_pair = [&](const std::string& label, const Points2& P, const Points2& Q) {
    ++total;
    try {
      CompatibleTriangulationStats stats;
      const auto reported = progress_of(P, Q, {}, &stats);
      std::string p = progress_problem(reported);
      // Without abandoned splits every leaf reports a larger fraction than the one before.
      if (p.empty() && stats.abandoned_splits == 0 && reported.size() != std::size_t(stats.leaves))
        p = std::to_string(reported.size()) + " calls for " + std::to_string(stats.leaves) +
            " leaves";
      if (!p.empty()) failures.push_back(label + ": " + p);
    } catch (const std::exception& e) {
      failures.push_back(label + ": threw " + e.what());
    }
  };
  // With Steiner points the old fraction (triangles over n - 2) reached 1 early.
  for (const char* name : {"fig31_hexagons", "human_vs_airplane", "spiral_vs_stick"}) {
    const CorpusCase c = corpus_case(name);
    check_pair(name, c.source, c.target);
  }
  for (int i = 0; i < 40; ++i) {
    const RandomPair pair = random_pair(i * 13 + 2);
    check_pair(pair.label, pair.source, pair.target);
  }
  INFO(summary(failures, total));
  CHECK(failures.empty());
  // A convex pair is one leaf: one call, with 1.
  const Points2 square = morphkit::test::polygon({0, 0, 1, 0, 1, 1, 0, 1});
  CHECK(progress_of(square, transformed(square, 30, 2, 1, 1)) == std::vector<double>{1.0});
}
TEST_CASE("compatible_triangulation: progress never decreases when splits are abandoned") {
  // A Steiner budget just below what the first choices need makes subtrees fail: their splits are
  // rolled back and the next ones tried (found by search over the random pairs).
  for (const auto& [index, budget] : {std::pair<int, int>{1, 2}, {3, 25}}) {
    const RandomPair pair = random_pair(index);
    CompatibleTriangulationOptions options;
    options.max_steiner = budget;
    CompatibleTriangulationStats stats;
    const auto reported = progress_of(pair.source, pair.target, options, &stats);
    INFO(pair.label << ", budget " << budget);
    CHECK(stats.abandoned_splits > 0);
    CHECK(progress_problem(reported) == "");
    CHECK(result_problem(compatible_triangulation(pair.source, pair.target, options), pair.source,
                         pair.target) == "");
  }
  // When the retries cannot help, the fractions still rise but never reach 1.
  const CorpusCase ls = corpus_case("letter_L_vs_S");
  CompatibleTriangulationOptions tight;
  tight.max_steiner = 2;
  CompatibleTriangulationStats stats;
  const auto reported = progress_of(ls.source, ls.target, tight, &stats);
  CHECK(stats.abandoned_splits > 0);
  for (std::size_t i = 0; i < reported.size(); ++i) {
    CHECK(reported[i] < 1.0);
    if (i > 0) CHECK(reported[i] > reported[i - 1]);
  }
}
