// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/plausibility_report.h"

#include <catch2/catch.hpp>
#include <sstream>

#include <nlohmann/json.hpp>

using namespace morphkit;

namespace {

std::vector<PlausibilityOfFile> two() {
  SkeletonPlausibility a;
  a.frames = 10;
  a.mean_bone_variation = 0.125;
  a.bone_variation[7] = 0.5;
  a.mean_asymmetry = 0.04;
  a.asymmetry[0] = 0.08;
  a.jitter = 0.0021;
  SkeletonPlausibility b = a;
  b.displacement = 0.031;
  return {{"raw.csv", a}, {"corrected.csv", b}};
}

}  // namespace

TEST_CASE("plausibility report: the table names every file with its figures", "[formats]") {
  const std::string t = plausibility_table(two());
  CHECK(t.find("12.500") != std::string::npos);                // bone variation, %
  CHECK(t.find("2.100") != std::string::npos);                 // jitter, mm
  CHECK(t.find("3.100  corrected.csv") != std::string::npos);  // displacement, cm
  CHECK(t.find("HandLeft") != std::string::npos);
  CHECK(t.find("HipCenter") == std::string::npos);  // the root has no bone
}

TEST_CASE("plausibility report: JSON version 1 with every figure", "[formats]") {
  std::ostringstream out;
  write_plausibility_json(out, "raw.csv", two());
  const nlohmann::json j = nlohmann::json::parse(out.str());
  CHECK(j["type"] == "posture_plausibility");
  CHECK(j["version"] == 1);
  CHECK(j["raw"] == "raw.csv");
  REQUIRE(j["inputs"].size() == 2);
  const auto& c = j["inputs"][1];
  CHECK(c["file"] == "corrected.csv");
  CHECK(c["frames"] == 10);
  CHECK(c["bone_variation_percent"].get<double>() == Approx(12.5));
  CHECK(c["jitter_mm"].get<double>() == Approx(2.1));
  CHECK(c["displacement_cm"].get<double>() == Approx(3.1));
  CHECK(c["bones_percent"]["HandLeft"].get<double>() == Approx(50));
  CHECK(c["asymmetry_pairs_percent"]["Shoulder"].get<double>() == Approx(8));
  CHECK(c["bones_percent"].size() == 19);
  CHECK(c["asymmetry_pairs_percent"].size() == 8);
}
