// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The binary posture model file (docs/formats.md, "Posture model binary"): the model of the
/// JSON format (formats/json_gp_model.h) as little-endian integers and raw IEEE-754 doubles,
/// loaded about 8 times faster. posture-train and posture-correct --save-model write it for an
/// output name ending in `.mkgp`; read_gp_model_file() reads either format by its content.
#include <cstddef>
#include <ostream>
#include <string>

#include "core/posture/posture_model.h"

namespace morphkit {

/// The first 8 bytes of a binary model ("\x89MKGP\r\n\x1a"): the first byte is not ASCII, so no
/// JSON text starts like it, and line-ending conversions or a 7-bit transfer break the magic.
constexpr char kGpModelBinaryMagic[] = "\x89MKGP\r\n\x1a";
/// The layout version written after the magic; a reader refuses any other.
constexpr unsigned kGpModelBinaryVersion = 1;

/// Writes `model` in the binary format, deterministic (same model, same bytes). Every double is
/// stored exactly, except that negative zero is written as 0 as in the JSON format, so that a
/// binary and a JSON file of one model read back to identical models.
/// @throws InvalidInput if the model has not 20 joints or holds a non-finite number.
void write_gp_model_binary(std::ostream& out, const PostureModel& model);

/// Reads a binary model file ("-" is stdin) with the checks of read_gp_model_json(): 20 joints
/// in SDK order, every shape, count and hyper-parameter, finite numbers only; each declared size
/// is checked against the bytes left in the file before anything is allocated.
/// @throws FormatError "<file>: <problem>" (the problem names the field, e.g.
///   "models[3].regions[7].cholesky: truncated: needs 10200 bytes at offset 5120, 312 left") for
///   a wrong magic, an unsupported version, a truncated or corrupt file, trailing bytes, or a file
///   over kMaxGpModelBinaryBytes.
PostureModel read_gp_model_binary(const std::string& path);

/// Size limit of a binary model file (docs/robustness.md), the same as the JSON file's: a binary
/// model is about 2.8 times smaller than its JSON text, so it admits larger models.
constexpr std::size_t kMaxGpModelBinaryBytes = std::size_t{512} << 20;

}  // namespace morphkit
