// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/write_file_atomically.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <stdexcept>

#include "formats/format_test_support.h"

using namespace morphkit;
using morphkit::test::ScratchDir;

TEST_CASE("write_file_atomically: writes the content and leaves no temporary file") {
  ScratchDir scratch;
  const std::string target = scratch.path("out.txt");
  write_file_atomically(target, [](std::ostream& out) { out << "hello\n"; });
  CHECK(test::read_file(target) == "hello\n");
  CHECK(scratch.entries() == std::vector<std::string>{"out.txt"});

  write_file_atomically(target, [](std::ostream& out) { out << "replaced"; });
  CHECK(test::read_file(target) == "replaced");
  CHECK(scratch.entries() == std::vector<std::string>{"out.txt"});
}

TEST_CASE("write_file_atomically: a throwing writer leaves the old file byte-identical") {
  ScratchDir scratch;
  const std::string target = scratch.path("mesh.json");
  const std::string old_content("old\0content\r\n", 13);
  test::write_file(target, old_content);
  const auto throwing_writer = [](std::ostream& out) {
    out << std::string(100000, 'x');
    throw std::runtime_error("writer failed half-way");
  };
  CHECK_THROWS_WITH(write_file_atomically(target, throwing_writer), "writer failed half-way");
  CHECK(test::read_file(target) == old_content);
  CHECK(scratch.entries() == std::vector<std::string>{"mesh.json"});
}

TEST_CASE("write_file_atomically: a throwing writer creates no file when none existed") {
  ScratchDir scratch;
  CHECK_THROWS_AS(write_file_atomically(scratch.path("new.json"),
                                        [](std::ostream&) { throw OutputError("x", "y"); }),
                  OutputError);
  CHECK(scratch.entries().empty());
}

TEST_CASE("write_file_atomically: unwritable targets give OutputError naming the file") {
  ScratchDir scratch;
  const auto noop = [](std::ostream& out) { out << "x"; };
  const std::string missing = scratch.path("no/such/folder/out.json");
  CHECK_THROWS_WITH(write_file_atomically(missing, noop), Catch::StartsWith(missing + ": "));
  CHECK_THROWS_AS(write_file_atomically(scratch.dir(), noop), OutputError);
  CHECK_THROWS_WITH(write_file_atomically(scratch.dir(), noop), Catch::Contains("is a directory"));
  CHECK_THROWS_AS(write_file_atomically("", noop), OutputError);
}

TEST_CASE("write_bytes_atomically: binary content round-trips exactly") {
  ScratchDir scratch;
  std::string bytes;
  for (int i = 0; i < 1024; ++i) bytes.push_back(static_cast<char>(i * 37 % 256));
  write_bytes_atomically(scratch.path("blob.bin"), bytes);
  CHECK(test::read_file(scratch.path("blob.bin")) == bytes);
}

TEST_CASE("write_file_atomically: a device is written into, never replaced") {
  namespace fs = std::filesystem;
  if (!fs::exists("/dev/null")) {
    WARN("no /dev/null here; skipped");
    return;
  }
  morphkit::write_file_atomically("/dev/null", [](std::ostream& out) { out << "discarded\n"; });
  CHECK(fs::status("/dev/null").type() == fs::file_type::character);
}
