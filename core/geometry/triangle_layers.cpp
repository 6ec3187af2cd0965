// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/geometry/triangle_layers.h"

#include "core/errors.h"

namespace morphkit {

void check_triangle_layers(const TriangleLayers& layers, long triangles) {
  const auto count = [triangles](const char* what, long n) {
    if (n != 0 && n != triangles) {
      throw InvalidInput(std::string(what) + ": " + std::to_string(n) + " values for " +
                         std::to_string(triangles) + " triangles");
    }
  };
  count("depth", static_cast<long>(layers.depth.size()));
  count("parts", static_cast<long>(layers.part.size()));
  if (!layers.depth.allFinite()) throw InvalidInput("depth: a value is not finite");
  if (layers.part.size() == 0 && !layers.part_names.empty()) {
    throw InvalidInput("part_names given without parts");
  }
  const long names = static_cast<long>(layers.part_names.size());
  for (Eigen::Index f = 0; f < layers.part.size(); ++f) {
    if (layers.part[f] < 0 || layers.part[f] >= names) {
      throw InvalidInput("parts[" + std::to_string(f) + "]: part " +
                         std::to_string(layers.part[f]) + " has no name in part_names");
    }
  }
  for (const std::string& name : layers.part_names) {
    if (name.empty()) throw InvalidInput("part_names: an empty name");
  }
}

}  // namespace morphkit
