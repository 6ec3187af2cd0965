// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_posture_evaluation.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "formats/format_number.h"

namespace morphkit {
namespace {

std::string cm(double metres) { return format_number(std::round(metres * 1e6) / 1e4); }

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

}  // namespace

void write_posture_evaluation_json(std::ostream& out, const std::string& truth,
                                   const std::vector<EvaluatedPostures>& inputs) {
  const std::size_t frames = inputs.empty() ? 0 : inputs[0].profile.frames.size();
  out << "{\n  \"type\": \"posture_evaluation\",\n  \"version\": 1,\n  \"truth\": " << quoted(truth)
      << ",\n  \"frames\": " << frames << ",\n  \"inputs\": [";
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const PostureErrorProfile& p = inputs[i].profile;
    out << (i ? ",\n" : "\n") << "    {\"file\": " << quoted(inputs[i].file)
        << ", \"error_cm\": " << cm(p.overall) << ",\n     \"joints_cm\": {";
    for (int j = 0; j < kJointCount; ++j)
      out << (j ? ", \"" : "\"") << kJointNames[j] << "\": " << cm(p.joints[j]);
    out << "},\n     \"frames_cm\": [";
    for (std::size_t t = 0; t < p.frames.size(); ++t) out << (t ? ", " : "") << cm(p.frames[t]);
    out << "]}";
  }
  out << "\n  ]\n}\n";
}

}  // namespace morphkit
