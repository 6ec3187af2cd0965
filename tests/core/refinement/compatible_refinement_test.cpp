// SPDX-License-Identifier: GPL-3.0-or-later
// Guarantees of refine_compatible_mesh() (core/refinement/compatible_refinement.h) over random
// valid compatible meshes and the corpus: valid output, the smallest angle never lower than the
// input's, deterministic, and the options honoured.
#include "core/refinement/compatible_refinement.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "core/errors.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "refinement_cases.h"

namespace {

using morphkit::check_compatible_mesh;
using morphkit::CompatibleMesh;
using morphkit::CompatibleRefinementOptions;
using morphkit::refine_compatible_mesh;
using morphkit::test::MeshCase;
using morphkit::test::min_angle_of;

const std::set<std::string> kReasons = {"target met", "no operation improves", "iteration limit",
                                        "Steiner limit"};

// The guarantees of refine_compatible_mesh() for result r of mesh c under `options`.
void require_guarantees(const MeshCase& c, const CompatibleRefinementOptions& options,
                        const morphkit::CompatibleRefinementResult& r) {
  INFO(c.name);
  const auto validity = check_compatible_mesh(r.mesh);
  INFO(validity.problem);
  REQUIRE(validity.ok);
  REQUIRE(kReasons.count(r.stop_reason) == 1);
  const double before = std::min(min_angle_of(c.mesh, 0), min_angle_of(c.mesh, 1));
  const double after = std::min(min_angle_of(r.mesh, 0), min_angle_of(r.mesh, 1));
  REQUIRE(after >= before);
  for (int side = 0; side < 2; ++side)
    REQUIRE(min_angle_of(r.mesh, side) >=
            std::min(min_angle_of(c.mesh, side), r.target_angle[side]));
  const int n = c.mesh.num_input_vertices;
  REQUIRE(r.mesh.num_input_vertices == n);
  REQUIRE(r.mesh.source.topRows(n) == c.mesh.source.topRows(n));
  REQUIRE(r.mesh.target.topRows(n) == c.mesh.target.topRows(n));
  REQUIRE(r.mesh.source.rows() - c.mesh.source.rows() <= options.max_steiner);
  if (r.target_met) {
    // Met to within 0.001 degrees (ct-refine(1)).
    REQUIRE(r.stop_reason == "target met");
    REQUIRE(min_angle_of(r.mesh, 0) >= r.target_angle[0] - 1e-3);
    REQUIRE(min_angle_of(r.mesh, 1) >= r.target_angle[1] - 1e-3);
  }
}

void require_guarantees(const MeshCase& c, const CompatibleRefinementOptions& options) {
  require_guarantees(c, options, refine_compatible_mesh(c.mesh, options));
}

TEST_CASE("compatible_refinement: random meshes stay valid and never lose minimum angle") {
  CompatibleRefinementOptions options;
  // The guarantees hold after any number of rounds; the subdivided run has its own test below.
  options.max_iterations = 30;
  options.subdivisions = 0;
  for (const MeshCase& c : morphkit::test::random_meshes(20, 11)) require_guarantees(c, options);
}

TEST_CASE("compatible_refinement: corpus meshes stay valid and never lose minimum angle") {
  CompatibleRefinementOptions options;
  // The guarantees hold after any number of rounds; the subdivided run has its own test below.
  options.max_iterations = 30;
  options.subdivisions = 0;
  for (const MeshCase& c : morphkit::test::corpus_meshes()) require_guarantees(c, options);
  options.keep_boundary = true;
  for (const MeshCase& c : morphkit::test::corpus_meshes()) require_guarantees(c, options);
}

TEST_CASE("compatible_refinement: deterministic, bit for bit") {
  CompatibleRefinementOptions options;
  options.max_iterations = 30;
  for (const MeshCase& c : morphkit::test::random_meshes(6, 5)) {
    const auto a = refine_compatible_mesh(c.mesh, options);
    const auto b = refine_compatible_mesh(c.mesh, options);
    REQUIRE(a.mesh.source == b.mesh.source);
    REQUIRE(a.mesh.target == b.mesh.target);
    REQUIRE(a.mesh.triangles == b.mesh.triangles);
    REQUIRE(a.mesh.boundary == b.mesh.boundary);
    REQUIRE(a.stop_reason == b.stop_reason);
    REQUIRE(a.flips == b.flips);
  }
}

TEST_CASE("compatible_refinement: keep_boundary keeps exactly the boundary") {
  CompatibleRefinementOptions options;
  options.keep_boundary = true;
  options.max_iterations = 30;
  for (const MeshCase& c : morphkit::test::random_meshes(8, 3)) {
    const auto r = refine_compatible_mesh(c.mesh, options);
    REQUIRE(r.mesh.boundary == c.mesh.boundary);
    REQUIRE(r.boundary_splits == 0);
  }
}

TEST_CASE("compatible_refinement: the limits stop the run and say so") {
  const MeshCase c = morphkit::test::random_meshes(3, 17).back();
  CompatibleRefinementOptions options;
  options.max_steiner = 0;
  auto r = refine_compatible_mesh(c.mesh, options);
  CHECK(r.mesh.source.rows() == c.mesh.source.rows());
  if (!r.target_met) CHECK(r.stop_reason == "Steiner limit");
  options = {};
  options.max_iterations = 0;
  r = refine_compatible_mesh(c.mesh, options);
  if (!r.target_met) CHECK(r.stop_reason == "iteration limit");
  CHECK(r.iterations == 0);
}

TEST_CASE("compatible_refinement: an easy pair reaches the target") {
  // A square against a slightly sheared square, two triangles: flips and splits suffice.
  CompatibleMesh mesh;
  mesh.source.resize(4, 2);
  mesh.source << 0, 0, 4, 0, 4, 4, 0, 4;
  mesh.target.resize(4, 2);
  mesh.target << 0, 0, 4, 0, 5, 4, 1, 4;
  mesh.triangles.resize(2, 3);
  mesh.triangles << 0, 1, 2, 0, 2, 3;
  mesh.boundary = {0, 1, 2, 3};
  mesh.num_input_vertices = 4;
  CompatibleRefinementOptions options;
  options.min_angle_deg = 30;
  const auto r = refine_compatible_mesh(mesh, options);
  CHECK(r.stop_reason == "target met");
  CHECK(r.target_met);
  CHECK(check_compatible_mesh(r.mesh).ok);
}

TEST_CASE("compatible_refinement: max_edge splits every longer edge") {
  // A limit of a tenth of the longest input edge takes hundreds of splits: more rounds than the
  // refinement waits for a better mesh, which the splitting must not count against it.
  for (const MeshCase& c : morphkit::test::random_meshes(3, 23)) {
    CAPTURE(c.name);
    double longest = 0.0;
    for (Eigen::Index f = 0; f < c.mesh.triangles.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int a = c.mesh.triangles(f, k), b = c.mesh.triangles(f, (k + 1) % 3);
        longest = std::max({longest, (c.mesh.source.row(a) - c.mesh.source.row(b)).norm(),
                            (c.mesh.target.row(a) - c.mesh.target.row(b)).norm()});
      }
    }
    CompatibleRefinementOptions options;
    options.max_edge = longest / 10.0;
    options.min_angle_deg = 1;  // only the edge limit matters here
    const auto r = refine_compatible_mesh(c.mesh, options);
    REQUIRE(check_compatible_mesh(r.mesh).ok);
    CHECK(r.target_met);
    CHECK(r.stop_reason == "target met");
    CHECK(r.splits > 100);
    for (Eigen::Index f = 0; f < r.mesh.triangles.rows(); ++f) {
      for (int k = 0; k < 3; ++k) {
        const int a = r.mesh.triangles(f, k), b = r.mesh.triangles(f, (k + 1) % 3);
        CHECK((r.mesh.source.row(a) - r.mesh.source.row(b)).norm() <= options.max_edge);
        CHECK((r.mesh.target.row(a) - r.mesh.target.row(b)).norm() <= options.max_edge);
      }
    }
  }
}

