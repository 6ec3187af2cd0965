// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/write_file_atomically.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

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

}  // namespace morphkit
