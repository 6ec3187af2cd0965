// SPDX-License-Identifier: GPL-3.0-or-later
// write_video(): GIF through encode_gif(), other containers through an `ffmpeg` found on PATH,
// here a stand-in script that records its arguments and its raw input.
#include "formats/video_writer.h"

#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/format_test_support.h"
#include "formats/gif_decoder.h"
#include "formats/gif_encoder.h"

using namespace morphkit;
using Catch::Contains;

namespace {

// Sets PATH for the lifetime of the object.
class PathSetting {
public:
  explicit PathSetting(const std::string& path) {
    const char* old = std::getenv("PATH");
    had_ = old != nullptr;
    if (had_) old_ = old;
    ::setenv("PATH", path.c_str(), 1);
  }
  ~PathSetting() {
    if (had_) {
      ::setenv("PATH", old_.c_str(), 1);
    } else {
      ::unsetenv("PATH");
    }
  }
  PathSetting(const PathSetting&) = delete;
  PathSetting& operator=(const PathSetting&) = delete;

private:
  bool had_ = false;
  std::string old_;
};

// An executable `ffmpeg` in `dir` running `body` (sh).
void fake_ffmpeg(const std::string& dir, const std::string& body) {
  const std::string path = dir + "/ffmpeg";
  test::write_file(path, "#!/bin/sh\n" + body + "\n");
  ::chmod(path.c_str(), 0755);
}

// The names in a folder, sorted.
std::vector<std::string> names_in(const std::string& folder) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<RgbaImage> two_frames() {
  RgbaImage a(3, 2, {255, 0, 0, 255}), b(3, 2, {0, 0, 255, 0});
  a.set(2, 1, {0, 0, 0, 128});  // half transparent black
  return {a, b};
}

}  // namespace

TEST_CASE("write_video: a .gif is encode_gif() with the delay of the frame rate",
          "[formats][video]") {
  test::ScratchDir dir;
  const std::vector<RgbaImage> frames = two_frames();
  const Rgba8 background{0, 255, 0, 255};
  for (const auto& [fps, delay] : {std::pair{25.0, 4}, std::pair{30.0, 3}, std::pair{1.0, 100},
                                   std::pair{120.0, 1}, std::pair{7.0, 14}}) {
    INFO("fps " << fps);
    write_video(dir.path("m.gif"), frames, fps, background);
    CHECK(test::read_file(dir.path("m.gif")) == encode_gif(frames, delay, background));
  }
  // The background shows through transparent pixels; it is made opaque first.
  write_video(dir.path("m.GIF"), {two_frames()[1]}, 10, {0, 0, 0, 0});
  const GreyImage first = decode_gif(test::read_file(dir.path("m.GIF")), "m.GIF");
  CHECK(first.pixels == std::vector<std::uint8_t>(6, 0));
  CHECK(dir.entries() == std::vector<std::string>{"m.GIF", "m.gif"});
}

TEST_CASE("write_video: frames, sizes and rates are checked first", "[formats][video]") {
  test::ScratchDir dir;
  CHECK_THROWS_WITH(write_video(dir.path("m.gif"), {}, 25), "write_video: no frame");
  CHECK_THROWS_WITH(write_video(dir.path("m.gif"), {RgbaImage(3, 2), RgbaImage(2, 3)}, 25),
                    "write_video: frames differ in size");
  for (const double fps : {0.5, 121.0, -1.0}) {
    CHECK_THROWS_WITH(write_video(dir.path("m.gif"), two_frames(), fps),
                      "write_video: fps must be in 1..120");
  }
  CHECK_THROWS_AS(write_video(dir.path("m.xyz"), {}, 25), InvalidInput);  // frames before names
  CHECK(dir.entries().empty());
  CHECK_THROWS_AS(write_video(dir.path("none/m.gif"), two_frames(), 25), OutputError);
}

TEST_CASE("write_video: unknown containers and a missing ffmpeg are OutputErrors",
          "[formats][video]") {
  test::ScratchDir dir;
  CHECK_NOTHROW(check_video_container("a.gif"));
  CHECK_NOTHROW(check_video_container("a.GIF"));
  for (const char* name : {"m.xyz", "m", "m.png"}) {
    INFO(name);
    CHECK_THROWS_AS(check_video_container(dir.path(name)), OutputError);
    CHECK_THROWS_AS(write_video(dir.path(name), two_frames(), 25), OutputError);
  }
  try {
    check_video_container(dir.path("m.xyz"));
  } catch (const OutputError& e) {
    CHECK(std::string(e.what()) ==
          dir.path("m.xyz") +
              ": unknown video container '.xyz' (hint: use .gif, .mp4, .mkv, "
              ".mov, .avi or .webm)");
  }
  const PathSetting empty(dir.path("no-such-folder"));
  for (const char* name : {"m.mp4", "m.MKV", "m.mov", "m.avi", "m.webm"}) {
    INFO(name);
    try {
      check_video_container(dir.path(name));
      FAIL("no OutputError");
    } catch (const OutputError& e) {
      CHECK_THAT(e.what(), Contains(": no video encoder for ") &&
                               Contains("ffmpeg is not installed (hint: use a .gif"));
    }
    CHECK_THROWS_AS(write_video(dir.path(name), two_frames(), 25), OutputError);
  }
  CHECK(test::read_file(dir.path("m.mp4")).empty());
}

