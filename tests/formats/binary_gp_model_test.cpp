// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/binary_gp_model.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "core/posture/kinect_simulator.h"
#include "core/posture/posture_corrector.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/train_posture_model.h"
#include "formats/format_test_support.h"
#include "formats/json_gp_model.h"
#include "formats/small_posture_model.h"

using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

const PostureModel& small_model() { return test::small_posture_model(); }

std::string json(const PostureModel& m) { return test::gp_model_json(m); }

std::string binary(const PostureModel& m) { return test::gp_model_binary(m); }

// Every stored number bit for bit (== on doubles, so -0 and 0 would pass: the writers never
// store -0) and every count.
void require_identical(const PostureModel& a, const PostureModel& b) {
  REQUIRE(a.joints.size() == b.joints.size());
  CHECK(a.reference == b.reference);
  CHECK(a.options.full == b.options.full);
  CHECK(a.options.incremental == b.options.incremental);
  CHECK(a.options.mixture.regions == b.options.mixture.regions);
  CHECK(a.options.mixture.samples == b.options.mixture.samples);
  CHECK(a.options.mixture.nearest == b.options.mixture.nearest);
  CHECK(a.options.mixture.budget_kl == b.options.mixture.budget_kl);
  CHECK(a.options.mixture.seed == b.options.mixture.seed);
  CHECK(a.options.mixture.fit.max_iterations == b.options.mixture.fit.max_iterations);
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    const auto& ra = a.joints[j].regions();
    const auto& rb = b.joints[j].regions();
    REQUIRE(ra.size() == rb.size());
    CHECK(a.joints[j].nearest() == b.joints[j].nearest());
    for (std::size_t q = 0; q < ra.size(); ++q) {
      const GaussianProcess &ga = ra[q].gp, &gb = rb[q].gp;
      CHECK(ra[q].centre == rb[q].centre);
      CHECK(ga.hyperparameters().theta0 == gb.hyperparameters().theta0);
      CHECK(ga.hyperparameters().theta1 == gb.hyperparameters().theta1);
      CHECK(ga.hyperparameters().beta == gb.hyperparameters().beta);
      CHECK(ga.hyperparameters().w == gb.hyperparameters().w);
      CHECK(ga.inputs() == gb.inputs());
      CHECK(ga.targets() == gb.targets());
      CHECK(ga.cholesky() == gb.cholesky());
      CHECK(ga.alpha() == gb.alpha());
    }
  }
}

// Offsets of the fields of the first region of joint 0 (a little-endian file as written).
struct Layout {
  std::size_t options, joints, reference, joint0, region0_n, centre;
};

Layout layout() {
  Layout l;
  l.options = 8 + 4 + 4;
  l.joints = l.options + 3 * 4 + 8 + 8 + 4 + 2;
  std::size_t at = l.joints + 4;
  for (int j = 0; j < kJointCount; ++j) at += 1 + kJointNames[j].size();
  l.reference = at;
  l.joint0 = l.reference + 60 * 8;
  l.region0_n = l.joint0 + 8;
  l.centre = l.region0_n + 4;
  return l;
}

void put_u32(std::string* s, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) (*s)[at + i] = static_cast<char>(v >> (8 * i));
}

void put_f64(std::string* s, std::size_t at, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  for (int i = 0; i < 8; ++i) (*s)[at + i] = static_cast<char>(bits >> (8 * i));
}

}  // namespace

TEST_CASE("binary gp model: write -> read gives the model exactly, and the same bytes again",
          "[formats][posture]") {
  ScratchDir dir;
  const std::string bytes = binary(small_model());
  CHECK(bytes.compare(0, 8, kGpModelBinaryMagic, 8) == 0);
  test::write_file(dir.path("m.mkgp"), bytes);
  const PostureModel back = read_gp_model_binary(dir.path("m.mkgp"));
  require_identical(back, small_model());
  CHECK(binary(back) == bytes);
  CHECK(json(back) == json(small_model()));
  // About 2.8 times smaller than the JSON text.
  CHECK(bytes.size() * 2 < json(small_model()).size());
}

