// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/ct-triangulate/args.h"

#include "tools/common/add_texture_options.h"
#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/require_one_dash.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::ct_triangulate {

void add_args(CLI::App& app, Args& a) {
  app.add_option("SOURCE", a.source, "Source shape: polygon JSON, silhouette image or - (stdin)")
      ->type_name("FILE")
      ->required()
      ->check(input_file());
  app.add_option("TARGET", a.target, "Target shape: polygon JSON, silhouette image or - (stdin)")
      ->type_name("FILE")
      ->required()
      ->check(input_file());
  app.add_option("MORE", a.more,
                 "Further shapes: SOURCE TARGET MORE... is a keyframe sequence triangulated as "
                 "one mesh (polygon JSON or silhouette images)")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("-o,--output", a.output, "Compatible-mesh JSON to write (- is stdout)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(output_file());
  app.add_option("--obj", a.obj_prefix,
                 "Also write PREFIX_source.obj and PREFIX_target.obj (PREFIX ending in / writes "
                 "PREFIX/source.obj and PREFIX/target.obj)")
      ->type_name("PREFIX");
  app.add_flag("--pixel-frame", a.pixel_frame,
               "OBJ files keep a silhouette's pixel coordinates (y down) instead of y up");
  add_texture_options(app, a.source_image, a.target_image, a.image_frame);
  app.add_option("--report", a.report, "Write metrics (angles, Steiner points, time) as JSON")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--picture", a.picture, "Write a PNG of both meshes side by side")
      ->type_name("FILE.png")
      ->check(output_file());
  app.add_option("--anchors", a.anchors, "Anchor pairs JSON: vertices that must correspond")
      ->type_name("FILE")
      ->check(input_file());
  app.add_option("--vertices", a.vertices,
                 "Resample both boundaries to N vertices (default: keep equal counts, else the "
                 "larger count)")
      ->type_name("N")
      ->check(CLI::Range(3, 1000000));
  app.add_option("--match", a.match,
                 "How resampled boundaries are matched: features (shape-aware alignment: "
                 "protrusions to protrusions) or arclength (equal arc-length steps, best cyclic "
                 "shift)")
      ->type_name("METHOD")
      ->capture_default_str()
      ->check(CLI::IsMember({"arclength", "features"}));
  app.add_option("--simplify", a.silhouette.simplify_tolerance,
                 "Silhouettes: contour simplification tolerance in pixels (0 keeps every contour "
                 "pixel)")
      ->type_name("PX")
      ->check(CLI::Range(0.0, 1.0e6))
      ->capture_default_str();
  app.add_option("--threshold", a.silhouette.threshold,
                 "Silhouettes: grey level above which a pixel is inside the shape")
      ->type_name("T")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  app.add_option("--min-area", a.silhouette.min_area,
                 "Silhouettes: holes and extra parts enclosing fewer square pixels are ignored "
                 "(each one named in a warning)")
      ->type_name("PX2")
      ->check(CLI::Range(0.0, 1.0e12))
      ->capture_default_str();
  app.add_option("--optimal-max", a.triangulation.optimal_max_vertices,
                 "Sub-polygon pairs up to this many vertices get the best Steiner-free "
                 "triangulation when one exists (0: the thesis's greedy splits alone)")
      ->type_name("N")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  app.add_option("--max-steiner", a.triangulation.max_steiner,
                 "Fail (exit 1) rather than add more Steiner points than this")
      ->type_name("N")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  app.add_flag(
      "--check", a.check,
      "Also check the mesh as re-read from its JSON text (it is always checked in memory)");
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a] {
    std::vector<std::string> inputs = {a.source, a.target, a.anchors, a.source_image,
                                       a.target_image};
    inputs.insert(inputs.end(), a.more.begin(), a.more.end());
    require_one_dash(Dash::stdin_input,
                     a.more.empty()
                         ? "SOURCE, TARGET, --anchors, --source-image, --target-image"
                         : "SOURCE, TARGET, MORE, --anchors, --source-image, --target-image",
                     inputs);
    if (!a.more.empty()) {  // a keyframe sequence writes the mesh JSON and the report, for now
      for (const auto& [option, value] :
           {std::make_pair("--obj", a.obj_prefix), std::make_pair("--picture", a.picture),
            std::make_pair("--anchors", a.anchors)}) {
        if (!value.empty()) {
          throw CLI::ValidationError(option,
                                     "needs exactly two shapes (not yet for keyframe "
                                     "sequences)");
        }
      }
    }
    if ((!a.source_image.empty() || !a.target_image.empty()) && a.obj_prefix.empty()) {
      throw CLI::ValidationError("--source-image", "needs --obj");
    }
    require_one_dash(Dash::stdout_output, "-o, --report, --picture",
                     {a.output, a.report, a.picture});
  });
}

}  // namespace morphkit::tools::ct_triangulate
