// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/warp/warp_morph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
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

// The inverse of a piecewise-linear forward map on a regular grid of image points: node (i, j)
// at image point (x0 + i step, y0 + j step) goes to frame point (F[2k], F[2k + 1]), k = j gw + i.
// Each cell is split into two triangles, rasterised into the width x height output (output
// pixel centre (c, r) is frame point ((c + 0.5) sx - 0.5, (r + 0.5) sy - 0.5)); every output
// pixel centre inside a triangle gets its image point by barycentric interpolation and
// covered = 1. Triangles are drawn in row-major cell order, so where the map folds the last
// one wins.
void invert_grid(const std::vector<double>& F, double x0, double y0, int step, int gw, int gh,
                 int width, int height, double sx, double sy, std::vector<float>& out,
                 std::vector<std::uint8_t>& covered) {
  out.assign(2 * static_cast<std::size_t>(width) * height, 0.0f);
  covered.assign(static_cast<std::size_t>(width) * height, 0);
  std::vector<double> px(static_cast<std::size_t>(gw) * gh), py(px.size());
  for (std::size_t k = 0; k < px.size(); ++k) {
    px[k] = (F[2 * k] + 0.5) / sx - 0.5, py[k] = (F[2 * k + 1] + 0.5) / sy - 0.5;
  }
  constexpr double kEps = 1e-9;
  const auto triangle = [&](std::size_t k0, std::size_t k1, std::size_t k2, double u0, double v0,
                            double u1, double v1, double u2, double v2) {
    const double ax = px[k0], ay = py[k0];
    const double e1x = px[k1] - ax, e1y = py[k1] - ay, e2x = px[k2] - ax, e2y = py[k2] - ay;
    const double det = e1x * e2y - e1y * e2x;
    if (!(std::abs(det) > 1e-12)) return;
    const double lo_x = std::min({ax, px[k1], px[k2]}), hi_x = std::max({ax, px[k1], px[k2]});
    const double lo_y = std::min({ay, py[k1], py[k2]}), hi_y = std::max({ay, py[k1], py[k2]});
    if (hi_x < 0 || hi_y < 0 || lo_x > width - 1 || lo_y > height - 1) return;
    const int c0 = std::max(0, static_cast<int>(std::ceil(lo_x - 1e-7)));
    const int c1 = std::min(width - 1, static_cast<int>(std::floor(hi_x + 1e-7)));
    const int r0 = std::max(0, static_cast<int>(std::ceil(lo_y - 1e-7)));
    const int r1 = std::min(height - 1, static_cast<int>(std::floor(hi_y + 1e-7)));
    // Barycentric coordinates l1, l2 and l0 = 1 - l1 - l2 are linear along a row,
    // l = A + B col: each row's covered span is solved for directly and the image point, also
    // linear in col, written without a test per pixel.
    const double inv = 1 / det;
    const double du1 = u1 - u0, dv1 = v1 - v0, du2 = u2 - u0, dv2 = v2 - v0;
    const double b1 = e2y * inv, b2 = -e1y * inv, b0 = -b1 - b2;
    for (int r = r0; r <= r1; ++r) {
      const double dy = r - ay;
      const double a1 = (-ax * e2y - dy * e2x) * inv, a2 = (e1x * dy + e1y * ax) * inv;
      const double a0 = 1 - a1 - a2;
      double lo = c0, hi = c1;
      bool empty = false;
      const auto limit = [&](double a, double b) {  // a + b col >= -kEps
        if (b > 0) {
          lo = std::max(lo, std::ceil((-kEps - a) / b));
        } else if (b < 0) {
          hi = std::min(hi, std::floor((-kEps - a) / b));
        } else if (a < -kEps) {
          empty = true;
        }
      };
      limit(a0, b0), limit(a1, b1), limit(a2, b2);
      if (empty || lo > hi) continue;
      const double ua = u0 + a1 * du1 + a2 * du2, ub = b1 * du1 + b2 * du2;
      const double va = v0 + a1 * dv1 + a2 * dv2, vb = b1 * dv1 + b2 * dv2;
      const std::size_t row = static_cast<std::size_t>(r) * width;
      float* o = out.data() + 2 * row;
      std::uint8_t* cov = covered.data() + row;
      for (int col = static_cast<int>(lo), end = static_cast<int>(hi); col <= end; ++col) {
        o[2 * col] = static_cast<float>(ua + ub * col);
        o[2 * col + 1] = static_cast<float>(va + vb * col);
        cov[col] = 1;
      }
    }
  };
  for (int j = 0; j + 1 < gh; ++j) {
    const double v0 = y0 + j * step, v1 = v0 + step;
    for (int i = 0; i + 1 < gw; ++i) {
      const double u0 = x0 + i * step, u1 = u0 + step;
      const std::size_t k00 = static_cast<std::size_t>(j) * gw + i, k10 = k00 + 1, k01 = k00 + gw,
                        k11 = k01 + 1;
      triangle(k00, k10, k11, u0, v0, u1, v0, u1, v1);
      triangle(k00, k11, k01, u0, v0, u1, v1, u0, v1);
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
    // The frame controls stay within |target_i - source_i| of either end: a grid reaching that
    // far (plus two cells) beyond each image covers the output near the image; pixels beyond
    // it take the exact backward map (render()).
    const double moved = (target_controls_ - source_controls_).rowwise().norm().maxCoeff();
    const int step = options_.grid_step;
    const std::size_t budget = options_.precompute ? std::size_t{1} << 23 : 0;
    const auto grid = [&](const PremultipliedTexture& image, const Points2& controls) {
      const int size = std::max(image.width, image.height);
      const double margin = std::min(std::ceil(moved) + 2.0 * step, 1.0 * size);
      const int m = static_cast<int>(std::ceil(margin / step)) * step;
      MlsGrid g;
      g.x0 = -m, g.y0 = -m;
      g.gw = (image.width - 1 + 2 * m + step - 1) / step + 1;
      g.gh = (image.height - 1 + 2 * m + step - 1) / step + 1;
      Points2 nodes(static_cast<Eigen::Index>(g.gw) * g.gh, 2);
      for (int j = 0; j < g.gh; ++j) {
        for (int i = 0; i < g.gw; ++i) {
          nodes.row(static_cast<Eigen::Index>(j) * g.gw + i) << g.x0 + i * step, g.y0 + j * step;
        }
      }
      g.field =
          std::make_shared<const MlsPrecomputed>(controls, std::move(nodes), options_.mls, budget);
      return g;
    };
    source_grid_ = grid(source_, source_controls_);
    target_grid_ = grid(target_, target_controls_);
  }
}

Points2 WarpMorph::controls_at(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  return (1 - t) * source_controls_ + t * target_controls_;
}

void WarpMorph::check_size(int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw InvalidInput("warp: output size must be 1..16384 pixels each way");
  }
}

