// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/posture/procedural_motion.h"

#include <cmath>

#include "core/errors.h"
#include "core/geometry/pi.h"
#include "core/posture/random.h"

namespace morphkit {
namespace {

using V = Eigen::RowVector3d;

// A limb direction swung by `angle` about the body's left-right axis: 0 points down, positive
// forward (toward the camera when the subject faces it, i.e. -z in body coordinates).
V swing(double angle) { return V(0, -std::cos(angle), -std::sin(angle)); }

}  // namespace

std::vector<Skeleton> procedural_motion(const ProceduralMotionOptions& o) {
  const bool posing =
      o.kind == "calibrate" || o.kind == "reach" || o.kind == "hide" || o.kind == "cross";
  if (o.kind != "walk" && o.kind != "wave" && o.kind != "turn" && !posing) {
    throw InvalidInput("unknown motion '" + o.kind +
                       "' (walk, wave, turn, calibrate, reach, hide, cross)");
  }
  if (!(o.seconds > 0) || !(o.rate > 0) || !(o.height > 0)) {
    throw InvalidInput("motion duration, rate and height must be positive");
  }
  Random random(o.seed);
  const double s = o.height / 1.75;
  const double freq = random.uniform(0.8, 1.1), stride = random.uniform(0.35, 0.55);
  const double arm_amp = random.uniform(0.3, 0.6), wave_freq = random.uniform(1.2, 2.0);
  const double phase = random.uniform(0, 2 * kPi), lean = random.uniform(-0.05, 0.05);
  const int frames = static_cast<int>(std::lround(o.seconds * o.rate));
  std::vector<Skeleton> out;
  out.reserve(frames);
  for (int f = 0; f < frames; ++f) {
    const double t = f / o.rate, g = 2 * kPi * freq * t + phase;
    const bool walking = o.kind == "walk" || o.kind == "turn";
    // The posing motions hold the arms away from the body (calibrate); reach brings the right
    // hand in front of the belly, hide the left hand behind the back, cross both forearms in
    // front (the right one nearer), and back (p: 0 away, 1 there) every 4 seconds.
    const double p = o.kind == "calibrate" ? 0.0 : 0.5 - 0.5 * std::cos(2 * kPi * t / 4.0);
    const double leg = walking ? stride * std::sin(g) : 0.05 * std::sin(0.3 * g);
    Skeleton b;  // body coordinates: x to the subject's right, y up, -z forward
    b.row(0) = V(0, 0.95 * s + (walking ? 0.02 * s * std::cos(2 * g) : 0), 0);
    b.row(1) = b.row(0) + s * V(0, 0.12, lean * 0.12);
    b.row(2) = b.row(1) + s * V(0, 0.33, lean * 0.33);
    b.row(3) = b.row(2) + s * V(0, 0.2, 0.01);
    const double arm[2] = {walking ? arm_amp * std::sin(g) : 0.1 * std::sin(0.5 * g),
                           walking ? -arm_amp * std::sin(g) : 0.0};
    for (int side = 0; side < 2; ++side) {  // 0 left (-x), 1 right (+x)
      const double x = side == 0 ? -1 : 1;
      const int sh = side == 0 ? 4 : 8;
      b.row(sh) = b.row(2) + s * V(0.18 * x, -0.03, 0);
      V upper = swing(arm[side]), fore = swing(arm[side] + 0.3 + 0.2 * std::sin(g));
      if (o.kind == "wave" && side == 1) {
        const double a = 1.4 + 0.1 * std::sin(g);
        const double w = 0.4 * std::sin(2 * kPi * wave_freq * t);
        upper = V(std::sin(a), -std::cos(a), -0.2).normalized();
        fore = V(std::sin(w) * 0.6, std::cos(w), -0.3).normalized();
      }
      if (posing) {
        const double sway = 0.03 * std::sin(0.5 * g);
        upper = V(x * std::sin(0.6 + sway), -std::cos(0.6 + sway), 0);
        fore = V(x * std::sin(0.75 + sway), -std::cos(0.75 + sway), 0);
        const bool moves = (o.kind == "reach" && side == 1) || (o.kind == "hide" && side == 0) ||
                           o.kind == "cross";
        if (moves && p > 0) {
          // The hand ends across the belly, about 0.2 m in front of it (or behind the back for
          // hide); the elbow bends about 90 degrees in the picture plane.
          const double z = o.kind == "hide" ? 1 : o.kind == "cross" && side == 0 ? -0.4 : -1;
          upper = ((1 - p) * upper + p * V(0.05 * x, -0.9, 0.4 * z).normalized()).normalized();
          fore = ((1 - p) * fore + p * V(-0.85 * x, 0.05, 0.35 * z).normalized()).normalized();
        }
      }
      b.row(sh + 1) = b.row(sh) + 0.28 * s * upper;
      b.row(sh + 2) = b.row(sh + 1) + 0.25 * s * fore;
      b.row(sh + 3) = b.row(sh + 2) + 0.08 * s * fore;
      const int hip = side == 0 ? 12 : 16;
      const double thigh = posing ? 0 : side == 0 ? leg : -leg;
      const double knee =
          walking ? 0.5 * std::max(0.0, std::sin(g + (side ? kPi : 0) + 1.2)) : 0.05;
      b.row(hip) = b.row(0) + s * V(0.1 * x, -0.06, 0);
      // Posing legs stand apart (0.15 rad out to the side), so that they do not touch.
      const V out = V(x * std::sin(0.15), -std::cos(0.15), 0);
      b.row(hip + 1) = b.row(hip) + 0.44 * s * (posing ? out : swing(thigh));
      b.row(hip + 2) = b.row(hip + 1) + 0.42 * s * (posing ? out : swing(thigh - knee));
      b.row(hip + 3) = b.row(hip + 2) + s * V(0, -0.05, -0.12);
    }
    // Global placement: facing the camera (body -z is camera -z), walking toward it, or around.
    double yaw = 0;
    V root(0.1 * std::sin(0.2 * t), -1.0, 3.2);
    if (o.kind == "walk") root.z() = 3.4 - 1.2 * (t / o.seconds);
    if (o.kind == "turn") {
      yaw = 2 * kPi * t / o.seconds;
      root = V(0.6 * std::sin(yaw), -1.0, 2.8 - 0.6 * std::cos(yaw));
    }
    const double c = std::cos(yaw), sn = std::sin(yaw);
    Eigen::Matrix3d r;
    r << c, 0, sn, 0, 1, 0, -sn, 0, c;
    out.push_back((b * r.transpose()).rowwise() + root);
  }
  return out;
}

}  // namespace morphkit
