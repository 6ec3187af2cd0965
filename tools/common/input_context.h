// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <utility>

#include "core/errors.h"

namespace morphkit::tools {

/// Runs `f()` and, if core/ rejects the data with InvalidInput, rethrows it prefixed with the input
/// file the data came from ("anchors.json: <message>") and followed by " (hint: <hint>)" when a
/// hint is given, so that the one error line names the file. Exit codes stay with run_tool().
template <class F>
decltype(auto) with_input_context(const std::string& file, F&& f, const std::string& hint = "") {
  try {
    return std::forward<F>(f)();
  } catch (const InvalidInput& e) {
    throw InvalidInput(file + ": " + e.what() + (hint.empty() ? "" : " (hint: " + hint + ")"));
  }
}

}  // namespace morphkit::tools
