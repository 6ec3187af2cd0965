// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_polygon.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>

#include "formats/format_error.h"
#include "formats/input_name.h"
#include "formats/json_polygon.h"
#include "formats/read_text_file.h"
#include "formats/silhouette.h"

namespace morphkit {
namespace {

const char* const kImageExtensions[] = {".png", ".gif", ".pgm", ".pbm", ".ppm",
                                        ".pnm", ".bmp", ".dib", ".jpg", ".jpeg"};

std::string lowercase_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Refuses a regular file over `limit` bytes before reading it into memory.
void check_file_size(const std::string& path, std::uintmax_t limit) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > limit) {
    throw FormatError(path, "file of " + std::to_string(size >> 20) + " MiB is over the limit of " +
                                std::to_string(limit >> 20) + " MiB");
  }
}

}  // namespace

PolygonInput read_polygon(const std::string& path, const SilhouetteOptions& options) {
  const std::string ext = lowercase_extension(path);
  if (path == "-" || ext == ".json") {
    if (path != "-") check_file_size(path, kMaxPolygonJsonBytes);
    std::istringstream text(read_text_file(path, kMaxPolygonJsonBytes));
    PolygonInput input;
    input.polygon = read_polygon_json(text, input_name(path), &input.holes, &input.more_parts);
    input.kind = "json";
    return input;
  }
  if (std::find(std::begin(kImageExtensions), std::end(kImageExtensions), ext) !=
      std::end(kImageExtensions)) {
    check_file_size(path, kMaxImageFileBytes);
    return read_silhouette(path, options);
  }
  throw FormatError(path, (ext.empty() ? "no file extension" : "unknown file type '" + ext + "'") +
                              " (expected .json or an image: .png, .gif, .pgm, .bmp, .jpg)");
}

}  // namespace morphkit
