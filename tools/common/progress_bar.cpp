// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/progress_bar.h"

#include <cmath>
#include <ostream>
#include <utility>

namespace morphkit::tools {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

ProgressBar::ProgressBar(const Log& log, std::string label)
    : log_(log), label_(std::move(label)), enabled_(log.progress_enabled()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double fraction) {
  if (!enabled_ || std::isnan(fraction)) return;
  fraction = std::fmin(1.0, std::fmax(0.0, fraction));
  const int percent = static_cast<int>(std::floor(fraction * 100.0));
  if (percent == last_percent_) return;
  last_percent_ = percent;
  const int filled = percent * kBarWidth / 100;
  std::ostream& err = log_.stream();
  err << '\r' << log_.tool() << ": " << label_ << " [" << std::string(filled, '#')
      << std::string(kBarWidth - filled, ' ') << "] " << percent << "%" << std::flush;
  drawn_ = true;
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) log_.stream() << "\r\033[K" << std::flush;
  enabled_ = false;
}

ProgressCallback ProgressBar::callback() {
  return [this](double fraction) { update(fraction); };
}

}  // namespace morphkit::tools