TEST_CASE(
    "write_video: ffmpeg gets the frames as raw RGB over the background, then the file "
    "is renamed into place",
    "[formats][video]") {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir.path("bin"));
  std::filesystem::create_directories(dir.path("out"));
  // The stand-in writes its arguments beside the output and its input as the output.
  fake_ffmpeg(dir.path("bin"), "for a; do last=$a; done\necho \"$@\" > " + dir.path("args.txt") +
                                   "\ncat > \"$last\"");
  const PathSetting path(dir.path("bin") + ":/usr/bin:/bin");  // ours first
  CHECK_NOTHROW(check_video_container(dir.path("out/m.mp4")));
  write_video(dir.path("out/m.mp4"), two_frames(), 12.5, {0, 255, 0, 255});
  CHECK(names_in(dir.path("out")) == std::vector<std::string>{"m.mp4"});
  const std::string raw = test::read_file(dir.path("out/m.mp4"));
  REQUIRE(raw.size() == 2u * 3 * 2 * 3);
  // Frame 0: red, and black at alpha 128 over green at (2, 1); frame 1: all background.
  const auto rgb = [&](std::size_t frame, int x, int y) {
    const std::size_t at = frame * 18 + 3 * (static_cast<std::size_t>(y) * 3 + x);
    return std::vector<int>{static_cast<unsigned char>(raw[at]),
                            static_cast<unsigned char>(raw[at + 1]),
                            static_cast<unsigned char>(raw[at + 2])};
  };
  CHECK(rgb(0, 0, 0) == std::vector<int>{255, 0, 0});
  CHECK(rgb(0, 2, 1) == std::vector<int>{0, (255 * 127 + 127) / 255, 0});
  CHECK(rgb(1, 1, 1) == std::vector<int>{0, 255, 0});
  const std::string args = test::read_file(dir.path("args.txt"));
  CHECK_THAT(args, Contains("-f rawvideo -pix_fmt rgb24 -s 3x2 -r 12.5 -i -"));
  CHECK_THAT(args, Contains("pad=ceil(iw/2)*2:ceil(ih/2)*2 -c:v libx264 -pix_fmt yuv420p"));
  write_video(dir.path("out/m.avi"), two_frames(), 30);
  CHECK_THAT(test::read_file(dir.path("args.txt")), Contains("-c:v mjpeg"));
  write_video(dir.path("out/m.webm"), two_frames(), 30);
  CHECK_THAT(test::read_file(dir.path("args.txt")), Contains("-c:v libvpx-vp9"));
}

TEST_CASE("write_video: a failing ffmpeg is an OutputError and leaves nothing behind",
          "[formats][video]") {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir.path("bin"));
  std::filesystem::create_directories(dir.path("out"));
  fake_ffmpeg(dir.path("bin"), "for a; do last=$a; done\ncat > \"$last\"\nexit 1");
  const PathSetting path(dir.path("bin") + ":/usr/bin:/bin");  // ours first
  test::write_file(dir.path("out/m.mkv"), "old");
  CHECK_THROWS_WITH(write_video(dir.path("out/m.mkv"), two_frames(), 25),
                    dir.path("out/m.mkv") +
                        ": ffmpeg failed to encode the video (-c:v libx264 -pix_fmt yuv420p)");
  CHECK(names_in(dir.path("out")) == std::vector<std::string>{"m.mkv"});
  CHECK(test::read_file(dir.path("out/m.mkv")) == "old");
}

// ffmpeg's filter argument was not quoted for the shell, which refused the command; the frames
// then went to a closed pipe and SIGPIPE killed the process.
TEST_CASE("write_video: an ffmpeg that exits without reading is an OutputError, not SIGPIPE",
          "[formats][video]") {
  test::ScratchDir dir;
  std::filesystem::create_directories(dir.path("bin"));
  fake_ffmpeg(dir.path("bin"), "exit 1");
  const PathSetting path(dir.path("bin") + ":/usr/bin:/bin");                  // ours first
  const std::vector<RgbaImage> big(3, RgbaImage(1000, 1000, {1, 2, 3, 255}));  // 3 MB a frame
  struct sigaction before {
  }, after{};
  ::sigaction(SIGPIPE, nullptr, &before);
  CHECK_THROWS_AS(write_video(dir.path("m.mp4"), big, 25), OutputError);
  CHECK(names_in(dir.dir()) == std::vector<std::string>{"bin"});
  ::sigaction(SIGPIPE, nullptr, &after);
  CHECK(after.sa_handler == before.sa_handler);  // restored
}
