// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

namespace morphkit::tools::morph_render {

/// `v` printed with the printf format `f` ("%.3g", "t = %.3g"), at most 63 characters, in the C
/// locale that run_tool() sets: captions, legend ends and log lines.
std::string format_value(const char* f, double v);

}  // namespace morphkit::tools::morph_render
