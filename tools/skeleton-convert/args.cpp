// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/skeleton-convert/args.h"

#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::skeleton_convert {

void add_args(CLI::App& app, Args& a) {
  app.add_option("IN", a.input, "The recording to convert")->required()->check(input_file());
  app.add_option("-o,--output", a.output, "Skeleton CSV to write (- is stdout)")
      ->type_name("OUT.csv")
      ->check(output_file())
      ->capture_default_str();
  app.add_option("--from", a.options.from, "Format of IN")
      ->required()
      ->check(CLI::IsMember({"utkinect", "msr-action3d", "kinect2", "azure"}));
  app.add_option("--joint-map", a.options.joint_map,
                 "Joint map JSON overriding the built-in map (kinect2, azure)")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("--rate", a.options.rate,
                 "Frames per second of utkinect (30) or msr-action3d (15) files; 0: the default")
      ->type_name("HZ")
      ->check(CLI::Range(0.0, 100000.0))
      ->capture_default_str();
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    const bool rows = a.options.from == "kinect2" || a.options.from == "azure";
    if (!a.options.joint_map.empty() && !rows) {
      throw CLI::ValidationError("--joint-map", "applies to --from kinect2 and azure only");
    }
    if (a.options.rate > 0 && rows) {
      throw CLI::ValidationError("--rate", "kinect2 and azure rows carry their own times");
    }
    require_one_dash(Dash::stdin_input, "IN, --joint-map", {a.input, a.options.joint_map});
  });
}

}  // namespace morphkit::tools::skeleton_convert
