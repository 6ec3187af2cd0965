// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/input_name.h"

namespace morphkit {

std::string input_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

}  // namespace morphkit
