// SPDX-License-Identifier: GPL-3.0-or-later
// posture-train: trains the local-GP posture model on Kinect/mocap pairs
// (docs/man/posture-train.md).
#include <chrono>
#include <sstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/posture/train_posture_model.h"
#include "formats/format_number.h"
#include "formats/pair_list.h"
#include "formats/report.h"
#include "formats/skeleton_csv.h"
#include "formats/write_file_atomically.h"
#include "formats/write_gp_model.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/progress_bar.h"
#include "tools/common/run_tool.h"
#include "tools/posture-train/args.h"

namespace morphkit::tools::posture_train {
namespace {

constexpr const char* kTool = "posture-train";

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i + 1 < a.pairs.size(); i += 2)
    pairs.emplace_back(a.pairs[i], a.pairs[i + 1]);
  if (!a.list.empty()) {
    for (auto& p : read_pair_list(a.list)) pairs.push_back(std::move(p));
  }
  std::vector<Skeleton> kinect, mocap;
  std::vector<JointStates> states;
  for (const auto& [k, m] : pairs) {
    const SkeletonSequence ks = read_skeleton_csv(k), ms = read_skeleton_csv(m);
    if (ks.skeletons.size() != ms.skeletons.size()) {
      throw InvalidInput(k + ": " + std::to_string(ks.skeletons.size()) + " rows but " + m +
                         " has " + std::to_string(ms.skeletons.size()) +
                         " (hint: row i of a Kinect file pairs with row i of its mocap file)");
    }
    kinect.insert(kinect.end(), ks.skeletons.begin(), ks.skeletons.end());
    if (ks.states.empty()) {  // no <Joint>_state columns: every joint tracked
      states.insert(states.end(), ks.skeletons.size(), JointStates::Constant(2));
    } else {
      states.insert(states.end(), ks.states.begin(), ks.states.end());
    }
    mocap.insert(mocap.end(), ms.skeletons.begin(), ms.skeletons.end());
    log.info("read " + std::to_string(ks.skeletons.size()) + " frames from " + k + " and " + m);
  }
  const std::string inputs =
      pairs.size() == 1 ? pairs[0].first
                        : pairs[0].first + " and " + std::to_string(pairs.size() - 1) + " more";

  std::vector<JointTrainingStats> stats;
  ProgressBar bar(log, "training");
  const auto start = std::chrono::steady_clock::now();
  const PostureModel model = with_input_context(
      inputs,
      [&] { return train_posture_model(kinect, states, mocap, a.model, &stats, bar.callback()); },
      "use more frames or a smaller --regions");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();

  std::ostringstream json;
  write_gp_model(json, model, a.output);  // binary for a .mkgp name, JSON otherwise
  Report r;
  r.set("tool", kTool);
  r.set("pairs", static_cast<int>(pairs.size()));
  r.set("frames", static_cast<int>(kinect.size()));
  r.set("options.regions", model.options.mixture.regions);
  r.set("options.samples", model.options.mixture.samples);
  r.set("options.nearest", model.options.mixture.nearest);
  r.set("options.budget_kl", model.options.mixture.budget_kl);
  r.set("options.seed", a.seed);
  r.set("options.full", model.options.full);
  int used = 0, pruned = 0;
  for (int j = 0; j < kJointCount; ++j) {
    const std::string key = "joints." + std::string(kJointNames[j]) + ".";
    const LocalGpMixtureStats& s = stats[j].mixture;
    r.set(key + "samples", s.samples);
    r.set(key + "used", s.used);
    r.set(key + "pruned", s.pruned);
    r.set(key + "mean_log_likelihood", s.mean_log_likelihood);
    r.set(key + "iterations", s.iterations);
    r.set(key + "seconds", stats[j].seconds);
    used += s.used, pruned += s.pruned;
    log.detail(std::string(kJointNames[j]) + ": " + std::to_string(s.used) + " samples used, " +
               std::to_string(s.pruned) + " pruned, mean LML " +
               format_number(s.mean_log_likelihood) + ", " + format_number(stats[j].seconds) +
               " s");
  }
  r.set("used", used);
  r.set("pruned", pruned);
  r.set("model_bytes", json.str().size());
  r.set("seconds", seconds);  // wall time: the one non-deterministic field, never in the model
  log.info("trained " + std::to_string(kJointCount) + " joints on " +
           std::to_string(kinect.size()) + " frames in " + format_number(seconds) + " s; " +
           std::to_string(pruned) + " samples pruned by budgeting");

  if (!a.report.empty()) write_bytes_atomically(a.report, r.to_json());
  write_bytes_atomically(a.output, json.str());
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::posture_train

int main(int argc, char** argv) {
  using namespace morphkit::tools::posture_train;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Train the local-GP posture model on Kinect/mocap skeleton pairs", argc, argv,
      [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
