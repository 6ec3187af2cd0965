// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_gp_model.h"

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>

#include "core/errors.h"
#include "core/posture/joint_features.h"
#include "formats/format_error.h"
#include "formats/format_number.h"
#include "formats/input_name.h"
#include "formats/json_checker.h"

namespace morphkit {
namespace {

using Json = JsonChecker::Json;

std::string num(double v) {
  if (!std::isfinite(v)) throw InvalidInput("write_gp_model_json: non-finite number in the model");
  return format_number(v);
}

template <class Row>
void write_row(std::ostream& out, const Row& r, Eigen::Index count) {
  out << "[";
  for (Eigen::Index i = 0; i < count; ++i) out << (i ? ", " : "") << num(r(i));
  out << "]";
}

void write_matrix(std::ostream& out, const Eigen::MatrixXd& M, const std::string& indent,
                  bool lower = false) {
  out << "[";
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    out << (i ? ",\n" : "\n") << indent;
    write_row(out, M.row(i), lower ? i + 1 : M.cols());
  }
  if (M.rows()) out << "\n" << indent.substr(2);
  out << "]";
}

// Element paths ("models[3].regions[7].inputs[12][4]") are built only for an error message:
// built for each of the million numbers of a large model, they took about a tenth of the read.
double read_number(const JsonChecker& check, const Json& x, const std::string& at, long i,
                   long k = -1) {
  if (x.is_number()) return x.get<double>();
  const std::string row = JsonChecker::index(at, static_cast<std::size_t>(i));
  return check.number(x, k < 0 ? row : JsonChecker::index(row, static_cast<std::size_t>(k)));
}

const Json& sized_array(const JsonChecker& check, const Json& v, const std::string& at, long size,
                        long i = -1) {
  if (!v.is_array() || v.size() != static_cast<std::size_t>(size)) {
    check.array(v, i < 0 ? at : JsonChecker::index(at, static_cast<std::size_t>(i)), size);
  }
  return v;
}

Eigen::RowVectorXd read_row(const JsonChecker& check, const Json& v, const std::string& at,
                            long size) {
  sized_array(check, v, at, size);
  Eigen::RowVectorXd r(size);
  for (long i = 0; i < size; ++i) r[i] = read_number(check, v[i], at, i);
  return r;
}

Eigen::MatrixXd read_matrix(const JsonChecker& check, const Json& v, const std::string& at,
                            long rows, long cols, bool lower = false) {
  sized_array(check, v, at, rows);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(rows, cols);
  for (long i = 0; i < rows; ++i) {
    const long size = lower ? i + 1 : cols;
    const Json& row = sized_array(check, v[i], at, size, i);
    for (long k = 0; k < size; ++k) M(i, k) = read_number(check, row[k], at, i, k);
  }
  return M;
}

double positive(const JsonChecker& check, const Json& v, const std::string& at, bool zero_ok) {
  const double x = check.number(v, at);
  if (!(x > 0) && !(zero_ok && x == 0)) check.fail(at, zero_ok ? "must be >= 0" : "must be > 0");
  return x;
}

}  // namespace

