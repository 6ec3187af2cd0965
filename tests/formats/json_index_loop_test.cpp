// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_index_loop.h"

#include <numeric>
#include <sstream>

#include "formats/format_test_support.h"

using namespace morphkit;
using morphkit::test::format_error_message;

TEST_CASE("json index loop: 16 indices per line, read back as written", "[formats]") {
  const JsonChecker check("m.json");
  for (const int n : {3, 16, 17, 40}) {
    std::vector<int> loop(static_cast<std::size_t>(n));
    std::iota(loop.begin(), loop.end(), 5);
    std::ostringstream out;
    write_index_loop(out, loop, "  ");
    const std::string text = out.str();
    // One line per started group of 16, plus the opening and closing lines.
    CHECK(std::count(text.begin(), text.end(), '\n') == 1 + (n + 15) / 16);
    CHECK(text.substr(0, 6) == "[\n    ");
    CHECK(text.substr(text.size() - 4) == "\n  ]");
    const JsonChecker::Json json = JsonChecker::Json::parse(text);
    CHECK(read_index_loop(check, json, "boundary", 5 + n) == loop);
  }
  std::ostringstream empty;
  write_index_loop(empty, {}, "  ");
  CHECK(empty.str() == "[]");
}

TEST_CASE("json index loop: the reader refuses short loops and indices out of range", "[formats]") {
  const JsonChecker check("m.json");
  const auto message = [&](const char* text, long long n) {
    return format_error_message(
        [&] { read_index_loop(check, JsonChecker::Json::parse(text), "holes[1]", n); });
  };
  CHECK_THAT(message("[0, 1]", 10), Catch::Contains("m.json: holes[1]: fewer than 3 vertices"));
  CHECK_THAT(message("[0, 1, 10]", 10), Catch::Contains("holes[1][2]"));
  CHECK_THAT(message("[0, -1, 2]", 10), Catch::Contains("holes[1][1]"));
  CHECK_THAT(message("{\"a\": 1}", 10), Catch::Contains("holes[1]"));
}
