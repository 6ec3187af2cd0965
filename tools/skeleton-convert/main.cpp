// SPDX-License-Identifier: GPL-3.0-or-later
// skeleton-convert: real Kinect recordings (UTKinect, MSR Action3D, Kinect v2, Azure Kinect) into
// the skeleton CSV of the posture tools (docs/man/skeleton-convert.md).
#include <string>

#include "formats/kinect_recording.h"
#include "formats/skeleton_csv.h"
#include "formats/write_file_atomically.h"
#include "tools/common/log.h"
#include "tools/common/run_tool.h"
#include "tools/skeleton-convert/args.h"

namespace morphkit::tools::skeleton_convert {
namespace {

constexpr const char* kTool = "skeleton-convert";

int run(const Args& a) {
  const Log log(kTool, a.verbosity);
  const SkeletonSequence s = read_kinect_recording(a.input, a.options);
  log.info("read " + std::to_string(s.skeletons.size()) + " frames (" + a.options.from + ", " +
           std::to_string(s.times.back() - s.times.front()) + " s) from " + a.input);
  write_file_atomically(a.output, [&](std::ostream& o) { write_skeleton_csv(o, s); });
  return 0;
}

}  // namespace
}  // namespace morphkit::tools::skeleton_convert

int main(int argc, char** argv) {
  using namespace morphkit::tools::skeleton_convert;
  Args args;
  return morphkit::tools::run_tool(
      kTool, "Convert a real Kinect recording into the posture tools' skeleton CSV", argc, argv,
      [&](CLI::App& app) { add_args(app, args); }, [&] { return run(args); });
}
