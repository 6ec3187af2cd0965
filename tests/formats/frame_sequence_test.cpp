// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/frame_sequence.h"

#include <catch2/catch.hpp>

#include "formats/format_test_support.h"

using namespace morphkit;

TEST_CASE("frame sequence: files appear only on commit, all at once", "[sequence]") {
  test::ScratchDir dir;
  {
    FrameSequenceWriter seq(dir.path("f_%04d.png"), 3);
    CHECK(seq.path(2) == dir.path("f_0002.png"));
    for (int i = 0; i < 3; ++i) seq.write(i, "frame " + std::to_string(i));
    for (const std::string& name : dir.entries()) CHECK(name[0] == '.');  // only temporaries
    seq.commit();
  }
  CHECK(dir.entries() == std::vector<std::string>{"f_0000.png", "f_0001.png", "f_0002.png"});
  CHECK(test::read_file(dir.path("f_0001.png")) == "frame 1");
}

TEST_CASE("frame sequence: a run that fails before commit leaves nothing behind", "[sequence]") {
  test::ScratchDir dir;
  {
    FrameSequenceWriter seq(dir.path("f_%d.png"), 4);
    seq.write(0, "a");
    seq.write(2, "c");
    CHECK_THROWS_AS(seq.commit(), OutputError);  // frames 1 and 3 missing
  }
  CHECK(dir.entries().empty());
  {
    FrameSequenceWriter seq(dir.path("g_%d.png"), 2);
    seq.write(0, "a");
  }  // destroyed without commit (an exception elsewhere)
  CHECK(dir.entries().empty());
}

TEST_CASE("frame sequence: patterns", "[sequence]") {
  test::ScratchDir dir;
  CHECK_THROWS_AS(FrameSequenceWriter(dir.path("f.png"), 2), OutputError);
  CHECK_THROWS_AS(FrameSequenceWriter(dir.path("f_%d_%d.png"), 2), OutputError);
  CHECK_THROWS_AS(FrameSequenceWriter(dir.path("f_%s.png"), 2), OutputError);
  CHECK(FrameSequenceWriter(dir.path("one.png"), 1).path(0) == dir.path("one.png"));
  CHECK(FrameSequenceWriter(dir.path("100%%_%03d.png"), 2).path(7) == dir.path("100%_007.png"));
  FrameSequenceWriter nested(dir.path("sub/f_%d.png"), 1);  // a missing folder is created
  nested.write(0, "x");
  nested.commit();
  CHECK(test::read_file(dir.path("sub/f_0.png")) == "x");
}
