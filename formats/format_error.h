// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Errors raised by formats/: FormatError for input that cannot be read (exit code 3),
/// OutputError for output that cannot be written (exit code 4).
#include <stdexcept>
#include <string>

namespace morphkit {

/// An input file is missing, unreadable or malformed. what() is one line:
/// "<file>: <problem>" where problem names the line or JSON path when known.
class FormatError : public std::runtime_error {
public:
  FormatError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(file) {}
  const std::string& file() const { return file_; }

private:
  std::string file_;
};

/// An output file could not be created, written or renamed into place.
class OutputError : public std::runtime_error {
public:
  OutputError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(file) {}
  const std::string& file() const { return file_; }

private:
  std::string file_;
};

}  // namespace morphkit
