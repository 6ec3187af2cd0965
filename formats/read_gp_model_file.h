// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Reads a posture model in either format, chosen by the file's content (docs/formats.md).
#include <string>

#include "core/posture/posture_model.h"

namespace morphkit {

/// Reads a posture model file ("-" is stdin): the binary format (read_gp_model_binary()) if the
/// first byte is that of its magic, 0x89, which no JSON text starts with; the JSON format
/// (read_gp_model_json()) otherwise, whatever the file's name.
/// @throws FormatError as the reader chosen.
PostureModel read_gp_model_file(const std::string& path);

}  // namespace morphkit