TEST_CASE("compatible_refinement: subdivision raises what the runs alone left") {
  // A target these small meshes miss in a few rounds: the subdivided best mesh gives the
  // operations room, and its result is kept only if it beats the one without.
  CompatibleRefinementOptions options;
  options.min_angle_deg = 40;
  options.max_iterations = 20;
  options.coarsen = false;  // the Steiner points as the subdivision left them
  int subdivided = 0;
  for (const MeshCase& c : morphkit::test::random_meshes(12, 29)) {
    CAPTURE(c.name);
    options.subdivisions = 0;
    const auto without = refine_compatible_mesh(c.mesh, options);
    CHECK(without.subdivisions == 0);
    options.subdivisions = 1;
    const auto with = refine_compatible_mesh(c.mesh, options);
    require_guarantees(c, options, with);
    const double a = std::min(min_angle_of(without.mesh, 0), min_angle_of(without.mesh, 1));
    const double b = std::min(min_angle_of(with.mesh, 0), min_angle_of(with.mesh, 1));
    if (with.subdivisions == 0) {
      CHECK(with.mesh.source == without.mesh.source);
      CHECK(with.mesh.triangles == without.mesh.triangles);
    } else {
      ++subdivided;
      CHECK(with.subdivisions == 1);
      CHECK(b >= a);
      const long added = with.mesh.source.rows() - without.mesh.source.rows();
      CHECK(added > 0);
      // Short of the target and from half of it, the subdivided result must gain 0.005 of the
      // angle-to-target ratio per max(50, N) Steiner points it adds (the rate of the rounds).
      const auto worst = [](const auto& r) {
        return std::min({1.0, min_angle_of(r.mesh, 0) / r.target_angle[0],
                         min_angle_of(r.mesh, 1) / r.target_angle[1]});
      };
      const double window = std::max(50, c.mesh.num_input_vertices);
      if (!with.target_met && worst(without) >= 0.5)
        CHECK(worst(with) - worst(without) >= 0.005 * added / window - 1e-4);
    }
    options.keep_boundary = true;
    CHECK(refine_compatible_mesh(c.mesh, options).subdivisions == 0);
    options.keep_boundary = false;
  }
  CHECK(subdivided >= 3);
}

