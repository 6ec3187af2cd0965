// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_text_file.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "formats/format_error.h"
#include "formats/input_name.h"

namespace morphkit {
namespace {

// The whole stream, refused as soon as it passes max_bytes (so an endless input stops there).
// `expected_bytes`, the size of a regular file, is reserved at once: growing the string by
// doubling costs twice the page faults, a tenth of a second for a 20 MB posture model.
std::string read_bounded(std::istream& in, const std::string& name, std::size_t max_bytes,
                         std::uintmax_t expected_bytes = 0) {
  std::string text;
  if (expected_bytes > 0 && expected_bytes <= max_bytes) {
    text.reserve(static_cast<std::size_t>(expected_bytes));
  }
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    if (text.size() + static_cast<std::size_t>(in.gcount()) > max_bytes) {
      throw FormatError(name,
                        "file over the size limit of " + std::to_string(max_bytes >> 20) + " MiB");
    }
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw FormatError(name, std::string("read error: ") + std::strerror(errno));
  return text;
}

}  // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  if (path == "-") return read_bounded(std::cin, input_name(path), max_bytes);
  if (path.empty()) throw FormatError(path, "empty input file name");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    throw FormatError(path, "cannot open: no such file");
  }
  if (status.type() == fs::file_type::directory) throw FormatError(path, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, std::string("cannot open: ") + std::strerror(errno));
  const std::uintmax_t size =
      status.type() == fs::file_type::regular ? fs::file_size(path, ec) : std::uintmax_t{0};
  return read_bounded(in, path, max_bytes, ec ? 0 : size);
}

}  // namespace morphkit
