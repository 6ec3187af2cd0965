// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/output_file.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <sstream>

#include "formats/format_error.h"

namespace morphkit {
namespace {

namespace fs = std::filesystem;

std::string errno_text() { return std::strerror(errno); }

// Hidden, unique per process and call, and in the target folder so that rename() stays atomic.
fs::path temporary_path_for(const fs::path& target) {
  static std::atomic<unsigned> counter{0};
  std::string name = "." + target.filename().string() + ".tmp." + std::to_string(::getpid());
  const unsigned n = counter++;
  if (n > 0) name += "." + std::to_string(n);
  return target.parent_path() / name;
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  if (path == "-") {
    write(std::cout);
    std::cout.flush();
    if (!std::cout) throw OutputError("<stdout>", "cannot write to standard output");
    return;
  }
  if (path.empty()) throw OutputError(path, "empty output file name");
  const fs::path target(path);
  std::error_code ec;
  const fs::file_type type = fs::status(target, ec).type();
  if (type == fs::file_type::directory) throw OutputError(path, "is a directory");
  if (type == fs::file_type::character || type == fs::file_type::fifo ||
      type == fs::file_type::socket) {
    // A device or pipe (/dev/null, /dev/stdout, a named pipe) cannot be replaced by a rename:
    // write into it directly. There is no old content to protect.
    std::ofstream out(target, std::ios::binary);
    if (!out) throw OutputError(path, "cannot open: " + errno_text());
    write(out);
    out.flush();
    if (!out) throw OutputError(path, "write failed: " + errno_text());
    return;
  }
  const fs::path temp = temporary_path_for(target);

  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (!out) {
    throw OutputError(path, "cannot create temporary file " + temp.string() + ": " + errno_text());
  }
  try {
    write(out);
    out.flush();
    if (!out) throw OutputError(path, "write failed: " + errno_text());
    out.close();
    if (!out) throw OutputError(path, "cannot close temporary file: " + errno_text());
  } catch (...) {
    out.close();
    fs::remove(temp, ec);
    throw;
  }
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const std::string reason = errno_text();
    fs::remove(temp, ec);
    throw OutputError(path, "cannot rename temporary file into place: " + reason);
  }
}

void write_bytes_atomically(const std::string& path, const std::string& bytes) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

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
      throw FormatError(name, "file over the size limit of " + std::to_string(max_bytes >> 20) +
                                  " MiB");
    }
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw FormatError(name, "read error: " + errno_text());
  return text;
}

}  // namespace

std::string read_text_file(const std::string& path, std::size_t max_bytes) {
  if (path == "-") return read_bounded(std::cin, "<stdin>", max_bytes);
  if (path.empty()) throw FormatError(path, "empty input file name");
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (status.type() == fs::file_type::not_found) {
    throw FormatError(path, "cannot open: no such file");
  }
  if (status.type() == fs::file_type::directory) throw FormatError(path, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FormatError(path, "cannot open: " + errno_text());
  const std::uintmax_t size =
      status.type() == fs::file_type::regular ? fs::file_size(path, ec) : std::uintmax_t{0};
  return read_bounded(in, path, max_bytes, ec ? 0 : size);
}

}  // namespace morphkit
