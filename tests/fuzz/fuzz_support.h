// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Shared by the libFuzzer targets in tests/fuzz/. A target passes when the reader either returns
/// or throws one of the project's documented errors; anything else (another exception, a crash, a
/// sanitizer report, a leak, a hang, running out of memory) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace morphkit::fuzz {

/// Writes the fuzz input to a file named `name` in a per-process folder under $TMPDIR (or /tmp)
/// and returns its path, for readers that take a path (skeleton CSV, BVH, model, images).
inline std::string input_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string d =
        std::string(tmp && *tmp ? tmp : "/tmp") + "/morphkit-fuzz-" + std::to_string(::getpid());
    std::string command = "mkdir -p '" + d + "'";
    if (std::system(command.c_str()) != 0) std::abort();
    return d;
  }();
  const std::string path = dir + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();
  return path;
}

}  // namespace morphkit::fuzz
