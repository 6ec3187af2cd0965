// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The small posture model of the model-format tests (JSON and binary): 3 local models of at
/// most 6 samples per joint, trained once on a simulated 2 s turn, and its JSON and binary bytes.
#include <sstream>
#include <string>

#include "core/posture/kinect_simulator.h"
#include "core/posture/procedural_motion.h"
#include "core/posture/train_posture_model.h"
#include "formats/binary_gp_model.h"
#include "formats/json_gp_model.h"

namespace morphkit::test {

inline const PostureModel& small_posture_model() {
  static const PostureModel model = [] {
    ProceduralMotionOptions m;
    m.kind = "turn", m.seconds = 2;
    const std::vector<Skeleton> truth = procedural_motion(m);
    PostureModelOptions o;
    o.mixture.regions = 3, o.mixture.samples = 6, o.mixture.budget_kl = 0.1;
    const KinectSimulation sim = simulate_kinect(truth);
    return train_posture_model(sim.skeletons, sim.states, truth, o);
  }();
  return model;
}

inline std::string gp_model_json(const PostureModel& m) {
  std::ostringstream o;
  write_gp_model_json(o, m);
  return o.str();
}

inline std::string gp_model_binary(const PostureModel& m) {
  std::ostringstream o;
  write_gp_model_binary(o, m);
  return o.str();
}

}  // namespace morphkit::test
