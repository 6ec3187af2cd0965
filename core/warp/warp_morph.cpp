// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/warp/warp_morph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include "core/errors.h"

namespace morphkit {
namespace {

using PointMap = std::function<Eigen::Vector2d(const Eigen::Vector2d&)>;

// Backward-mapped positions of every output pixel (x, y interleaved), evaluated on grid nodes
// and interpolated bilinearly between them.
void map_pixels(const PointMap& f, int width, int height, double sx, double sy, int step,
                std::vector<float>& out) {
  const int gw = (width - 1) / step + 2, gh = (height - 1) / step + 2;
  std::vector<double> node(2 * static_cast<std::size_t>(gw) * gh);
  const auto frame = [&](int c, int r) {
    return Eigen::Vector2d((c + 0.5) * sx - 0.5, (r + 0.5) * sy - 0.5);
  };
  for (int j = 0; j < gh; ++j) {
    for (int i = 0; i < gw; ++i) {
      const Eigen::Vector2d m =
          f(frame(std::min(i * step, width - 1), std::min(j * step, height - 1)));
      node[2 * (static_cast<std::size_t>(j) * gw + i)] = m.x();
      node[2 * (static_cast<std::size_t>(j) * gw + i) + 1] = m.y();
    }
  }
  out.resize(2 * static_cast<std::size_t>(width) * height);
  for (int r = 0; r < height; ++r) {
    const int j = r / step;
    const int r1 = std::min((j + 1) * step, height - 1);
    const double fy = r1 > j * step ? static_cast<double>(r - j * step) / (r1 - j * step) : 0;
    for (int c = 0; c < width; ++c) {
      const int i = c / step;
      const int c1 = std::min((i + 1) * step, width - 1);
      const double fx = c1 > i * step ? static_cast<double>(c - i * step) / (c1 - i * step) : 0;
      const double* n00 = &node[2 * (static_cast<std::size_t>(j) * gw + i)];
      const double* n01 = n00 + 2 * gw;
      for (int k = 0; k < 2; ++k) {
        const double top = (1 - fx) * n00[k] + fx * n00[k + 2];
        const double bottom = (1 - fx) * n01[k] + fx * n01[k + 2];
        out[2 * (static_cast<std::size_t>(r) * width + c) + k] =
            static_cast<float>((1 - fy) * top + fy * bottom);
      }
    }
  }
}

}  // namespace

WarpMorph::WarpMorph(const RgbaImage& source, const RgbaImage& target, Points2 source_controls,
                     Points2 target_controls, WarpMorphOptions options)
    : source_(premultiplied_texture(source, "source")),
      target_(premultiplied_texture(target, "target")),
      source_controls_(std::move(source_controls)),
      target_controls_(std::move(target_controls)),
      options_(options) {
  if (options_.grid_step < 1 || options_.grid_step > 64) {
    throw InvalidInput("warp: grid step must be 1..64");
  }
  if (options_.method == WarpMethod::beier_neely) {
    LineSegmentWarp(source_controls_, target_controls_, options_.lines);
    // Segment k at t is (1 - t) d_s + t d_t: it vanishes for some t exactly when the two
    // directions point opposite ways on one line.
    for (Eigen::Index k = 0; 2 * k < source_controls_.rows(); ++k) {
      const Eigen::Vector2d ds =
          (source_controls_.row(2 * k + 1) - source_controls_.row(2 * k)).transpose();
      const Eigen::Vector2d dt =
          (target_controls_.row(2 * k + 1) - target_controls_.row(2 * k)).transpose();
      const double cross = ds.x() * dt.y() - ds.y() * dt.x();
      if (std::abs(cross) <= 1e-9 * ds.norm() * dt.norm() && ds.dot(dt) < 0) {
        throw InvalidInput("segment " + std::to_string(k) +
                           " points the opposite way in the target: its length passes through "
                           "zero during the morph");
      }
    }
  } else {
    MlsWarp(source_controls_, target_controls_, options_.mls);
  }
}

Points2 WarpMorph::controls_at(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  return (1 - t) * source_controls_ + t * target_controls_;
}

void WarpMorph::render(double t, int width, int height, RgbaImage& out) const {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw InvalidInput("warp: output size must be 1..16384 pixels each way");
  }
  t = std::clamp(t, 0.0, 1.0);
  const Points2 frame = controls_at(t);
  const double sx = static_cast<double>(source_.width) / width;
  const double sy = static_cast<double>(source_.height) / height;
  std::vector<float> to_source, to_target;
  const bool use_source = t<1, use_target = t> 0;
  const auto positions = [&](const Points2& image_controls, std::vector<float>& out_positions) {
    if (options_.method == WarpMethod::beier_neely) {
      const LineSegmentWarp warp(frame, image_controls, options_.lines);
      map_pixels([&](const Eigen::Vector2d& x) { return warp.map(x); }, width, height, sx, sy,
                 options_.grid_step, out_positions);
    } else {
      const MlsWarp warp(frame, image_controls, options_.mls);
      map_pixels([&](const Eigen::Vector2d& x) { return warp.map(x); }, width, height, sx, sy,
                 options_.grid_step, out_positions);
    }
  };
  if (use_source) positions(source_controls_, to_source);
  if (use_target) positions(target_controls_, to_target);
  out.width = width, out.height = height;
  out.pixels.resize(4 * static_cast<std::size_t>(width) * height);
  const float tw = static_cast<float>(t);
  const Rgba8 bg = options_.background;
  for (std::size_t i = 0, n = static_cast<std::size_t>(width) * height; i < n; ++i) {
    float a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0}, c[4];
    if (use_source) sample_bilinear(source_, to_source[2 * i], to_source[2 * i + 1], a);
    if (use_target) sample_bilinear(target_, to_target[2 * i], to_target[2 * i + 1], b);
    for (int q = 0; q < 4; ++q)
      c[q] = !use_target ? a[q] : !use_source ? b[q] : (1 - tw) * a[q] + tw * b[q];
    std::uint8_t* p = &out.pixels[4 * i];
    if (options_.opaque) {
      const float under = 1 - c[3] / 255.0f,
                  bgc[3] = {static_cast<float>(bg.r), static_cast<float>(bg.g),
                            static_cast<float>(bg.b)};
      for (int q = 0; q < 3; ++q) {
        p[q] = static_cast<std::uint8_t>(std::clamp(std::lround(c[q] + bgc[q] * under), 0L, 255L));
      }
      p[3] = 255;
    } else {
      const long alpha = std::clamp(std::lround(c[3]), 0L, 255L);
      for (int q = 0; q < 3; ++q) {
        p[q] = alpha == 0 ? 0
                          : static_cast<std::uint8_t>(
                                std::clamp(std::lround(c[q] * 255.0f / c[3]), 0L, 255L));
      }
      p[3] = static_cast<std::uint8_t>(alpha);
    }
  }
}

RgbaImage WarpMorph::render(double t, int width, int height) const {
  RgbaImage out;
  render(t, width, height, out);
  return out;
}

}  // namespace morphkit
