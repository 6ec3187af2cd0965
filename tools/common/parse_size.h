// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The "WxH" sizes of the command lines (--size, --image-frame).
#include <string>
#include <vector>

namespace morphkit::tools {

/// "WxH" (or "WXH") -> {W, H}, each 1..16384.
/// @throws CLI::ValidationError (exit code 2) otherwise.
std::vector<int> parse_size(const std::string& text);

}  // namespace morphkit::tools
