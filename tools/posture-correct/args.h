// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// posture-correct's command line (docs/man/posture-correct.md).
#include <map>
#include <string>

#include <CLI/CLI.hpp>

#include "core/posture/posture_corrector.h"
#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::posture_correct {

struct Args {
  std::string model;              ///< MODEL.json (positional)
  std::string kinect = "-";       ///< KINECT.csv (positional, default stdin)
  std::string output = "-";       ///< -o: corrected skeleton CSV
  std::string report;             ///< --report: summary JSON; "" writes none
  std::string save_model;         ///< --save-model: the updated model; "" writes none
  bool with_reliability = false;  ///< --with-reliability
  bool thesis_weights = false;    ///< --thesis-weights: eq. 5.10-5.13 mixture weights
  bool fixed_weights = false;     ///< --fixed-weights: no per-joint precisions
  PostureCorrectorOptions corrector;
  int verbosity = 0;
};

inline void add_args(CLI::App& app, Args& a) {
  PostureCorrectorOptions& c = a.corrector;
  app.add_option("MODEL", a.model, "Posture model JSON from posture-train")
      ->required()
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
  app.add_option("--method", c.spatial, "Spatial prediction: gp, or a baseline: mean-offset, knn")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, SpatialPredictor>{{"gp", SpatialPredictor::kGp},
                                                  {"mean-offset", SpatialPredictor::kMeanOffset},
                                                  {"knn", SpatialPredictor::kNearestNeighbours}},
          CLI::ignore_case))
      ->default_str("gp");
  app.add_option("--neighbours", c.neighbours, "k of --method knn")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--calibration-frames", c.calibration_frames,
                 "Frames whose tracked bone lengths calibrate the kinematic reliability")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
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
  app.add_option("--save-model", a.save_model, "Write the (incrementally updated) model JSON")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--report", a.report, "Write a summary JSON")
      ->type_name("FILE")
      ->check(output_file());
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    if (a.model == "-" && a.kinect == "-") {
      throw CLI::ValidationError("MODEL, KINECT", "at most one input can be - (stdin)");
    }
    if ((a.output == "-") + (a.report == "-") + (a.save_model == "-") > 1) {
      throw CLI::ValidationError("-o, --report, --save-model",
                                 "at most one of them can be - (stdout)");
    }
    if (a.thesis_weights) a.corrector.mixture_weights = MixtureWeights::kSimilarity;
    if (a.fixed_weights) a.corrector.precision_weights = false;
  });
}

}  // namespace morphkit::tools::posture_correct
