// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>
#include <string>

#include "tools/common/log.h"

namespace morphkit::tools {

/// The progress callback type of core/ (same as CompatibleTriangulationOptions::progress):
/// called with the fraction done, in [0, 1].
using ProgressCallback = std::function<void(double)>;

/// A one-line progress bar on stderr, redrawn in place; drawn only when Log::progress_enabled()
/// (stderr is a terminal and -v was given), otherwise every call is a no-op. The line is erased
/// by finish() or the destructor so that later log lines start clean.
class ProgressBar {
public:
  ProgressBar(const Log& log, std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Redraws when the whole percentage changes. Values outside [0, 1] are clamped, NaN ignored.
  void update(double fraction);
  /// Erases the bar; further updates are ignored.
  void finish();
  /// A callback bound to this bar, to hand to core/ options. Must not outlive the bar.
  ProgressCallback callback();

private:
  const Log& log_;
  std::string label_;
  bool enabled_ = false;
  bool drawn_ = false;
  int last_percent_ = -1;
};

}  // namespace morphkit::tools
