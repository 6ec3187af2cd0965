// SPDX-License-Identifier: GPL-3.0-or-later
// The local mixture's fit and prediction choices (local_gp_mixture.h): the constant prior mean
// of each local model, the isotropic kernel, and the robust (leave-one-out) fit.
#include "core/posture/local_gp_mixture.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/posture/random.h"

using namespace morphkit;

namespace {

// y = (0.05 + 0.1 x_0, -0.02, 0.03) plus 1 mm noise, x in a 4-D unit cube scaled to 0.1.
void line(Random& r, int n, Eigen::MatrixXd* X, Eigen::MatrixXd* Y) {
  X->resize(n, 4), Y->resize(n, 3);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) (*X)(i, k) = 0.1 * r.uniform();
    (*Y)(i, 0) = 0.05 + 0.1 * (*X)(i, 0) + 0.001 * r.normal();
    (*Y)(i, 1) = -0.02 + 0.001 * r.normal();
    (*Y)(i, 2) = 0.03 + 0.001 * r.normal();
  }
}

}  // namespace

TEST_CASE("local mixture: far from every sample a local model predicts its mean offset",
          "[posture][gp]") {
  Random r(3);
  Eigen::MatrixXd X, Y;
  line(r, 40, &X, &Y);
  LocalGpMixtureOptions o;
  o.regions = 2, o.samples = 0, o.nearest = 2;
  LocalGpMixture mixture = LocalGpMixture::train(X, Y, o);
  const Eigen::RowVectorXd far = Eigen::RowVectorXd::Constant(4, 5.0);
  Eigen::RowVectorXd mean;
  double variance = 0, noise = 0;
  mixture.predict(far, &mean, &variance, &noise);
  // Each region's prior mean is the mean of its targets: the prediction lies between them and
  // is nowhere near the zero offset of a zero-mean GP.
  const Eigen::RowVectorXd a = mixture.regions()[0].gp.targets().colwise().mean();
  const Eigen::RowVectorXd b = mixture.regions()[1].gp.targets().colwise().mean();
  for (int c = 0; c < 3; ++c) {
    CHECK(mean[c] >= std::min(a[c], b[c]) - 1e-9);
    CHECK(mean[c] <= std::max(a[c], b[c]) + 1e-9);
  }
  CHECK(std::abs(mean[1] + 0.02) < 0.002);
  CHECK(noise > 0);
  // The stored processes themselves are zero-mean (eq. 5.8): far away they fall back to 0.
  for (const auto& region : mixture.regions()) {
    Eigen::RowVectorXd zero_mean;
    region.gp.predict(far, &zero_mean, nullptr);
    CHECK(zero_mean.norm() < 0.02);
  }
  // Near a training input the mixture follows the data, not the region means.
  Eigen::RowVectorXd near;
  mixture.predict(X.row(5), &near, nullptr);
  CHECK((near - Y.row(5)).norm() < 0.01);
}

TEST_CASE("local mixture: the isotropic kernel has one length scale, ARD one per input",
          "[posture][gp]") {
  Random r(4);
  Eigen::MatrixXd X, Y;
  line(r, 30, &X, &Y);
  LocalGpMixtureOptions o;
  o.regions = 1, o.samples = 0;
  LocalGpMixtureStats stats;
  const LocalGpMixture iso = LocalGpMixture::train(X, Y, o, &stats);
  const Eigen::VectorXd& w = iso.regions()[0].gp.hyperparameters().w;
  CHECK(stats.isotropic == 1);
  CHECK((w.array() == w[0]).all());
  o.kernel = KernelWeights::kArd;
  const LocalGpMixture ard = LocalGpMixture::train(X, Y, o, &stats);
  CHECK(stats.isotropic == 0);
  const Eigen::VectorXd& v = ard.regions()[0].gp.hyperparameters().w;
  CHECK(v.maxCoeff() > v.minCoeff());
  // Both predict a training input to within a few noise deviations.
  Eigen::RowVectorXd m;
  iso.predict(X.row(3), &m, nullptr);
  CHECK((m - Y.row(3)).norm() < 0.01);
}

TEST_CASE("local mixture: the robust fit drops a contradicted sample, the full model none",
          "[posture][gp]") {
  Random r(5);
  Eigen::MatrixXd X, Y;
  line(r, 60, &X, &Y);
  Y.row(7) += Eigen::RowVector3d(0.3, 0, -0.3);  // a left/right swap among ordinary frames
  LocalGpMixtureOptions o;
  o.regions = 2, o.samples = 0;
  LocalGpMixtureStats stats;
  const LocalGpMixture robust = LocalGpMixture::train(X, Y, o, &stats);
  CHECK(stats.outliers >= 1);
  CHECK(stats.used == 60 - stats.outliers);
  bool kept = false;
  for (const auto& region : robust.regions())
    for (Eigen::Index i = 0; i < region.gp.targets().rows(); ++i)
      kept = kept || (region.gp.targets().row(i) - Y.row(7)).norm() < 1e-12;
  CHECK_FALSE(kept);
  Eigen::RowVectorXd m;
  robust.predict(X.row(7), &m, nullptr);
  CHECK((m - (Y.row(7) - Eigen::RowVectorXd(Eigen::RowVector3d(0.3, 0, -0.3)))).norm() < 0.02);
  o.regions = 1;
  LocalGpMixture::train(X, Y, o, &stats);
  CHECK(stats.outliers == 0);
  CHECK(stats.used == 60);
}

TEST_CASE("local mixture: novelty grows away from the samples; an early stop changes no verdict",
          "[posture][gp]") {
  Eigen::MatrixXd X, Y;
  Random r(5);
  line(r, 60, &X, &Y);
  const LocalGpMixture mixture = LocalGpMixture::train(X, Y, [] {
    LocalGpMixtureOptions three;  // regions, all samples, the two nearest per query
    three.regions = 3, three.samples = 0, three.nearest = 2, three.outlier_z = 0;
    return three;
  }());
  CHECK(mixture.novelty(X.row(7)) == 0);  // a stored input (outlier_z 0 keeps every sample)
  double before = 0;
  for (double shift : {0.02, 0.1, 0.5, 2.0}) {
    const Eigen::RowVectorXd x = X.row(7).array() + shift;
    const double exact = mixture.novelty(x);
    CHECK(exact > before);
    before = exact;
    for (double enough : {0.5, 4.0, 64.0, 1e6}) {
      const double early = mixture.novelty(x, enough);
      if (exact > enough) {
        CHECK(early == exact);
      } else {
        CHECK(early <= enough);
        CHECK(early >= exact);
      }
    }
  }
}