void WarpMorph::compose(const std::vector<float>* to_source, const std::vector<float>* to_target,
                        float tw, int width, int height, RgbaImage& out) const {
  const bool use_source = to_source != nullptr, use_target = to_target != nullptr;
  out.width = width, out.height = height;
  out.pixels.resize(4 * static_cast<std::size_t>(width) * height);
  const Rgba8 bg = options_.background;
  for (std::size_t i = 0, n = static_cast<std::size_t>(width) * height; i < n; ++i) {
    float a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0}, c[4];
    if (use_source) sample_bilinear(source_, (*to_source)[2 * i], (*to_source)[2 * i + 1], a);
    if (use_target) sample_bilinear(target_, (*to_target)[2 * i], (*to_target)[2 * i + 1], b);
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

void WarpMorph::positions(bool source, const Points2& frame, int width, int height,
                          std::vector<float>& out_positions) const {
  const Points2& image_controls = source ? source_controls_ : target_controls_;
  if (frame.rows() != image_controls.rows() || frame.cols() != 2) {
    throw InvalidInput("warp: frame controls: " + std::to_string(frame.rows()) +
                       " rows, the morph has " + std::to_string(image_controls.rows()));
  }
  const double sx = static_cast<double>(source_.width) / width;
  const double sy = static_cast<double>(source_.height) / height;
  if (options_.method == WarpMethod::beier_neely) {
    const LineSegmentWarp warp(frame, image_controls, options_.lines);
    map_pixels([&](const Eigen::Vector2d& x) { return warp.map(x); }, width, height, sx, sy,
               options_.grid_step, out_positions);
  } else {
    const MlsGrid& g = source ? source_grid_ : target_grid_;
    std::vector<double> forward;
    g.field->map_nodes(frame, forward);
    std::vector<std::uint8_t> covered;
    invert_grid(forward, g.x0, g.y0, options_.grid_step, g.gw, g.gh, width, height, sx, sy,
                out_positions, covered);
    // Output pixels beyond the deformed grid: the exact backward MLS (frame -> image).
    std::unique_ptr<MlsWarp> backward;
    bool usable = true;
    for (std::size_t i = 0; i < covered.size(); ++i) {
      if (covered[i]) continue;
      const int c = static_cast<int>(i % width), r = static_cast<int>(i / width);
      Eigen::Vector2d x((c + 0.5) * sx - 0.5, (r + 0.5) * sy - 0.5);
      if (!backward && usable) {
        try {
          backward = std::make_unique<MlsWarp>(frame, image_controls, options_.mls);
        } catch (const InvalidInput&) {
          usable = false;  // frame controls coincide: keep the frame point
        }
      }
      if (backward) x = backward->map(x);
      out_positions[2 * i] = static_cast<float>(x.x());
      out_positions[2 * i + 1] = static_cast<float>(x.y());
    }
  }
}

void WarpMorph::render(double t, int width, int height, RgbaImage& out) const {
  check_size(width, height);
  t = std::clamp(t, 0.0, 1.0);
  const Points2 frame = controls_at(t);
  std::vector<float> to_source, to_target;
  const bool use_source = t<1, use_target = t> 0;
  if (use_source) positions(true, frame, width, height, to_source);
  if (use_target) positions(false, frame, width, height, to_target);
  compose(use_source ? &to_source : nullptr, use_target ? &to_target : nullptr,
          static_cast<float>(t), width, height, out);
}

void WarpMorph::render_image(bool source, const Points2& frame, int width, int height,
                             RgbaImage& out) const {
  check_size(width, height);
  std::vector<float> to_image;
  positions(source, frame, width, height, to_image);
  compose(source ? &to_image : nullptr, source ? nullptr : &to_image, source ? 0.0f : 1.0f, width,
          height, out);
}

RgbaImage WarpMorph::render_image(bool source, const Points2& frame, int width, int height) const {
  RgbaImage out;
  render_image(source, frame, width, height, out);
  return out;
}

RgbaImage WarpMorph::render(double t, int width, int height) const {
  RgbaImage out;
  render(t, width, height, out);
  return out;
}

}  // namespace morphkit
