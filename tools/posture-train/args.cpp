// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/posture-train/args.h"

#include <cstdint>

#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::posture_train {

void add_args(CLI::App& app, Args& a) {
  app.add_option("--pair", a.pairs, "A Kinect skeleton CSV and its mocap CSV (repeatable)")
      ->type_name("KINECT MOCAP")
      ->type_size(2)
      ->expected(0, 1000000)
      ->check(input_file());
  app.add_option("--list", a.list, "A file listing pairs, one 'KINECT MOCAP' per line")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("-o,--output", a.output, "Model to write, binary for .mkgp (- is stdout)")
      ->type_name("FILE")
      ->required()
      ->check(output_file());
  app.add_option("--regions", a.model.mixture.regions, "Q, k-means regions per joint")
      ->type_name("Q")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--samples", a.model.mixture.samples, "S, samples per local GP at most")
      ->type_name("S")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--nearest", a.model.mixture.nearest, "L, local models combined per prediction")
      ->type_name("L")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--budget", a.model.mixture.budget_kl,
                 "Posture budgeting: drop samples whose leave-one-out KL divergence is below KL "
                 "nats (0: keep all)")
      ->type_name("KL")
      ->check(CLI::Range(0.0, 1.0e6))
      ->capture_default_str();
  app.add_option("--seed", a.seed, "k-means++ seed")
      ->type_name("N")
      ->check(CLI::Range(0, 2147483647))
      ->capture_default_str();
  app.add_option("--max-iterations", a.model.mixture.fit.max_iterations,
                 "L-BFGS-B iterations at most per local GP fit")
      ->type_name("N")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  app.add_flag("--full", a.model.full, "Train one full GP per joint (the baseline; slow)");
  app.add_option("--report", a.report, "Write per-joint training statistics as JSON")
      ->type_name("FILE")
      ->check(output_file());
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    if (a.pairs.empty() && a.list.empty()) {
      throw CLI::ValidationError("--pair, --list", "give at least one --pair or a --list");
    }
    if (a.pairs.size() % 2 != 0) {
      throw CLI::ValidationError("--pair", "needs two files, KINECT.csv MOCAP.csv");
    }
    std::vector<std::string> inputs = a.pairs;
    inputs.push_back(a.list);
    require_one_dash(Dash::stdin_input, "--pair, --list", inputs);
    require_one_dash(Dash::stdout_output, "-o, --report", {a.output, a.report});
    a.model.mixture.seed = static_cast<std::uint64_t>(a.seed);
  });
}

}  // namespace morphkit::tools::posture_train
