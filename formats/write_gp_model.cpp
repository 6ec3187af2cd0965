// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/write_gp_model.h"

#include "formats/binary_gp_model.h"
#include "formats/json_gp_model.h"

namespace morphkit {

void write_gp_model(std::ostream& out, const PostureModel& model, const std::string& path) {
  const std::string suffix = ".mkgp";
  const bool binary = path.size() > suffix.size() &&
                      path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  if (binary) {
    write_gp_model_binary(out, model);
  } else {
    write_gp_model_json(out, model);
  }
}

}  // namespace morphkit
