// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/output_file.h"

#include <sys/stat.h>

#include <string>

#include "formats/format_error.h"

namespace morphkit::tools {

CLI::Validator output_file() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        if (path == "-") return {};
        if (path.empty()) return "an empty file name is not allowed";
        struct stat info {};
        if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
          throw OutputError(path, "is a folder, not a file");
        return {};
      },
      "");
}

}  // namespace morphkit::tools
