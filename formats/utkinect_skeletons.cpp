// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/utkinect_skeletons.h"
#include "formats/parse_finite_number.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "formats/format_error.h"
#include "formats/read_text_file.h"

namespace morphkit {

SkeletonSequence read_utkinect_skeletons(const std::string& path, const UtkinectOptions& o) {
  std::istringstream in(read_text_file(path));
  in.imbue(std::locale::classic());
  SkeletonSequence seq;
  std::string line;
  for (int l = 1; std::getline(in, line); ++l) {
    std::istringstream fields(line);
    fields.imbue(std::locale::classic());
    std::vector<double> v;
    std::string word;
    while (fields >> word) {
      double x = 0;
      if (!parse_finite_number(word, x)) {
        throw FormatError(path, "line " + std::to_string(l) + ": column " +
                                    std::to_string(v.size() + 1) + ": not a finite number: '" +
                                    word + "'");
      }
      v.push_back(x);
    }
    if (v.empty()) continue;
    if (v.size() != 1 + 3 * kJointCount) {
      throw FormatError(path, "line " + std::to_string(l) + ": expected 61 fields, got " +
                                  std::to_string(v.size()));
    }
    if (o.increasing && !seq.times.empty() && v[0] / o.rate <= seq.times.back()) {
      if (std::llround(v[0]) == seq.frames.back()) continue;  // a repeated frame: keep the first
      throw FormatError(path, "line " + std::to_string(l) + ": column 1: frame " +
                                  std::to_string(std::llround(v[0])) + " is below the previous " +
                                  std::to_string(seq.frames.back()));
    }
    Skeleton s;
    for (int j = 0; j < kJointCount; ++j)
      for (int c = 0; c < 3; ++c) s(j, c) = v[1 + 3 * j + c];
    seq.frames.push_back(std::llround(v[0]));
    seq.times.push_back(v[0] / o.rate);
    seq.skeletons.push_back(s);
  }
  if (seq.skeletons.empty()) throw FormatError(path, "no skeleton lines");
  return seq;
}

}  // namespace morphkit
