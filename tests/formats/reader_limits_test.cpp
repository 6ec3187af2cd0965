// SPDX-License-Identifier: GPL-3.0-or-later
// Resource limits and crash regressions of the readers (issue 10, docs/robustness.md): hostile
// inputs are refused with a FormatError naming the limit, never by a crash or an exhausted memory.
#include <filesystem>
#include <fstream>
#include <streambuf>
#include <string>

#include "formats/bvh.h"
#include "formats/format_test_support.h"
#include "formats/json_calibration_skeleton.h"
#include "formats/json_compatible_mesh.h"
#include "formats/json_morph_frames.h"
#include "formats/json_polygon.h"
#include "formats/read_polygon.h"
#include "formats/silhouette.h"
#include "formats/skeleton_csv.h"

using namespace morphkit;
using Catch::Matchers::Contains;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

namespace {

// An endless stream of spaces: a reader must stop at its size limit instead of reading forever.
class EndlessSpaces : public std::streambuf {
public:
  EndlessSpaces() : buffer_(1 << 16, ' ') { refill(); }

protected:
  int_type underflow() override {
    refill();
    return traits_type::to_int_type(' ');
  }

private:
  void refill() { setg(buffer_.data(), buffer_.data(), buffer_.data() + buffer_.size()); }
  std::string buffer_;
};

std::string bvh(const std::string& hierarchy, const std::string& motion) {
  return "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n" + hierarchy + "}\nMOTION\n" + motion;
}

std::string read_bvh_error(const std::string& text) {
  ScratchDir dir;
  test::write_file(dir.path("a.bvh"), text);
  return format_error_message([&] { read_bvh_skeletons(dir.path("a.bvh")); });
}

std::string read_image_error(const std::string& name, const std::string& bytes) {
  ScratchDir dir;
  test::write_file(dir.path(name), bytes);
  return format_error_message([&] { read_polygon(dir.path(name)); });
}

std::string be32(unsigned v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

}  // namespace

TEST_CASE("bvh: an unknown channel name is refused (was an out-of-bounds write)", "[formats]") {
  CHECK_THAT(read_bvh_error(bvh(" CHANNELS 3 Xposition Yposition Qposition\n",
                                "Frames: 1\nFrame Time: 0.1\n0 0 0\n")),
             Contains("unknown channel 'Qposition'"));
}

TEST_CASE("bvh: a second CHANNELS line in one joint is refused (was an out-of-bounds read)",
          "[formats]") {
  CHECK_THAT(read_bvh_error(bvh(" CHANNELS 1 Xposition\n JOINT A\n {\n OFFSET 0 1 0\n CHANNELS 1 "
                                "Xrotation\n }\n CHANNELS 1 Yposition\n",
                                "Frames: 1\nFrame Time: 0.1\n0 0 0\n")),
             Contains("second CHANNELS"));
}

TEST_CASE("bvh: joints nested deeper than the limit are refused (was a stack overflow)",
          "[formats]") {
  std::string nested;
  for (int i = 0; i < 100000; ++i) nested += "JOINT a\n{\n";
  CHECK_THAT(read_bvh_error("HIERARCHY\nROOT Hips\n{\n" + nested), Contains("nested deeper"));
}

TEST_CASE("bvh: frame counts over the limit, or not integers, are refused", "[formats]") {
  const std::string h = " CHANNELS 1 Xposition\n";
  CHECK_THAT(read_bvh_error(bvh(h, "Frames: 1000000000\nFrame Time: 0.1\n0\n")),
             Contains("500000 frames"));
  CHECK_THAT(read_bvh_error(bvh(h, "Frames: 100\nFrame Time: 100000\n0\n")),
             Contains("after resampling"));
  CHECK_THAT(read_bvh_error(bvh(h, "Frames: 2.5\nFrame Time: 0.1\n0\n")), Contains("integer"));
}

TEST_CASE("bvh: a tiny frame time resamples without an integer overflow", "[formats]") {
  // Resampled times t up to the duration (plus 1e-9 of slack) give t / dt = 1e290 frames here,
  // which used to be converted to int (undefined behaviour); it is clamped to the last frame.
  std::string text =
      test::read_file(std::string(MORPHKIT_TESTDATA_DIR) + "/fuzz/fuzz_bvh/seed_cmu_like.bvh");
  const std::string dt = "Frame Time: 0.0333333333333333";
  REQUIRE(text.find(dt) != std::string::npos);
  text.replace(text.find(dt), dt.size(), "Frame Time: 1e-300");
  ScratchDir dir;
  test::write_file(dir.path("a.bvh"), text);
  BvhOptions options;
  options.rate = 1e10;
  const SkeletonSequence s = read_bvh_skeletons(dir.path("a.bvh"), options);
  REQUIRE(s.skeletons.size() >= 10);
  for (const Skeleton& k : s.skeletons) CHECK(k.allFinite());
}

TEST_CASE("silhouette: images declaring huge sizes are refused before decoding", "[formats]") {
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" + be32(1000000) +
                          be32(1000000) + std::string("\x08\0\0\0\0", 5);
  CHECK_THAT(read_image_error("a.png", png), Contains("over the limit"));
  CHECK_THAT(read_image_error("a.pgm", "P5\n# comment\n100000 100000\n255\n"),
             Contains("100000 by 100000 pixels is over the limit"));
  CHECK_THAT(read_image_error("a.gif", std::string("GIF89a\xff\xff\xff\xff\0\0\0", 13)),
             Contains("65535 by 65535"));
  std::string bmp(54, '\0');
  bmp[0] = 'B', bmp[1] = 'M';
  bmp[18] = bmp[19] = '\x60', bmp[20] = '\x0f';  // width 0x0f6060 = 1,007,712
  bmp[22] = '\x10';
  CHECK_THAT(read_image_error("a.bmp", bmp), Contains("1007712 by 16 pixels"));
}

TEST_CASE("silhouette: a corrupt image is a FormatError, not an OpenCV exception", "[formats]") {
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" + be32(64) +
                          be32(64) + std::string("\x08\0\0\0\0", 5);
  CHECK_THAT(read_image_error("a.png", png), Contains("cannot decode image"));
}

TEST_CASE("json polygon: more vertices than the limit are refused", "[formats]") {
  std::string text = "{\"polygon\": [[0,0]";
  for (std::size_t i = 0; i < kMaxPolygonVertices; ++i) text += ",[0,0]";
  std::istringstream in(text + "]}");
  CHECK_THAT(format_error_message([&] { read_polygon_json(in, "p.json"); }),
             Contains("250001 vertices, over the limit"));
}

TEST_CASE("json readers: an endless input stops at the size limit", "[formats]") {
  EndlessSpaces spaces;
  std::istream a(&spaces), b(&spaces), c(&spaces), d(&spaces);
  CHECK_THAT(format_error_message([&] { read_polygon_json(a, "p.json"); }),
             Contains("size limit of 16 MiB"));
  CHECK_THAT(format_error_message([&] { read_compatible_mesh_json(b, "m.json"); }),
             Contains("size limit of 128 MiB"));
  CHECK_THAT(format_error_message([&] { read_morph_frames_json(c, "f.json"); }),
             Contains("size limit of 256 MiB"));
  CHECK_THAT(format_error_message([&] { read_calibration_skeleton_json(d, "s.json"); }),
             Contains("size limit of 1 MiB"));
}

TEST_CASE("skeleton csv: a line of a million columns is refused before it is held", "[formats]") {
  const std::string path = std::filesystem::temp_directory_path() / "morphkit_wide.csv";
  {
    std::ofstream out(path, std::ios::binary);
    out << "frame,time";
    for (int i = 0; i < 1000000; ++i) out << ",HipCenter_x";
    out << "\n0,0\n";
  }
  CHECK_THAT(format_error_message([&] { read_skeleton_csv(path); }),
             Contains("morphkit_wide.csv: line 1: longer than 65536 bytes"));
  std::filesystem::remove(path);
}
