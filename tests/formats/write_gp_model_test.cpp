// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/write_gp_model.h"

#include <catch2/catch.hpp>
#include <sstream>

#include "formats/binary_gp_model.h"
#include "formats/format_test_support.h"
#include "formats/read_gp_model_file.h"
#include "formats/small_posture_model.h"

using namespace morphkit;

namespace {

std::string written(const PostureModel& m, const std::string& path) {
  std::ostringstream o;
  write_gp_model(o, m, path);
  return o.str();
}

std::string binary(const PostureModel& m) { return test::gp_model_binary(m); }

}  // namespace

TEST_CASE("write gp model: binary for a name ending in .mkgp, JSON for any other",
          "[formats][posture]") {
  const PostureModel& m = test::small_posture_model();
  const std::string b = binary(m), j = test::gp_model_json(m);
  for (const char* path : {"m.mkgp", "dir/model.mkgp", "x.json.mkgp"}) {
    INFO(path);
    CHECK(written(m, path) == b);
  }
  // Case matters, and ".mkgp" alone is a hidden file's name, not an extension.
  for (const char* path :
       {"m.json", "-", "m.MKGP", "m.mkgp.json", "dir.mkgp/m", ".mkgp", "mkgp", ""}) {
    INFO(path);
    CHECK(written(m, path) == j);
  }
}

TEST_CASE("write gp model: both formats read back to the same model", "[formats][posture]") {
  test::ScratchDir dir;
  const PostureModel& m = test::small_posture_model();
  for (const char* name : {"m.mkgp", "m.json"}) {
    test::write_file(dir.path(name), written(m, dir.path(name)));
    const PostureModel back = read_gp_model_file(dir.path(name));
    INFO(name);
    CHECK(binary(back) == binary(m));
    CHECK(written(back, dir.path(name)) == test::read_file(dir.path(name)));
  }
}
