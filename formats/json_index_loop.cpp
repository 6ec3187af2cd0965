// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_index_loop.h"

namespace morphkit {
namespace {

constexpr std::size_t kIndicesPerLine = 16;

}  // namespace

void write_index_loop(std::ostream& out, const std::vector<int>& loop, const std::string& indent) {
  out << "[";
  for (std::size_t i = 0; i < loop.size(); ++i) {
    out << (i == 0                     ? "\n"
            : i % kIndicesPerLine == 0 ? ",\n"
                                       : ", ")
        << (i % kIndicesPerLine == 0 ? indent + "  " : std::string()) << loop[i];
  }
  out << (loop.empty() ? std::string("]") : "\n" + indent + "]");
}

std::vector<int> read_index_loop(const JsonChecker& check, const JsonChecker::Json& v,
                                 const std::string& at, long long n) {
  const JsonChecker::Json& loop = check.array(v, at);
  if (loop.size() < 3) check.fail(at, "fewer than 3 vertices");
  std::vector<int> out;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    out.push_back(check.integer(loop[i], JsonChecker::index(at, i), 0, n - 1));
  }
  return out;
}

}  // namespace morphkit
