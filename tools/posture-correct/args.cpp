// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/posture-correct/args.h"

#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::posture_correct {

void add_args(CLI::App& app, Args& a) {
  PostureCorrectorOptions& c = a.corrector;
  app.add_option(
         "MODEL", a.model,
         "Posture model from posture-train, JSON or .mkgp (none with --method holt or one-euro)")
      ->check(input_file());
  app.add_option("KINECT", a.kinect, "Kinect skeleton CSV (- is stdin, the default)")
      ->check(input_file());
  app.add_option("-o,--output", a.output, "Corrected skeleton CSV (- is stdout, the default)")
      ->type_name("FILE")
      ->check(output_file());
  app.add_flag("--with-reliability", a.with_reliability,
               "Add a <Joint>_reliability column per joint");
  app.add_option("--w-spatial", c.weights.spatial, "w_S, weight of the spatial term")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--w-temporal", c.weights.temporal, "w_T, weight of the temporal term")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--w-reliability", c.weights.reliability, "w_R, weight of the reliability term")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_flag("--fixed-weights", a.fixed_weights,
               "Weigh the terms by w_S, w_T, w_R alone, not by their per-joint precisions");
  app.add_option("--temporal-memory", c.temporal_memory,
                 "Update rate of the temporal term's running variance, per frame")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  app.add_option("--temporal-damping", c.temporal_damping,
                 "lambda: temporal target (1 + lambda) M[t-1] - lambda M[t-2]; 1 = eq. 5.20")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--nearest", c.nearest, "L, local models combined per prediction")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_flag("--thesis-weights", a.thesis_weights,
               "Weigh the L local models by the similarity of eqs. 5.10-5.13");
  app.add_option("--method", a.method,
                 "gp (the model's local GPs), a model baseline: mean-offset, knn, or a filter "
                 "without a model: holt (Kinect SDK smoothing), one-euro")
      ->check(CLI::IsMember({"gp", "mean-offset", "knn", "holt", "one-euro"}, CLI::ignore_case))
      ->capture_default_str();
  app.add_option("--holt-smoothing", a.holt.smoothing, "--method holt: fSmoothing")
      ->check(CLI::Range(0.0, 0.999))
      ->capture_default_str();
  app.add_option("--holt-correction", a.holt.correction, "--method holt: fCorrection")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--holt-prediction", a.holt.prediction, "--method holt: fPrediction, frames")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  app.add_option("--holt-jitter-radius", a.holt.jitter_radius,
                 "--method holt: fJitterRadius, metres")
      ->check(CLI::Range(1e-6, 10.0))
      ->capture_default_str();
  app.add_option("--holt-max-deviation", a.holt.max_deviation,
                 "--method holt: fMaxDeviationRadius, metres")
      ->check(CLI::Range(1e-6, 10.0))
      ->capture_default_str();
  app.add_option("--min-cutoff", a.one_euro.min_cutoff, "--method one-euro: cutoff at rest, Hz")
      ->check(CLI::Range(1e-6, 1000.0))
      ->capture_default_str();
  app.add_option("--beta", a.one_euro.beta, "--method one-euro: cutoff increase per m/s, Hz")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--derivative-cutoff", a.one_euro.derivative_cutoff,
                 "--method one-euro: cutoff of the speed estimate, Hz")
      ->check(CLI::Range(1e-6, 1000.0))
      ->capture_default_str();
  app.add_option("--rate", a.one_euro.rate, "--method one-euro: frames per second")
      ->check(CLI::Range(1e-3, 1e6))
      ->capture_default_str();
  app.add_option("--neighbours", c.neighbours, "k of --method knn")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--calibration-frames", c.calibration_frames,
                 "Frames whose tracked bone lengths calibrate the kinematic reliability")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--novelty-scale", c.novelty_scale,
                 "Spatial variance times max(1, novelty / this): far from the training data the "
                 "correction falls back to the observation (0: off)")
      ->check(CLI::Range(0.0, 1e12))
      ->capture_default_str();
  app.add_option("--fallback-novelty", c.fallback_novelty,
                 "Each joint's correction times min(1, this / novelty): beyond this novelty it "
                 "shrinks toward the observation (0: off)")
      ->check(CLI::Range(0.0, 1e12))
      ->capture_default_str();
  app.add_flag("--smooth-output", c.smooth_output,
               "Pass the corrected stream through a one-euro filter (--min-cutoff, --beta, ...)");
  app.add_option("--offset-cutoff", c.offset_cutoff,
                 "One-euro filter on the correction offset (not the posture): cutoff at rest, Hz "
                 "(0: off)")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  app.add_option("--offset-beta", c.offset_beta,
                 "The offset filter's cutoff increase per m/s of the offset's speed, Hz")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--min-reliability", c.min_reliability,
                 "Each observation pulls with at least this reliability (E_R), [0, 1]")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_flag("--stretchy-bones{false}", c.rigid_bones,
               "Leave the bone lengths as the joint offsets make them (no rigid, symmetric fit)");
  app.add_flag("--streaming", a.streaming,
               "Correct each frame as it is read, the subject's bones from the frames so far "
               "(always for stdin; a file is otherwise read whole first and the bones estimated "
               "from every frame)");
  app.add_flag("--reference-output{false}", c.subject_lengths,
               "Keep the model's reference bone lengths in the output, not the subject's");
  app.add_flag("--reference-lengths", c.reference_lengths,
               "Calibrate with the model's reference bone lengths instead");
  app.add_flag("--incremental", c.incremental,
               "Learn from confident frames while correcting (Algorithm 5.2)");
  app.add_option("--confident-reliability", c.incremental_reliability,
                 "--incremental: minimum joint reliability")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--confident-variance", c.incremental_variance,
                 "--incremental: maximum posterior variance of the corrected offset, m^2")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  app.add_option("--new-region-similarity", c.new_region_similarity,
                 "--incremental: start a new local model below this similarity (w_similar)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--max-region-samples", c.max_region_samples,
                 "--incremental: a local model takes no samples past this many")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--save-model", a.save_model,
                 "Write the (incrementally updated) model: binary for a .mkgp name, else JSON")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--report", a.report, "Write a summary JSON")
      ->type_name("FILE")
      ->check(output_file());
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    const std::string method = CLI::detail::to_lower(a.method);
    a.filter = method == "holt"       ? Filter::kHolt
               : method == "one-euro" ? Filter::kOneEuro
                                      : Filter::kNone;
    if (a.filter != Filter::kNone) {
      // The one positional is the Kinect CSV.
      if (!a.model.empty() && a.kinect != "-") {
        throw CLI::ValidationError("MODEL", "--method " + method + " takes no model");
      }
      if (!a.model.empty()) a.kinect = a.model;
      a.model.clear();
      if (a.with_reliability || a.corrector.incremental || !a.save_model.empty()) {
        throw CLI::ValidationError("--method " + method,
                                   "no --with-reliability, --incremental or --save-model");
      }
    } else if (a.model.empty()) {
      throw CLI::ValidationError("MODEL", "is required (unless --method holt or one-euro)");
    }
    a.corrector.output_filter = a.one_euro;
    a.corrector.spatial = method == "mean-offset" ? SpatialPredictor::kMeanOffset
                          : method == "knn"       ? SpatialPredictor::kNearestNeighbours
                                                  : SpatialPredictor::kGp;
    require_one_dash(Dash::stdin_input, "MODEL, KINECT", {a.model, a.kinect});
    require_one_dash(Dash::stdout_output, "-o, --report, --save-model",
                     {a.output, a.report, a.save_model});
    if (a.thesis_weights) a.corrector.mixture_weights = MixtureWeights::kSimilarity;
    if (a.fixed_weights) a.corrector.precision_weights = false;
  });
}

}  // namespace morphkit::tools::posture_correct