void write_gp_model_json(std::ostream& out, const PostureModel& model) {
  if (model.joints.size() != static_cast<std::size_t>(kJointCount)) {
    throw InvalidInput("write_gp_model_json: the model needs 20 joints");
  }
  const PostureModelOptions& o = model.options;
  out << "{\n  \"type\": \"posture_model\",\n  \"version\": 2,\n  \"options\": {\"regions\": "
      << o.mixture.regions << ", \"samples\": " << o.mixture.samples
      << ", \"nearest\": " << o.mixture.nearest << ", \"budget_kl\": " << num(o.mixture.budget_kl)
      << ", \"seed\": " << o.mixture.seed
      << ", \"max_iterations\": " << o.mixture.fit.max_iterations
      << ", \"full\": " << (o.full ? "true" : "false")
      << (o.incremental ? ", \"incremental\": true" : "") << "},\n  \"joints\": [";
  for (int j = 0; j < kJointCount; ++j) out << (j ? ", \"" : "\"") << kJointNames[j] << "\"";
  out << "],\n  \"reference_skeleton\": ";
  write_matrix(out, model.reference, "    ");
  out << ",\n  \"models\": [";
  for (int j = 0; j < kJointCount; ++j) {
    const LocalGpMixture& mix = model.joints[j];
    out << (j ? ",\n" : "\n") << "    {\"joint\": \"" << kJointNames[j]
        << "\", \"feature_dimension\": " << mix.regions()[0].centre.size() << ", \"regions\": [";
    for (std::size_t q = 0; q < mix.regions().size(); ++q) {
      const LocalGpMixture::Region& r = mix.regions()[q];
      const GpHyperparameters& h = r.gp.hyperparameters();
      const std::string in = "          ";
      out << (q ? ",\n" : "\n") << "      {\n        \"centre\": ";
      write_row(out, r.centre, r.centre.size());
      out << ",\n        \"theta0\": " << num(h.theta0) << ", \"theta1\": " << num(h.theta1)
          << ", \"beta\": " << num(h.beta) << ",\n        \"w\": ";
      write_row(out, h.w, h.w.size());
      out << ",\n        \"inputs\": ";
      write_matrix(out, r.gp.inputs(), in);
      out << ",\n        \"targets\": ";
      write_matrix(out, r.gp.targets(), in);
      out << ",\n        \"cholesky\": ";
      write_matrix(out, r.gp.cholesky(), in, true);
      out << ",\n        \"alpha\": ";
      write_matrix(out, r.gp.alpha(), in);
      out << "\n      }";
    }
    out << "\n    ]}";
  }
  out << "\n  ]\n}\n";
}