TEST_CASE("compatible_refinement: bad input and bad options throw InvalidInput") {
  CompatibleMesh mesh = morphkit::test::random_meshes(1).front().mesh;
  CompatibleRefinementOptions options;
  options.min_angle_deg = 0;
  CHECK_THROWS_AS(refine_compatible_mesh(mesh, options), morphkit::InvalidInput);
  options = {};
  options.max_steiner = -1;
  CHECK_THROWS_AS(refine_compatible_mesh(mesh, options), morphkit::InvalidInput);
  options = {};
  options.subdivisions = -1;
  CHECK_THROWS_AS(refine_compatible_mesh(mesh, options), morphkit::InvalidInput);
  mesh.target.conservativeResize(mesh.target.rows() - 1, 2);
  CHECK_THROWS_AS(refine_compatible_mesh(mesh, {}), morphkit::InvalidInput);
}

}  // namespace

namespace {

// ct-triangulate's mesh of Kimia-99 fish 1_10 and ray 8_7 (64 vertices): splitting one of its
// slivers once gave a half with 2A = -2e-28 in the source, an invalid output (exit 1).
TEST_CASE("compatible_refinement: regression: a split sliver half rounding to negative area") {
  std::ifstream in(std::string(MORPHKIT_TESTDATA_DIR) + "/ct-refine/regression_sliver_split.json");
  REQUIRE(in);
  const nlohmann::json j = nlohmann::json::parse(in);
  CompatibleMesh mesh;
  const auto& S = j["source"]["vertices"];
  const auto& T = j["target"]["vertices"];
  mesh.source.resize(static_cast<Eigen::Index>(S.size()), 2);
  mesh.target.resize(static_cast<Eigen::Index>(T.size()), 2);
  for (std::size_t i = 0; i < S.size(); ++i) {
    mesh.source.row(static_cast<Eigen::Index>(i)) << S[i][0].get<double>(), S[i][1].get<double>();
    mesh.target.row(static_cast<Eigen::Index>(i)) << T[i][0].get<double>(), T[i][1].get<double>();
  }
  const auto& F = j["triangles"];
  mesh.triangles.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k)
      mesh.triangles(static_cast<Eigen::Index>(f), k) = F[f][k].get<int>();
  mesh.boundary = j["boundary"].get<std::vector<int>>();
  mesh.num_input_vertices = j["num_input_vertices"].get<int>();
  REQUIRE(check_compatible_mesh(mesh).ok);
  require_guarantees({"regression_sliver_split", mesh}, CompatibleRefinementOptions{});
}

}  // namespace
