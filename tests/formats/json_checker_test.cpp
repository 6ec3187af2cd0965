// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_checker.h"

#include <fstream>
#include <sstream>

#include "formats/format_test_support.h"

using namespace morphkit;
using morphkit::test::format_error_message;
using morphkit::test::ScratchDir;

TEST_CASE("json checker: parse(stream) reads from the stream's position, seekable or not",
          "[formats]") {
  ScratchDir dir;
  const JsonChecker check("a.json");
  test::write_file(dir.path("a.json"), "xyz{\"a\": [1, 2.5]}");
  std::ifstream file(dir.path("a.json"), std::ios::binary);
  CHECK(file.get() == 'x');
  CHECK(file.peek() == 'y');
  file.get();
  file.get();
  // The size is reserved from the position to the end, and reading starts at the position.
  CHECK(check.parse(file, 1000) == JsonChecker::Json::parse("{\"a\": [1, 2.5]}"));
  std::istringstream text("{\"b\": true}");
  CHECK(check.parse(text, 1000)["b"] == true);
  std::ifstream big(dir.path("a.json"), std::ios::binary);
  CHECK_THAT(format_error_message([&] { check.parse(big, 4); }),
             Catch::Contains("a.json: file over the size limit"));
}
