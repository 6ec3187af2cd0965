// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/input_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "formats/format_error.h"

namespace morphkit::tools {

CLI::Validator input_file() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        if (path == "-") return {};
        if (path.empty()) return "an empty file name is not allowed";
        struct stat info {};
        if (::stat(path.c_str(), &info) != 0) throw FormatError(path, "no such file");
        if (S_ISDIR(info.st_mode)) throw FormatError(path, "is a folder, not a file");
        if (::access(path.c_str(), R_OK) != 0) throw FormatError(path, "permission denied");
        return {};
      },
      "");
}

}  // namespace morphkit::tools
