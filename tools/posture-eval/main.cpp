// SPDX-License-Identifier: GPL-3.0-or-later
// posture-eval: the reconstruction error of thesis eq. 5.23 of skeleton CSVs against the truth,
// as a table, JSON and charts (docs/man/posture-eval.md).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "formats/json_posture_evaluation.h"
#include "formats/line_chart_picture.h"
#include "formats/plausibility_report.h"
#include "formats/skeleton_csv.h"
#include "formats/write_file_atomically.h"
#include "tools/common/input_context.h"
#include "tools/common/run_tool.h"
#include "tools/posture-eval/args.h"

namespace morphkit::tools::posture_eval {
namespace {

constexpr const char* kTool = "posture-eval";

// A legend label: the file name without folder and .csv.
std::string stem(const std::string& file) {
  std::string s = file.substr(file.find_last_of('/') + 1);
  if (s.size() > 4 && s.compare(s.size() - 4, 4, ".csv") == 0) s.resize(s.size() - 4);
  return s == "-" ? "stdin" : s;
}

std::string cell(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%9.3f", metres * 100);
  return text;
}

// --no-truth: plausibility figures of every file, displacements from the first.
int run_no_truth(const Args& a) {
  std::vector<PlausibilityOfFile> results;
  std::vector<Skeleton> raw;
  for (const std::string& file : a.files) {
    const std::vector<Skeleton> s = read_skeleton_csv(file).skeletons;
    if (raw.empty()) raw = s;
    results.push_back(
        {file, with_input_context(file, [&] { return skeleton_plausibility(s, &raw); })});
  }
  if (!a.report.empty()) {
    write_file_atomically(
        a.report, [&](std::ostream& o) { write_plausibility_json(o, a.files[0], results); });
  }
  std::cout << plausibility_table(results) << std::flush;
  return 0;
}

int run(const Args& a) {
  if (a.no_truth) return run_no_truth(a);
  const std::string& truth_file = a.files.back();
  const std::vector<Skeleton> truth = read_skeleton_csv(truth_file).skeletons;
  std::vector<EvaluatedPostures> inputs;
  std::vector<std::vector<Skeleton>> sequences;
  for (std::size_t i = 0; i + 1 < a.files.size(); ++i) {
    sequences.push_back(read_skeleton_csv(a.files[i]).skeletons);
    inputs.push_back({a.files[i], with_input_context(a.files[i], [&] {
                        return posture_error_profile(sequences.back(), truth);
                      })});
  }
  std::string table = "error (cm, eq. 5.23)  file\n";
  for (const EvaluatedPostures& e : inputs)
    table += "  " + cell(e.profile.overall) + "  " + e.file + "\n";
  table += "\njoint (cm)      ";
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    char head[16];
    std::snprintf(head, sizeof head, "%9s", ("[" + std::to_string(i + 1) + "]").c_str());
    table += head;
  }
  table += "\n";
  for (int j = 0; j < kJointCount; ++j) {
    char name[20];
    std::snprintf(name, sizeof name, "%-16s", std::string(kJointNames[j]).c_str());
    table += name;
    for (const EvaluatedPostures& e : inputs) table += cell(e.profile.joints[j]);
    table += "\n";
  }
  // The constant part of the error: a bias no per-frame correction can see.
  table += "\nmean offset (cm)        x        y        z  error without it\n";
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    char head[24];
    std::snprintf(head, sizeof head, "%-16s", ("[" + std::to_string(i + 1) + "]").c_str());
    const PostureErrorProfile& p = inputs[i].profile;
    table += head + cell(p.mean_offset[0]) + cell(p.mean_offset[1]) + cell(p.mean_offset[2]) +
             "  " + cell(p.without_mean_offset) + "\n";
  }
  if (!a.report.empty()) {
    write_file_atomically(
        a.report, [&](std::ostream& o) { write_posture_evaluation_json(o, truth_file, inputs); });
  }
  if (!a.plot.empty()) {
    std::vector<LineSeries> series;
    for (const EvaluatedPostures& e : inputs) {
      LineSeries s{stem(e.file), {}, false};
      for (double v : e.profile.frames) s.y.push_back(v * 100);
      series.push_back(std::move(s));
    }
    write_line_chart_picture(a.plot, series,
                             {900, 420, "per-frame error (eq. 5.23)", "frame", "cm"});
  }
  if (!a.trajectory.empty()) {
    const int joint = joint_index(a.trajectory[0]);
    std::vector<LineSeries> series;
    const auto add = [&](const std::string& label, const std::vector<Skeleton>& s, bool dashed) {
      const int colour = static_cast<int>(series.size() / 3);
      for (int c = 0; c < 3; ++c) {
        LineSeries l{label + " " + "xyz" [c], {}, dashed, colour};
        for (const Skeleton& f : s) l.y.push_back(f(joint, c));
        series.push_back(std::move(l));
      }
    };
    for (std::size_t i = 0; i < sequences.size(); ++i) add(stem(a.files[i]), sequences[i], false);
    add("truth", truth, true);
    // Three legend entries per input: the picture grows so that they all fit.
    const int height = std::min(8192, std::max(420, 160 + 40 * static_cast<int>(series.size())));
    write_line_chart_picture(a.trajectory[1], series,
                             {900, height, a.trajectory[0] + " trajectory", "frame", "m"});
  }
  std::cout << table << std::flush;
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::posture_eval

int main(int argc, char** argv) {
  using namespace morphkit::tools::posture_eval;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Reconstruction error (thesis eq. 5.23) of skeleton CSVs against the truth", argc,
      argv, [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
