// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// The texture options that morph-render (draws them) and arap-interp (embeds them) share.
#include <string>

#include <CLI/CLI.hpp>

namespace morphkit::tools {

/// Adds --source-image FILE and --target-image FILE (files that must exist) and --image-frame WxH
/// (parse_size()) to `app`, bound to the given strings (load_texture() reads them).
void add_texture_options(CLI::App& app, std::string& source_image, std::string& target_image,
                         std::string& image_frame);

}  // namespace morphkit::tools
