// SPDX-License-Identifier: GPL-3.0-or-later
// Compatible-mesh JSON reader (formats/json_compatible_mesh.h), then check_compatible_mesh() on
// every mesh it accepts: the checker must report, never crash, on any structurally valid mesh.
#include <sstream>

#include "core/errors.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "formats/format_error.h"
#include "formats/json_compatible_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    morphkit::MeshProvenance provenance;
    const morphkit::CompatibleMesh mesh =
        morphkit::read_compatible_mesh_json(in, "fuzz.json", &provenance);
    (void)morphkit::check_compatible_mesh(mesh);
  } catch (const morphkit::FormatError&) {
  } catch (const morphkit::InvalidInput&) {
  }
  return 0;
}