TEST_CASE("binary gp model: a binary and a JSON file of one model read back identically",
          "[formats][posture]") {
  ScratchDir dir;
  test::write_file(dir.path("m.json"), json(small_model()));
  test::write_file(dir.path("m.mkgp"), binary(small_model()));
  const PostureModel from_json = read_gp_model_json(dir.path("m.json"));
  const PostureModel from_binary = read_gp_model_binary(dir.path("m.mkgp"));
  require_identical(from_binary, from_json);

  // The corrected stream too, bit for bit, with incremental learning changing the models.
  ProceduralMotionOptions m;
  m.kind = "walk", m.seconds = 1.5, m.seed = 4;
  const std::vector<Skeleton> truth = procedural_motion(m);
  const KinectSimulation sim = simulate_kinect(truth);
  PostureCorrectorOptions o;
  o.incremental = true;
  PostureCorrector a(from_json, o), b(from_binary, o);
  for (std::size_t i = 0; i < sim.skeletons.size(); ++i) {
    const CorrectedFrame ca = a.correct(sim.skeletons[i], sim.states[i]);
    const CorrectedFrame cb = b.correct(sim.skeletons[i], sim.states[i]);
    REQUIRE(ca.skeleton == cb.skeleton);
    REQUIRE(ca.reliability == cb.reliability);
  }
  CHECK(a.appended() == b.appended());
  CHECK(binary(a.model()) == binary(b.model()));
}

TEST_CASE("binary gp model: an incremental model with grown regions round-trips",
          "[formats][posture]") {
  ScratchDir dir;
  PostureModel grown = small_model();
  grown.options.incremental = true;
  const LocalGpMixture::Region& r = grown.joints[0].regions()[0];
  const Eigen::RowVectorXd far = r.centre.array() + 5.0;
  REQUIRE(grown.joints[0].append(far, Eigen::RowVectorXd::Constant(3, 0.01), 0.5, 0) >= 0);
  for (int k = 0; k < 8; ++k) {
    grown.joints[1].append(grown.joints[1].regions()[0].centre, Eigen::RowVectorXd::Zero(3), 0, 0);
  }
  test::write_file(dir.path("m.mkgp"), binary(grown));
  const PostureModel back = read_gp_model_binary(dir.path("m.mkgp"));
  require_identical(back, grown);
}

TEST_CASE("binary gp model: negative zero is written as 0, as in JSON", "[formats][posture]") {
  PostureModel m = small_model();
  m.reference(0, 0) = -0.0;
  const std::string bytes = binary(m);
  std::uint64_t bits = 1;
  std::memcpy(&bits, bytes.data() + layout().reference, 8);
  CHECK(bits == 0);
}

