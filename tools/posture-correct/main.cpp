// SPDX-License-Identifier: GPL-3.0-or-later
// posture-correct: corrects a Kinect skeleton stream with a trained posture model, one row
// written and flushed per frame; a file is read whole first (docs/man/posture-correct.md).
#include <sstream>
#include <string>
#include <vector>

#include "formats/read_gp_model_file.h"
#include "formats/report.h"
#include "formats/skeleton_csv_stream.h"
#include "formats/write_file_atomically.h"
#include "formats/write_gp_model.h"
#include "tools/common/input_context.h"
#include "tools/common/log.h"
#include "tools/common/run_tool.h"
#include "tools/posture-correct/args.h"

namespace morphkit::tools::posture_correct {
namespace {

constexpr const char* kTool = "posture-correct";

// --method holt / one-euro: the stream through a model-free filter.
template <class F>
int run_filter(const Args& a, F filter, const Log& log) {
  SkeletonCsvReader reader(a.kinect, /*allow_nan=*/true);
  long frames = 0;
  write_file_atomically(a.output, [&](std::ostream& out) {
    SkeletonCsvWriter writer(out, false, false, /*flush_rows=*/true);
    SkeletonRow row;
    while (reader.next(&row)) {
      row.skeleton = filter.filter(row.skeleton, row.states);
      writer.write(row);
      ++frames;
    }
  });
  log.info("filtered " + std::to_string(frames) + " frames (" + a.method + ")");
  if (!a.report.empty()) {
    Report r;
    r.set("tool", kTool);
    r.set("frames", frames);
    r.set("options.method", a.method);
    write_file_atomically(a.report, [&](std::ostream& o) { o << r.to_json(); });
  }
  return 0;
}

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  if (a.filter == Filter::kHolt) return run_filter(a, HoltFilter(a.holt), log);
  if (a.filter == Filter::kOneEuro) return run_filter(a, OneEuroFilter(a.one_euro), log);
  PostureCorrector corrector(read_gp_model_file(a.model), a.corrector);
  SkeletonCsvReader reader(a.kinect, /*allow_nan=*/true);
  // A file is a whole recording: every row read (its line kept for messages) before the first
  // frame is corrected, so that every frame gets the subject's bones of the whole recording.
  const bool whole_recording = a.kinect != "-" && !a.streaming;
  std::vector<SkeletonRow> rows;
  std::vector<long> lines;
  if (whole_recording) {
    SkeletonRow row;
    while (reader.next(&row)) rows.push_back(row), lines.push_back(reader.line());
    std::vector<Skeleton> skeletons;
    std::vector<JointStates> states;
    for (const SkeletonRow& r : rows) skeletons.push_back(r.skeleton), states.push_back(r.states);
    corrector.estimate_subject(skeletons, states);
  }
  std::size_t next_row = 0;
  const auto next = [&](SkeletonRow* row, long* line) {
    if (!whole_recording) return reader.next(row) && (*line = reader.line(), true);
    if (next_row == rows.size()) return false;
    *row = rows[next_row], *line = lines[next_row++];
    return true;
  };
  long frames = 0;
  double reliability = 0;
  write_file_atomically(a.output, [&](std::ostream& out) {
    SkeletonCsvWriter writer(out, false, a.with_reliability, /*flush_rows=*/true);
    SkeletonRow row;
    long line = 0;
    while (next(&row, &line)) {
      const CorrectedFrame c =
          with_input_context(reader.name() + ": line " + std::to_string(line),
                             [&] { return corrector.correct(row.skeleton, row.states); });
      row.skeleton = c.skeleton;
      row.reliability = c.reliability;
      writer.write(row);
      ++frames;
      reliability += c.reliability.mean();
    }
  });
  log.info("corrected " + std::to_string(frames) + " frames; " +
           std::to_string(corrector.appended()) + " samples learnt");
  if (!a.report.empty()) {
    Report r;
    r.set("tool", kTool);
    r.set("frames", frames);
    r.set("options.method", a.method);
    r.set("mean_reliability", frames > 0 ? reliability / frames : 0.0);
    r.set("appended", corrector.appended());
    r.set("options.w_spatial", a.corrector.weights.spatial);
    r.set("options.w_temporal", a.corrector.weights.temporal);
    r.set("options.w_reliability", a.corrector.weights.reliability);
    r.set("options.nearest", a.corrector.nearest);
    r.set("options.precision_weights", a.corrector.precision_weights);
    r.set("options.temporal_damping", a.corrector.temporal_damping);
    r.set("options.incremental", a.corrector.incremental);
    write_file_atomically(a.report, [&](std::ostream& o) { o << r.to_json(); });
  }
  if (!a.save_model.empty()) {
    write_file_atomically(a.save_model, [&](std::ostream& o) {
      write_gp_model(o, corrector.model(), a.save_model);  // binary for a .mkgp name
    });
  }
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::posture_correct

int main(int argc, char** argv) {
  using namespace morphkit::tools::posture_correct;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Correct Kinect skeletons with a trained posture model", argc, argv,
      [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
