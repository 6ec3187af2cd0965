// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/video_writer.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/gif_encoder.h"
#include "formats/write_file_atomically.h"

namespace morphkit {
namespace {

namespace fs = std::filesystem;

std::string extension(const std::string& path) {
  std::string e = fs::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

std::string ffmpeg_codec(const std::string& ext) {
  if (ext == ".mp4" || ext == ".mkv" || ext == ".mov") return "-c:v libx264 -pix_fmt yuv420p";
  if (ext == ".avi") return "-c:v mjpeg -q:v 3 -pix_fmt yuvj420p";
  if (ext == ".webm") return "-c:v libvpx-vp9 -pix_fmt yuv420p";
  return "";
}

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void check_frames(const std::vector<RgbaImage>& frames, double fps) {
  if (frames.empty()) throw InvalidInput("write_video: no frame");
  for (const RgbaImage& f : frames) {
    if (f.width != frames[0].width || f.height != frames[0].height) {
      throw InvalidInput("write_video: frames differ in size");
    }
  }
  if (!(fps >= 1 && fps <= 120)) throw InvalidInput("write_video: fps must be in 1..120");
}

void write_with_ffmpeg(const std::string& path, const std::vector<RgbaImage>& frames, double fps,
                       Rgba8 bg, const std::string& ffmpeg, const std::string& codec) {
  const fs::path target(path);
  const fs::path temp = target.parent_path() / ("." + target.stem().string() + ".tmp." +
                                                std::to_string(::getpid()) + extension(path));
  const int w = frames[0].width, h = frames[0].height;
  char fps_text[32];
  std::snprintf(fps_text, sizeof fps_text, "%.6g", fps);
  const std::string command =
      quoted(ffmpeg) + " -nostdin -v error -y -f rawvideo -pix_fmt rgb24 -s " + std::to_string(w) +
      "x" + std::to_string(h) + " -r " + fps_text + " -i - -vf " +
      quoted("pad=ceil(iw/2)*2:ceil(ih/2)*2") + " " + codec + " " + quoted(temp.string());
  // ffmpeg may exit before reading every frame (e.g. without the encoder): the writes must then
  // fail (EPIPE) and be reported, not kill the process with SIGPIPE.
  struct sigaction ignore_pipe {
  }, previous{};
  ignore_pipe.sa_handler = SIG_IGN;
  ::sigaction(SIGPIPE, &ignore_pipe, &previous);
  FILE* pipe = ::popen(command.c_str(), "w");
  if (!pipe) {
    ::sigaction(SIGPIPE, &previous, nullptr);
    throw OutputError(path, "cannot start ffmpeg");
  }
  std::string rgb(3 * static_cast<std::size_t>(w) * h, '\0');
  bool ok = true;
  for (const RgbaImage& f : frames) {
    for (std::size_t i = 0; i < rgb.size() / 3; ++i) {
      const std::uint8_t* p = &f.pixels[4 * i];
      const int c[3] = {bg.r, bg.g, bg.b};
      for (int q = 0; q < 3; ++q)
        rgb[3 * i + q] = static_cast<char>((p[q] * p[3] + c[q] * (255 - p[3]) + 127) / 255);
    }
    if (std::fwrite(rgb.data(), 1, rgb.size(), pipe) != rgb.size()) {
      ok = false;
      break;
    }
  }
  const int status = ::pclose(pipe);
  ::sigaction(SIGPIPE, &previous, nullptr);
  std::error_code ec;
  if (!ok || status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(temp, ec);
    throw OutputError(path, "ffmpeg failed to encode the video (" + codec + ")");
  }
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw OutputError(path, "cannot rename temporary file into place");
  }
}

}  // namespace

void check_video_container(const std::string& path) {
  const std::string ext = extension(path);
  if (ext == ".gif") return;
  if (ffmpeg_codec(ext).empty()) {
    throw OutputError(path, "unknown video container '" + ext +
                                "' (hint: use .gif, .mp4, .mkv, "
                                ".mov, .avi or .webm)");
  }
  if (find_ffmpeg().empty()) {
    throw OutputError(path, "no video encoder for " + ext +
                                " on this machine: ffmpeg is not "
                                "installed (hint: use a .gif, or install ffmpeg)");
  }
}

void write_video(const std::string& path, const std::vector<RgbaImage>& frames, double fps,
                 Rgba8 background) {
  check_frames(frames, fps);
  background.a = 255;
  const std::string ext = extension(path);
  if (ext == ".gif") {
    const int delay = std::max(1, static_cast<int>(std::lround(100.0 / fps)));
    write_bytes_atomically(path, encode_gif(frames, delay, background));
    return;
  }
  check_video_container(path);
  write_with_ffmpeg(path, frames, fps, background, find_ffmpeg(), ffmpeg_codec(ext));
}

}  // namespace morphkit
