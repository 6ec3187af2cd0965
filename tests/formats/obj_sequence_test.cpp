// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/obj_sequence.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/format_test_support.h"
#include "formats/random_morph.h"

using namespace morphkit;
using test::random_morph;

namespace {

// The `v` and `f` lines of an OBJ file (1-based indices made 0-based).
struct ObjMesh {
  Points2 vertices;
  Triangles triangles;
};

ObjMesh parse_obj(const std::string& text) {
  std::vector<double> v;
  std::vector<int> f;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::string kind;
    fields >> kind;
    if (kind == "v") {
      std::string x, y, z;
      fields >> x >> y >> z;
      v.push_back(std::strtod(x.c_str(), nullptr));
      v.push_back(std::strtod(y.c_str(), nullptr));
      CHECK(z == "0");
    } else if (kind == "f") {
      for (int k = 0, i = 0; k < 3 && fields >> i; ++k) f.push_back(i - 1);
    }
  }
  ObjMesh m;
  m.vertices.resize(static_cast<Eigen::Index>(v.size() / 2), 2);
  for (std::size_t i = 0; i < v.size(); ++i) m.vertices(i / 2, i % 2) = v[i];
  m.triangles.resize(static_cast<Eigen::Index>(f.size() / 3), 3);
  for (std::size_t i = 0; i < f.size(); ++i) m.triangles(i / 3, i % 3) = f[i];
  return m;
}

}  // namespace

TEST_CASE("write_obj_sequence: one numbered OBJ per frame, folder created") {
  test::ScratchDir dir;
  const MorphFrames m = random_morph(4, false);
  write_obj_sequence(dir.path("seq/deeper"), m);
  const std::string first = test::read_file(dir.path("seq/deeper/frame_0000.obj"));
  CHECK_THAT(first, Catch::StartsWith("# morphkit: 6 vertices, 4 triangles"));
  CHECK_FALSE(test::read_file(dir.path("seq/deeper/frame_0003.obj")).empty());
  CHECK(test::read_file(dir.path("seq/deeper/frame_0004.obj")).empty());
}

TEST_CASE("write_obj_sequence: each file holds its frame's vertices exactly, in frame order") {
  for (unsigned seed = 10; seed < 15; ++seed) {
    test::ScratchDir dir;
    const MorphFrames m = random_morph(seed, true);
    write_obj_sequence(dir.dir(), m);
    CHECK(dir.entries() == std::vector<std::string>{"frame_0000.obj", "frame_0001.obj",
                                                    "frame_0002.obj", "frame_0003.obj"});
    for (std::size_t i = 0; i < m.frames.size(); ++i) {
      INFO("seed " << seed << ", frame " << i);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04zu.obj", i);
      const ObjMesh obj = parse_obj(test::read_file(dir.path(name)));
      CHECK(obj.vertices == m.frames[i].vertices);
      CHECK(obj.triangles == m.triangles);
    }
  }
}

TEST_CASE("write_obj_sequence: four digits, then more; old files are replaced") {
  test::ScratchDir dir;
  MorphFrames m = random_morph(1, false);
  while (m.frames.size() < 10001) m.frames.push_back(m.frames.back());
  m.frames.back().vertices(0, 0) = 0.5;
  test::write_file(dir.path("frame_0000.obj"), "old");
  write_obj_sequence(dir.dir(), m);
  CHECK(dir.entries().size() == 10001);
  CHECK(parse_obj(test::read_file(dir.path("frame_10000.obj"))).vertices(0, 0) == 0.5);
  CHECK_THAT(test::read_file(dir.path("frame_0000.obj")), Catch::StartsWith("# morphkit"));
}

TEST_CASE("write_obj_sequence: no frames gives an empty folder") {
  test::ScratchDir dir;
  MorphFrames m = random_morph(2, false);
  m.frames.clear();
  write_obj_sequence(dir.path("out"), m);
  CHECK(dir.entries() == std::vector<std::string>{"out"});
  CHECK(std::filesystem::is_empty(dir.path("out")));
}

TEST_CASE("write_obj_sequence: a folder that cannot be made is an OutputError naming it") {
  test::ScratchDir dir;
  test::write_file(dir.path("file"), "x");
  try {
    write_obj_sequence(dir.path("file"), random_morph(3, false));
    FAIL("no OutputError");
  } catch (const OutputError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith(dir.path("file") + ": cannot create the folder"));
  }
  CHECK_THROWS_AS(write_obj_sequence(dir.path("file/sub"), random_morph(3, false)), OutputError);
}

TEST_CASE("write_obj_sequence: a frame write_obj refuses stops the sequence, no temporary left") {
  test::ScratchDir dir;
  MorphFrames m = random_morph(5, false);
  m.frames[2].vertices(1, 1) = NAN;
  CHECK_THROWS_AS(write_obj_sequence(dir.dir(), m), InvalidInput);
  CHECK(dir.entries() == std::vector<std::string>{"frame_0000.obj", "frame_0001.obj"});
  m = random_morph(5, false);
  m.triangles(0, 0) = 6;
  CHECK_THROWS_AS(write_obj_sequence(dir.path("other"), m), InvalidInput);
  CHECK(std::filesystem::is_empty(dir.path("other")));
}

TEST_CASE("write_obj_sequence: a texture gives DIR/morph.mtl naming it relative to DIR") {
  test::ScratchDir dir;
  test::write_file(dir.path("images/skin.png"), "not read");
  const MorphFrames m = random_morph(7, false);
  ObjOptions o;
  o.uv = Points2::Constant(m.source.rows(), 2, 0.5);
  write_obj_sequence(dir.path("seq"), m, o, dir.path("images/../images/skin.png"));
  CHECK(test::read_file(dir.path("seq/morph.mtl")).find("\nmap_Kd ../images/skin.png\n") !=
        std::string::npos);
  for (const char* name : {"seq/frame_0000.obj", "seq/frame_0003.obj"}) {
    const std::string obj = test::read_file(dir.path(name));
    INFO(name);
    CHECK(obj.find("\nmtllib morph.mtl\n") != std::string::npos);
    CHECK(obj.find("\nvt 0.5 0.5\n") != std::string::npos);
    CHECK(obj.find("\nusemtl texture\nf ") != std::string::npos);
  }
}
