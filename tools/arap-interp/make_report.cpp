// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/arap-interp/make_report.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/interpolation/frame_quality.h"

namespace morphkit::tools::arap_interp {
namespace {

std::string key(int frame, const char* field) {
  char text[64];
  std::snprintf(text, sizeof text, "frames.%04d.%s", frame, field);
  return text;
}

}  // namespace

Report make_report(const Args& a, const MorphFrames& morph, const RotationAssignment& r,
                   double factorise_seconds, double frame_seconds) {
  Report report;
  report.set("tool", kTool);
  report.set("input", a.mesh);
  report.set("method", interpolation_method_name(a.arap.method));
  report.set("rotation.method", rotation_method_name(a.arap.rotation.method));
  report.set("rotation.start_triangle", r.start_triangle);
  report.set("rotation.total", r.total_rotation);
  report.set("rotation.largest_jump", r.largest_jump);
  report.set("rotation.changed", r.changed);
  report.set("triangles", morph.triangles.rows());
  report.set("vertices", morph.source.rows());
  int worst_inverted = 0;
  double min_angle = 180, max_distortion = 1;
  for (std::size_t i = 0; i < morph.frames.size(); ++i) {
    const MorphFrame& f = morph.frames[i];
    const FrameQuality q = frame_quality(morph.source, f.vertices, morph.triangles);
    const int k = static_cast<int>(i);
    report.set(key(k, "t"), f.t);
    report.set(key(k, "inverted"), q.inverted);
    report.set(key(k, "min_angle"), q.min_angle);
    report.set(key(k, "max_distortion"), q.max_distortion);
    report.set(key(k, "mean_distortion"), q.mean_distortion);
    report.set(key(k, "area_change"), q.area_ratio - 1.0);
    worst_inverted = std::max(worst_inverted, q.inverted);
    min_angle = std::min(min_angle, q.min_angle);
    max_distortion = std::max(max_distortion, q.max_distortion);
  }
  report.set("summary.max_inverted", worst_inverted);
  report.set("summary.min_angle", min_angle);
  report.set("summary.max_distortion", max_distortion);
  // Wall times: the only non-deterministic fields, never in the morph JSON.
  report.set("seconds.factorisation", factorise_seconds);
  report.set("seconds.per_frame", frame_seconds / std::max<std::size_t>(1, morph.frames.size()));
  return report;
}

}  // namespace morphkit::tools::arap_interp
