// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The exception family thrown by core/ (formats/ adds FormatError).
/// core/ never prints or exits: it throws one of these, and tools/common maps them to exit codes.
#include <stdexcept>
#include <string>

namespace morphkit {

/// The caller's data violates a documented precondition (bad polygon, anchors out of order, ...).
/// Tools map it to exit code 3 (bad input), always: what core/ receives comes from the input
/// files, or from an argument that does not fit them (a --start-triangle past the mesh's last
/// triangle). An argument that is wrong on its own is refused by the parser first (exit code 2).
class InvalidInput : public std::invalid_argument {
public:
  explicit InvalidInput(const std::string& what) : std::invalid_argument(what) {}
};

/// A numerical step failed (singular system, factorisation failure, iteration cap reached).
class SolverError : public std::runtime_error {
public:
  explicit SolverError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace morphkit
