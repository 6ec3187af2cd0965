// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_text_file.h"

#include <catch2/catch.hpp>
#include <string>

#include "formats/format_test_support.h"

using namespace morphkit;
using morphkit::test::ScratchDir;

TEST_CASE("read_text_file: missing files and folders give one-line FormatErrors") {
  ScratchDir scratch;
  const std::string missing = scratch.path("missing.json");
  const std::string message = test::format_error_message([&] { read_text_file(missing); });
  CHECK(message == missing + ": cannot open: no such file");
  CHECK(test::format_error_message([&] { read_text_file(scratch.dir()); }) ==
        scratch.dir() + ": is a directory");
  test::write_file(scratch.path("empty"), "");
  CHECK(read_text_file(scratch.path("empty")).empty());
}

TEST_CASE("read_text_file: the bytes come back exactly, CR, NUL and no final newline included") {
  ScratchDir scratch;
  const std::string text = std::string("a\r\nb") + '\0' + "c";
  test::write_file(scratch.path("t.txt"), text);
  CHECK(read_text_file(scratch.path("t.txt")) == text);
}
