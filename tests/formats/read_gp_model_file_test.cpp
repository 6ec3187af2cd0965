// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/read_gp_model_file.h"

#include <catch2/catch.hpp>
#include <sstream>

#include "formats/binary_gp_model.h"
#include "formats/format_test_support.h"
#include "formats/small_posture_model.h"

using namespace morphkit;
using Catch::Contains;
using test::format_error_message;

namespace {

std::string binary(const PostureModel& m) { return test::gp_model_binary(m); }

}  // namespace

TEST_CASE("gp model file: the reader is chosen by the first byte, not the name",
          "[formats][posture]") {
  test::ScratchDir dir;
  const PostureModel& model = test::small_posture_model();
  const std::string b = binary(model), j = test::gp_model_json(model);
  REQUIRE(static_cast<unsigned char>(b[0]) == 0x89);
  for (const char* name : {"binary.json", "binary.mkgp", "binary"}) {
    test::write_file(dir.path(name), b);
    INFO(name);
    CHECK(binary(read_gp_model_file(dir.path(name))) == b);  // bit for bit
  }
  for (const char* name : {"text.mkgp", "text.json", "text"}) {
    test::write_file(dir.path(name), j);
    INFO(name);
    CHECK(test::gp_model_json(read_gp_model_file(dir.path(name))) == j);
  }
}

TEST_CASE("gp model file: each reader's errors name the file", "[formats][posture]") {
  test::ScratchDir dir;
  const std::string b = binary(test::small_posture_model());
  CHECK_THAT(format_error_message([&] { read_gp_model_file(dir.path("none.mkgp")); }),
             Contains(dir.path("none.mkgp") + ": cannot open"));
  // Cut after the magic: the binary reader says what is missing.
  test::write_file(dir.path("cut.json"), b.substr(0, 100));
  CHECK_THAT(format_error_message([&] { read_gp_model_file(dir.path("cut.json")); }),
             Contains(dir.path("cut.json") + ": ") && Contains("truncated"));
  // 0x89 then anything else: still the binary reader.
  test::write_file(dir.path("magic.json"), "\x89{\"type\": \"gp_model\"}");
  CHECK_THAT(format_error_message([&] { read_gp_model_file(dir.path("magic.json")); }),
             Contains(dir.path("magic.json") + ": ") && !Contains("not valid JSON"));
  // Anything else goes to the JSON reader, an empty file too.
  test::write_file(dir.path("empty.mkgp"), "");
  CHECK_THAT(format_error_message([&] { read_gp_model_file(dir.path("empty.mkgp")); }),
             Contains(dir.path("empty.mkgp") + ": not valid JSON"));
  test::write_file(dir.path("text.mkgp"), "MKGP");
  CHECK_THAT(format_error_message([&] { read_gp_model_file(dir.path("text.mkgp")); }),
             Contains(dir.path("text.mkgp") + ": not valid JSON"));
}
