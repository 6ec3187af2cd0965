// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_triangle_layers.h"

#include <climits>

#include "formats/format_number.h"

namespace morphkit {

void write_triangle_layers(std::ostream& out, const TriangleLayers& layers) {
  if (layers.depth.size()) {
    out << "  \"depth\": [";
    for (Eigen::Index f = 0; f < layers.depth.size(); ++f) {
      out << (f ? ", " : "") << format_number(layers.depth[f]);
    }
    out << "],\n";
  }
  if (layers.part.size()) {
    out << "  \"parts\": [";
    for (Eigen::Index f = 0; f < layers.part.size(); ++f) out << (f ? ", " : "") << layers.part[f];
    out << "],\n  \"part_names\": [";
    for (std::size_t i = 0; i < layers.part_names.size(); ++i) {
      out << (i ? ", " : "")
          << JsonChecker::Json(layers.part_names[i])
                 .dump(-1, ' ', false, JsonChecker::Json::error_handler_t::replace);
    }
    out << "],\n";
  }
}

TriangleLayers read_triangle_layers(const JsonChecker& check, const JsonChecker::Json& root,
                                    long triangles) {
  TriangleLayers layers;
  if (const auto* depth = check.optional_member(root, "depth")) {
    check.array(*depth, "depth", triangles);
    layers.depth.resize(triangles);
    for (long f = 0; f < triangles; ++f) {
      layers.depth[f] = check.number((*depth)[static_cast<std::size_t>(f)],
                                     JsonChecker::index("depth", static_cast<std::size_t>(f)));
    }
  }
  const auto* parts = check.optional_member(root, "parts");
  const auto* names = check.optional_member(root, "part_names");
  if ((parts == nullptr) != (names == nullptr)) {
    check.fail(parts ? "parts" : "part_names", "\"parts\" and \"part_names\" go together");
  }
  if (parts) {
    const auto& n = check.array(*names, "part_names");
    if (n.empty()) check.fail("part_names", "no names");
    for (std::size_t i = 0; i < n.size(); ++i) {
      layers.part_names.push_back(check.string(n[i], JsonChecker::index("part_names", i)));
      if (layers.part_names.back().empty()) {
        check.fail(JsonChecker::index("part_names", i), "empty name");
      }
    }
    check.array(*parts, "parts", triangles);
    layers.part.resize(triangles);
    for (long f = 0; f < triangles; ++f) {
      layers.part[f] = check.integer((*parts)[static_cast<std::size_t>(f)],
                                     JsonChecker::index("parts", static_cast<std::size_t>(f)), 0,
                                     static_cast<long long>(n.size()) - 1);
    }
  }
  return layers;
}

}  // namespace morphkit
