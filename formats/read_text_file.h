// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <string>

namespace morphkit {

/// Default size limit of read_text_file() (docs/robustness.md); readers pass their own.
constexpr std::size_t kMaxTextFileBytes = std::size_t{256} << 20;

/// Reads a whole file ("-" = stdin) into a string, refusing it as soon as it passes max_bytes.
/// @throws FormatError if it is missing, unreadable or over the limit ("file over the size limit
///   of N MiB").
std::string read_text_file(const std::string& path, std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace morphkit
