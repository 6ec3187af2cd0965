// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/plausibility_report.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "formats/format_number.h"

namespace morphkit {
namespace {

// Rounded to 1e-4 of the unit, so that the JSON does not carry rounding noise.
std::string number(double v) { return format_number(std::round(v * 1e4) / 1e4); }

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

}  // namespace

std::string plausibility_table(const std::vector<PlausibilityOfFile>& files) {
  std::string t = "bone var (%)  asymmetry (%)  jitter (mm)  displacement (cm)  file\n";
  char line[128];
  for (const PlausibilityOfFile& f : files) {
    const SkeletonPlausibility& p = f.plausibility;
    std::snprintf(line, sizeof line, "%12.3f  %13.3f  %11.3f  %17.3f  ",
                  100 * p.mean_bone_variation, 100 * p.mean_asymmetry, 1000 * p.jitter,
                  100 * p.displacement);
    t += line + f.file + "\n";
  }
  t += "\nbone var (%)    ";
  for (std::size_t i = 0; i < files.size(); ++i) {
    std::snprintf(line, sizeof line, "%9s", ("[" + std::to_string(i + 1) + "]").c_str());
    t += line;
  }
  t += "\n";
  for (int j = 1; j < kJointCount; ++j) {
    std::snprintf(line, sizeof line, "%-16s", std::string(kJointNames[j]).c_str());
    t += line;
    for (const PlausibilityOfFile& f : files) {
      std::snprintf(line, sizeof line, "%9.3f", 100 * f.plausibility.bone_variation[j]);
      t += line;
    }
    t += "\n";
  }
  return t;
}

void write_plausibility_json(std::ostream& out, const std::string& raw,
                             const std::vector<PlausibilityOfFile>& files) {
  out << "{\n  \"type\": \"posture_plausibility\",\n  \"version\": 1,\n  \"raw\": " << quoted(raw)
      << ",\n  \"inputs\": [";
  for (std::size_t i = 0; i < files.size(); ++i) {
    const SkeletonPlausibility& p = files[i].plausibility;
    out << (i ? ",\n" : "\n") << "    {\"file\": " << quoted(files[i].file)
        << ", \"frames\": " << p.frames
        << ", \"bone_variation_percent\": " << number(100 * p.mean_bone_variation)
        << ", \"asymmetry_percent\": " << number(100 * p.mean_asymmetry)
        << ", \"jitter_mm\": " << number(1000 * p.jitter)
        << ", \"displacement_cm\": " << number(100 * p.displacement)
        << ",\n     \"bones_percent\": {";
    for (int j = 1; j < kJointCount; ++j)
      out << (j > 1 ? ", \"" : "\"") << kJointNames[j]
          << "\": " << number(100 * p.bone_variation[j]);
    out << "},\n     \"asymmetry_pairs_percent\": {";
    for (std::size_t k = 0; k < kLeftRightBones.size(); ++k) {
      const std::string name(kJointNames[kLeftRightBones[k].first]);
      out << (k ? ", \"" : "\"") << name.substr(0, name.size() - 4)
          << "\": " << number(100 * p.asymmetry[k]);
    }
    out << "}}";
  }
  out << "\n  ]\n}\n";
}

}  // namespace morphkit
