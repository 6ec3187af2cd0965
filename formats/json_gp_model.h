// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The posture model file written by posture-train (docs/formats.md, "Posture model JSON").
#include <cstddef>
#include <ostream>
#include <string>

#include "core/posture/posture_model.h"

namespace morphkit {

/// Writes `model` as JSON, deterministic (fixed key order and layout, shortest round-trip
/// numbers), so that write -> read -> write gives identical bytes.
/// @throws InvalidInput if the model has not 20 joints or holds a non-finite number.
void write_gp_model_json(std::ostream& out, const PostureModel& model);

/// Reads a model file ("-" is stdin), validating every shape: 20 joints in SDK order, each
/// region's centre, weights, inputs (n by d, d = joint_feature_dimension()), targets and alpha
/// (n by 3), Cholesky rows (row i holds i + 1 numbers, positive diagonal), positive
/// hyper-parameters, and the region count implied by the options.
/// @throws FormatError "<file>: <JSON path>: <problem>", or for a file over kMaxGpModelJsonBytes.
PostureModel read_gp_model_json(const std::string& path);

/// Size limit of a posture model file (docs/robustness.md). A model stores each local GP's
/// Cholesky factor, about 200 n^2 bytes for a full GP of n training frames, so this admits full
/// GPs of up to about 1,600 frames and local mixtures of any size the tools train.
constexpr std::size_t kMaxGpModelJsonBytes = std::size_t{512} << 20;

}  // namespace morphkit
