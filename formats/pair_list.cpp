// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/pair_list.h"

#include <filesystem>
#include <sstream>

#include "formats/format_error.h"
#include "formats/input_name.h"
#include "formats/read_text_file.h"

namespace morphkit {

std::vector<std::pair<std::string, std::string>> read_pair_list(const std::string& path) {
  const std::string name = input_name(path);
  const std::filesystem::path base =
      path == "-" ? std::filesystem::path() : std::filesystem::path(path).parent_path();
  const auto resolve = [&](const std::string& f) {
    const std::filesystem::path p(f);
    return (p.is_absolute() || base.empty() ? p : base / p).string();
  };
  std::istringstream in(read_text_file(path));
  std::vector<std::pair<std::string, std::string>> pairs;
  std::string line;
  for (int l = 1; std::getline(in, line); ++l) {
    std::istringstream words(line);
    std::string a, b, extra;
    if (!(words >> a) || a[0] == '#') continue;
    if (!(words >> b) || (words >> extra)) {
      throw FormatError(
          name, "line " + std::to_string(l) + ": expected two file names, KINECT.csv MOCAP.csv");
    }
    pairs.emplace_back(resolve(a), resolve(b));
  }
  if (pairs.empty()) throw FormatError(name, "no pairs listed");
  return pairs;
}

}  // namespace morphkit
