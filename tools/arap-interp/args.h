// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// arap-interp's command line (docs/man/arap-interp.md), apart from main.cpp so that tests can
/// parse argument lists without running the tool.
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/interpolation/arap_interpolator.h"
#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/common/verbosity_flag.h"

namespace morphkit::tools::arap_interp {

enum class Ease { linear, smoothstep };

struct Args {
  std::string mesh = "-";     ///< MESH: compatible-mesh JSON, "-" is stdin
  std::string output = "-";   ///< -o: morph-frames JSON, "-" is stdout
  int frames = 11;            ///< --frames: N frames at t = i / (N - 1)
  std::vector<double> times;  ///< --times: explicit times in [0, 1] (replaces --frames)
  ArapOptions arap;           ///< --method, --rotation, --start-triangle, --turn, --thin-angle
  double turn = 0;            ///< --turn: copied into arap.rotation.turn_deg when given
  std::string anchor = "centroid";  ///< --anchor: "centroid" or a vertex index
  Ease ease = Ease::linear;         ///< --ease: smoothstep maps t to 3 t^2 - 2 t^3
  std::string obj_dir;              ///< --obj-sequence: DIR/frame_0000.obj ...; "" writes none
  std::string gltf;                 ///< --gltf: .gltf or .glb; "" writes none
  std::string report;               ///< --report: metrics JSON; "" writes none
  std::string picture;        ///< --picture: PNG of 5 frames coloured by rotation; "" writes none
  bool no_rotations = false;  ///< --no-rotations: omit the per-frame "rotations"
  int verbosity = 0;
};

inline void add_args(CLI::App& app, Args& a) {
  app.add_option("MESH", a.mesh, "Compatible-mesh JSON (- is stdin)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(input_file());
  app.add_option("-o,--output", a.output, "Morph-frames JSON to write (- is stdout)")
      ->type_name("FILE")
      ->capture_default_str()
      ->check(output_file());
  auto* frames = app.add_option("--frames", a.frames, "Number of frames, evenly spaced in t")
                     ->type_name("N")
                     ->capture_default_str()
                     ->check(CLI::Range(2, 100000));
  app.add_option("--times", a.times, "Comma-separated frame times in [0, 1]")
      ->type_name("T,...")
      ->delimiter(',')
      ->excludes(frames);
  app.add_option("--method", a.arap.method, "Interpolation: arap or linear (baseline)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, InterpolationMethod>{
                                              {"arap", InterpolationMethod::arap},
                                              {"linear", InterpolationMethod::linear}})
                      .description(""))
      ->type_name("arap|linear")
      ->default_str("arap");
  app.add_option("--rotation", a.arap.rotation.method, "Rotation angles: naive, propagate or bfs")
      ->transform(CLI::CheckedTransformer(std::map<std::string, RotationMethod>{
                                              {"naive", RotationMethod::naive},
                                              {"propagate", RotationMethod::propagate},
                                              {"bfs", RotationMethod::bfs}})
                      .description(""))
      ->type_name("naive|propagate|bfs")
      ->default_str("bfs");
  app.add_option("--start-triangle", a.arap.rotation.start_triangle,
                 "Triangle the propagation starts from (default: the boundary triangle with the "
                 "smallest rotation)")
      ->type_name("K")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--turn", a.turn,
                 "Whole-shape turn in degrees; picks the winding (default: the shorter way)")
      ->type_name("DEG");
  app.add_option("--thin-angle", a.arap.rotation.thin_angle_deg,
                 "bfs: triangles with a smaller angle (degrees) do not propagate their rotation")
      ->type_name("DEG")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 60.0));
  app.add_option("--untangle-rounds", a.arap.untangle_rounds,
                 "Re-solves of a frame that folds, with the squeezed triangles weighted up "
                 "(0: plain eq. 4.10)")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(0, 100));
  app.add_option("--anchor", a.anchor,
                 "Translation: centroid (area-weighted centroid on a straight line) or a vertex "
                 "index moving on a straight line")
      ->type_name("centroid|VERTEX")
      ->capture_default_str()
      ->check((CLI::IsMember({"centroid"}) | CLI::NonNegativeNumber).description(""));
  app.add_option("--ease", a.ease, "Time easing: linear or smoothstep")
      ->transform(
          CLI::CheckedTransformer(std::map<std::string, Ease>{{"linear", Ease::linear},
                                                              {"smoothstep", Ease::smoothstep}})
              .description(""))
      ->type_name("linear|smoothstep")
      ->default_str("linear");
  app.add_option("--obj-sequence", a.obj_dir, "Also write DIR/frame_0000.obj, ... per frame")
      ->type_name("DIR");
  app.add_option("--gltf", a.gltf, "Also write a glTF 2.0 morph animation (.gltf or .glb)")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--report", a.report, "Write per-frame metrics and rotation statistics as JSON")
      ->type_name("FILE")
      ->check(output_file());
  app.add_option("--picture", a.picture,
                 "Write a PNG of 5 frames, triangles coloured by rotation angle")
      ->type_name("FILE.png")
      ->check(output_file());
  app.add_flag("--no-rotations", a.no_rotations, "Omit the per-frame rotations from the JSON");
  add_verbosity_flag(app, a.verbosity);
  app.callback([&a, &app] {
    if (app.count("--turn")) a.arap.rotation.turn_deg = a.turn;
    a.arap.anchor = a.anchor == "centroid" ? -1 : std::stoi(a.anchor);
    if ((a.output == "-") + (a.report == "-") + (a.gltf == "-") + (a.picture == "-") > 1) {
      throw CLI::ValidationError("-o, --report, --gltf, --picture",
                                 "at most one of them can be - (stdout)");
    }
  });
}

}  // namespace morphkit::tools::arap_interp
