// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>
#include <vector>

#include "core/geometry/polygon.h"
#include "core/triangulation/correspondence.h"

namespace morphkit {

/// Reads an anchors file and resolves it to vertex index pairs of P and Q.
/// File: `{"version": 1, "anchors": [[i, j], ...]}` (vertex indices) or
/// `{"version": 1, "anchors": [{"source": [x, y], "target": [x, y]}, ...]}` (points, each snapped
/// to the nearest vertex of its polygon). Mixed entries are allowed.
/// @throws FormatError for malformed JSON or entries; index range and cyclic order are checked
///   later by resample_with_anchors().
std::vector<AnchorPair> read_anchors(const std::string& path, const Points2& P, const Points2& Q);

}  // namespace morphkit
