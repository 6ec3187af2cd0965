// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/posture-eval/args.h"

#include "core/posture/skeleton.h"

#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::posture_eval {

void add_args(CLI::App& app, Args& a) {
  app.add_option("FILES", a.files,
                 "Skeleton CSVs to evaluate (corrected or raw Kinect), then the truth CSV")
      ->required()
      ->expected(1, 1000000)
      ->check(input_file());
  app.add_option("--report", a.report, "Write the errors (cm) overall, per joint and per frame")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--plot", a.plot, "Draw the per-frame error of every input (PNG)")
      ->type_name("FILE.png")
      ->check(output_file());
  app.add_option("--trajectory", a.trajectory, "Draw a joint's x, y, z against the truth (PNG)")
      ->type_name("JOINT FILE.png")
      ->type_size(2)
      ->expected(0, 1);
  app.add_flag("--no-truth", a.no_truth,
               "No ground truth: FILES are the raw Kinect CSV then its corrections; print bone "
               "variation, left/right asymmetry, jitter and displacement from the first");
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    if (a.no_truth && (!a.plot.empty() || !a.trajectory.empty())) {
      throw CLI::ValidationError("--no-truth", "no --plot or --trajectory (they need a truth)");
    }
    if (!a.no_truth && a.files.size() < 2) {
      throw CLI::ValidationError("FILES", "needs an input and the truth (or --no-truth)");
    }
    if (!a.trajectory.empty() && joint_index(a.trajectory[0]) < 0) {
      throw CLI::ValidationError(
          "--trajectory",
          "unknown joint '" + a.trajectory[0] + "' (expected a Kinect v1 name, e.g. HandRight)");
    }
    require_one_dash(Dash::stdin_input, "FILES", a.files);
    if ((a.report == "-") + (a.plot == "-") > 0 ||
        (!a.trajectory.empty() && a.trajectory[1] == "-")) {
      throw CLI::ValidationError("--report, --plot, --trajectory",
                                 "write to files (stdout holds the table)");
    }
  });
}

}  // namespace morphkit::tools::posture_eval