TEST_CASE("binary gp model: the writer refuses a non-finite number", "[formats][posture]") {
  PostureModel m = small_model();
  m.reference(3, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(binary(m), InvalidInput);
}

TEST_CASE("binary gp model: a file cut at any offset is a FormatError naming it",
          "[formats][posture]") {
  ScratchDir dir;
  const std::string bytes = binary(small_model());
  const std::string path = dir.path("cut.mkgp");
  // Every offset of the header and the first region, then every 97th.
  for (std::size_t n = 0; n < bytes.size(); n += n < layout().centre + 2000 ? 1 : 97) {
    test::write_file(path, bytes.substr(0, n));
    const std::string message = format_error_message([&] { read_gp_model_binary(path); });
    INFO("cut at " << n << ": " << message);
    CHECK(message.rfind(path + ": ", 0) == 0);
    CHECK_THAT(message, Catch::Contains(n < 8 ? "wrong magic" : "truncated"));
  }
  test::write_file(path, bytes + "x");
  CHECK_THAT(format_error_message([&] { read_gp_model_binary(path); }),
             Catch::Contains("1 trailing bytes"));
}

TEST_CASE("binary gp model: wrong magic, versions and corrupt fields", "[formats][posture]") {
  ScratchDir dir;
  const std::string good = binary(small_model());
  const Layout l = layout();
  const auto error = [&](const std::string& bad) {
    test::write_file(dir.path("m.mkgp"), bad);
    return format_error_message([&] { read_gp_model_binary(dir.path("m.mkgp")); });
  };
  std::string bad = good;
  bad[1] = 'X';
  CHECK_THAT(error(bad), Catch::Contains("m.mkgp: not a binary posture model (wrong magic)"));
  CHECK_THAT(error(json(small_model())), Catch::Contains("wrong magic"));
  CHECK_THAT(error(""), Catch::Contains("wrong magic"));
  bad = good, put_u32(&bad, 8, 2);
  CHECK_THAT(error(bad), Catch::Contains("m.mkgp: version: unsupported binary model version 2 "
                                         "(this build reads version 1)"));
  bad = good, put_u32(&bad, 12, 1);
  CHECK_THAT(error(bad), Catch::Contains("train it again with posture-train"));
  bad = good, put_u32(&bad, 12, 3);
  CHECK_THAT(error(bad), Catch::Contains("model_version: unsupported model version 3"));
  bad = good, put_u32(&bad, l.options, 0);
  CHECK_THAT(error(bad), Catch::Contains("options.regions: integer 0 out of range"));
  bad = good, bad[l.joints - 2] = 7;
  CHECK_THAT(error(bad), Catch::Contains("options.full: expected 0 or 1, got 7"));
  bad = good, put_u32(&bad, l.joints, 19);
  CHECK_THAT(error(bad), Catch::Contains("joints: integer 19 out of range [20, 20]"));
  bad = good, bad[l.joints + 4 + 1] = 'h';
  CHECK_THAT(error(bad), Catch::Contains("joints[0]: expected \"HipCenter\" (SDK order)"));
  bad = good, put_f64(&bad, l.reference + 8 * 4, std::numeric_limits<double>::quiet_NaN());
  CHECK_THAT(error(bad),
             Catch::Contains("reference_skeleton[1][1]: not a finite number (NaN or infinity)"));
  bad = good, put_f64(&bad, l.reference, std::numeric_limits<double>::infinity());
  CHECK_THAT(error(bad), Catch::Contains("reference_skeleton[0][0]: not a finite number"));
  bad = good, put_u32(&bad, l.joint0, 12);
  CHECK_THAT(error(bad), Catch::Contains("models[0].feature_dimension: integer 12 out of range"));
  bad = good, put_u32(&bad, l.joint0 + 4, 4);
  CHECK_THAT(error(bad), Catch::Contains("models[0].regions: expected 3 regions, got 4"));
  bad = good, put_u32(&bad, l.region0_n, 0);
  CHECK_THAT(error(bad), Catch::Contains("models[0].regions[0].inputs: a local model needs at "
                                         "least one sample"));
  bad = good, put_u32(&bad, l.region0_n, 7);
  CHECK_THAT(error(bad), Catch::Contains("models[0].regions[0].inputs: more samples than"));
  const int d = 14;  // HipCenter's features
  bad = good, put_f64(&bad, l.centre + 8 * d, -1);
  CHECK_THAT(error(bad), Catch::Contains("models[0].regions[0].theta0: must be > 0"));
  bad = good, put_f64(&bad, l.centre + 8 * (d + 3), 0);
  CHECK_THAT(error(bad), Catch::Contains("models[0].regions[0].w[0]: must be > 0"));
  bad = good, put_f64(&bad, l.centre + 8 * (d + 3 + d), std::nan(""));
  CHECK_THAT(error(bad), Catch::Contains("models[0].regions[0].inputs[0][0]: not a finite"));
  const std::size_t n = small_model().joints[0].regions()[0].gp.inputs().rows();
  const std::size_t cholesky = l.centre + 8 * (d + 3 + d + n * d + n * 3);
  bad = good, put_f64(&bad, cholesky, -0.5);
  CHECK_THAT(error(bad),
             Catch::Contains("models[0].regions[0].cholesky[0][0]: diagonal must be > 0"));
}

TEST_CASE("binary gp model: huge declared counts are refused before allocating",
          "[formats][posture]") {
  ScratchDir dir;
  PostureModel grown = small_model();
  grown.options.incremental = true;  // no region or sample cap: only the file length bounds them
  const std::string good = binary(grown);
  const Layout l = layout();
  const auto error = [&](const std::string& bad) {
    test::write_file(dir.path("m.mkgp"), bad);
    return format_error_message([&] { read_gp_model_binary(dir.path("m.mkgp")); });
  };
  std::string bad = good;
  put_u32(&bad, l.joint0 + 4, 0xffffffffu);
  CHECK_THAT(error(bad), Catch::Contains("models[0].regions: truncated: needs"));
  bad = good, put_u32(&bad, l.region0_n, 0xffffffffu);
  CHECK_THAT(error(bad), Catch::Contains("models[0].regions[0].inputs: truncated: needs"));
  bad = good, put_u32(&bad, l.region0_n, 100000);
  CHECK_THAT(error(bad), Catch::Contains("models[0].regions[0].inputs: truncated: needs"));
}
