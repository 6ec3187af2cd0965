// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace morphkit {

/// Reads a list of training pairs (posture-train --list, docs/formats.md): one pair per line,
/// `KINECT.csv MOCAP.csv` separated by white space; empty lines and lines starting with `#` are
/// skipped. Relative paths are relative to the folder of the list file.
/// @throws FormatError "<file>: line L: expected two file names" or if there is no pair.
std::vector<std::pair<std::string, std::string>> read_pair_list(const std::string& path);

}  // namespace morphkit
