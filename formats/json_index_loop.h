// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// A loop of vertex indices in the JSON formats (a compatible mesh's `boundary` and `holes`, the
/// same fields of the morph frames): written 16 indices per line, read with range checks.
#include <ostream>
#include <string>
#include <vector>

#include "formats/json_checker.h"

namespace morphkit {

/// Writes `loop` as a JSON array, 16 indices per line, each line indented by `indent` plus two
/// spaces and the closing bracket by `indent` ("[]" when empty).
void write_index_loop(std::ostream& out, const std::vector<int>& loop, const std::string& indent);

/// Reads a loop of at least 3 vertex indices, each in [0, n).
/// @param at  the JSON path of `v`, for messages.
/// @throws FormatError (through `check`) for a non-array, fewer than 3 entries or an index out of
///   range.
std::vector<int> read_index_loop(const JsonChecker& check, const JsonChecker::Json& v,
                                 const std::string& at, long long n);

}  // namespace morphkit
