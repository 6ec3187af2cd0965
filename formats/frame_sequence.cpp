// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/frame_sequence.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "formats/format_error.h"

namespace morphkit {
namespace {

namespace fs = std::filesystem;

std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += s[i];
    if (s[i] == '%' && i + 1 < s.size() && s[i + 1] == '%') ++i;
  }
  return out;
}

}  // namespace

FrameSequenceWriter::FrameSequenceWriter(std::string pattern, int count) {
  if (count < 1) throw OutputError(pattern, "no frame to write");
  std::size_t at = std::string::npos, end = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    int digits = 0;
    if (j < pattern.size() && pattern[j] == '0') {
      ++j;
      if (j < pattern.size() && pattern[j] >= '1' && pattern[j] <= '9') digits = pattern[j++] - '0';
    }
    if (j >= pattern.size() || pattern[j] != 'd' || at != std::string::npos) {
      throw OutputError(pattern,
                        "the file name pattern may hold one frame number, %d or %0Nd "
                        "(N = 1..9), and %% for a literal % (hint: -o frame_%04d.png)");
    }
    at = i, end = j + 1, digits_ = digits;
  }
  if (at == std::string::npos) {
    if (count > 1) {
      throw OutputError(pattern, "no frame number (%04d) in the file name, but " +
                                     std::to_string(count) +
                                     " frames to write (hint: -o frame_%04d.png)");
    }
    digits_ = -1;
    prefix_ = unescape(pattern);
  } else {
    prefix_ = unescape(pattern.substr(0, at));
    suffix_ = unescape(pattern.substr(end));
  }
  temp_.assign(static_cast<std::size_t>(count), "");
  const fs::path folder = fs::path(path(0)).parent_path();
  std::error_code ec;
  if (!folder.empty() && !fs::is_directory(folder, ec)) {
    fs::create_directories(folder, ec);
    if (ec) throw OutputError(folder.string(), "cannot create the folder: " + ec.message());
  }
}

FrameSequenceWriter::~FrameSequenceWriter() {
  if (committed_) return;
  std::error_code ec;
  for (const std::string& t : temp_) {
    if (!t.empty()) fs::remove(t, ec);
  }
}

std::string FrameSequenceWriter::path(int i) const {
  if (digits_ < 0) return prefix_;
  char number[32];
  std::snprintf(number, sizeof number, "%0*d", digits_, i);
  return prefix_ + number + suffix_;
}

void FrameSequenceWriter::write(int i, const std::string& bytes) {
  const fs::path target(path(i));
  const std::string temp = (target.parent_path() / ("." + target.filename().string() + ".tmp." +
                                                    std::to_string(::getpid())))
                               .string();
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  if (!out)
    throw OutputError(target.string(),
                      "cannot create temporary file: " + std::string(std::strerror(errno)));
  temp_[static_cast<std::size_t>(i)] = temp;
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out)
    throw OutputError(target.string(), "write failed: " + std::string(std::strerror(errno)));
}

void FrameSequenceWriter::commit() {
  for (std::size_t i = 0; i < temp_.size(); ++i) {
    if (temp_[i].empty()) throw OutputError(path(static_cast<int>(i)), "frame was not written");
  }
  for (std::size_t i = 0; i < temp_.size(); ++i) {
    const std::string target = path(static_cast<int>(i));
    if (std::rename(temp_[i].c_str(), target.c_str()) != 0) {
      const std::string reason = std::strerror(errno);
      std::error_code ec;
      for (std::size_t k = 0; k < i; ++k) fs::remove(path(static_cast<int>(k)), ec);
      throw OutputError(target, "cannot rename temporary file into place: " + reason);
    }
  }
  committed_ = true;
}

}  // namespace morphkit
