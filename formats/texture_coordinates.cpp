// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/texture_coordinates.h"

#include "core/errors.h"

namespace morphkit {

Points2 texture_coordinates(const Points2& V, int width, int height) {
  if (width < 1 || height < 1) throw InvalidInput("texture_coordinates: empty pixel frame");
  Points2 uv(V.rows(), 2);
  uv.col(0) = (V.col(0).array() + 0.5) / width;
  uv.col(1) = (V.col(1).array() + 0.5) / height;
  return uv;
}

}  // namespace morphkit