PostureModel read_gp_model_json(const std::string& path) {
  const std::string name = input_name(path);
  const JsonChecker check(name);
  std::ifstream file;
  if (path != "-") {
    file.open(path, std::ios::binary);
    if (!file) throw FormatError(name, "cannot open file");
  }
  const Json root = check.parse(path == "-" ? std::cin : file, kMaxGpModelJsonBytes);
  check.object(root, "");
  if (check.string(check.member(root, "", "type"), "type") != "posture_model") {
    check.fail("type", "expected \"posture_model\"");
  }
  // Version 2 added the two tracking-state features of joint_features().
  const Json& version = check.member(root, "", "version");
  if (version == 1) {
    check.fail("version",
               "a version 1 model, without the tracking-state features of version 2: "
               "train it again with posture-train");
  }
  check.version(root, true, 2);
  PostureModel model;
  const Json& o = check.object(check.member(root, "", "options"), "options");
  LocalGpMixtureOptions& mo = model.options.mixture;
  mo.regions = check.integer(check.member(o, "options", "regions"), "options.regions", 1, 1000000);
  mo.samples = check.integer(check.member(o, "options", "samples"), "options.samples", 0, 1000000);
  mo.nearest = check.integer(check.member(o, "options", "nearest"), "options.nearest", 1, 1000000);
  mo.budget_kl =
      positive(check, check.member(o, "options", "budget_kl"), "options.budget_kl", true);
  mo.seed = static_cast<std::uint64_t>(
      check.integer(check.member(o, "options", "seed"), "options.seed", 0, 2147483647));
  mo.fit.max_iterations = check.integer(check.member(o, "options", "max_iterations"),
                                        "options.max_iterations", 0, 1000000);
  const Json& full = check.member(o, "options", "full");
  if (!full.is_boolean()) check.fail("options.full", "expected true or false");
  model.options.full = full.get<bool>();
  if (o.contains("incremental")) {
    if (!o.at("incremental").is_boolean())
      check.fail("options.incremental", "expected true or false");
    model.options.incremental = o.at("incremental").get<bool>();
  }
  const bool grown = model.options.incremental;

  const Json& joints = check.array(check.member(root, "", "joints"), "joints", kJointCount);
  for (int j = 0; j < kJointCount; ++j) {
    const std::string at = JsonChecker::index("joints", j);
    if (check.string(joints[j], at) != kJointNames[j]) {
      check.fail(at, "expected \"" + std::string(kJointNames[j]) + "\" (SDK order)");
    }
  }
  model.reference = read_matrix(check, check.member(root, "", "reference_skeleton"),
                                "reference_skeleton", kJointCount, 3);
  const Json& models = check.array(check.member(root, "", "models"), "models", kJointCount);
  for (int j = 0; j < kJointCount; ++j) {
    const std::string at = JsonChecker::index("models", j);
    const Json& m = check.object(models[j], at);
    if (check.string(check.member(m, at, "joint"), at + ".joint") != kJointNames[j]) {
      check.fail(at + ".joint", "expected \"" + std::string(kJointNames[j]) + "\"");
    }
    const int d = joint_feature_dimension(j);
    check.integer(check.member(m, at, "feature_dimension"), at + ".feature_dimension", d, d);
    const std::string rat = at + ".regions";
    const Json& regions = grown ? check.array(check.member(m, at, "regions"), rat)
                                : check.array(check.member(m, at, "regions"), rat, mo.regions);
    if (grown && static_cast<int>(regions.size()) < mo.regions) {
      check.fail(rat, "fewer regions than options.regions");
    }
    std::vector<LocalGpMixture::Region> rs;
    for (std::size_t q = 0; q < regions.size(); ++q) {
      const std::string qa = JsonChecker::index(rat, q);
      const Json& r = check.object(regions[q], qa);
      const auto f = [&](const char* key) { return qa + "." + key; };
      GpHyperparameters h;
      h.theta0 = positive(check, check.member(r, qa, "theta0"), f("theta0"), false);
      h.theta1 = positive(check, check.member(r, qa, "theta1"), f("theta1"), true);
      h.beta = positive(check, check.member(r, qa, "beta"), f("beta"), false);
      h.w = read_row(check, check.member(r, qa, "w"), f("w"), d).transpose();
      for (int k = 0; k < d; ++k) {
        if (!(h.w[k] > 0)) check.fail(JsonChecker::index(f("w"), k), "must be > 0");
      }
      const Eigen::RowVectorXd centre =
          read_row(check, check.member(r, qa, "centre"), f("centre"), d);
      const Json& inputs = check.array(check.member(r, qa, "inputs"), f("inputs"));
      const long n = static_cast<long>(inputs.size());
      if (n < 1) check.fail(f("inputs"), "a local model needs at least one sample");
      if (mo.samples > 0 && !model.options.full && !grown && n > mo.samples) {
        check.fail(f("inputs"), "more samples than options.samples");
      }
      Eigen::MatrixXd X = read_matrix(check, inputs, f("inputs"), n, d);
      Eigen::MatrixXd Y = read_matrix(check, check.member(r, qa, "targets"), f("targets"), n, 3);
      Eigen::MatrixXd L =
          read_matrix(check, check.member(r, qa, "cholesky"), f("cholesky"), n, n, true);
      for (long i = 0; i < n; ++i) {
        if (!(L(i, i) > 0))
          check.fail(JsonChecker::index(JsonChecker::index(f("cholesky"), i), i),
                     "diagonal must be > 0");
      }
      Eigen::MatrixXd A = read_matrix(check, check.member(r, qa, "alpha"), f("alpha"), n, 3);
      rs.push_back({centre, GaussianProcess::from_parts(std::move(X), std::move(Y), std::move(h),
                                                        std::move(L), std::move(A))});
    }
    model.joints.emplace_back(std::move(rs), mo.nearest);
  }
  return model;
}

}  // namespace morphkit
