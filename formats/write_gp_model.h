// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Writes a posture model in the format its output name asks for (docs/formats.md).
#include <ostream>
#include <string>

#include "core/posture/posture_model.h"

namespace morphkit {

/// Writes `model` to `out` in the binary format (write_gp_model_binary()) when `path`, the name
/// of the file `out` goes to, ends in ".mkgp", and as JSON (write_gp_model_json()) otherwise,
/// "-" (stdout) included.
/// @throws InvalidInput as the writer chosen.
void write_gp_model(std::ostream& out, const PostureModel& model, const std::string& path);

}  // namespace morphkit
