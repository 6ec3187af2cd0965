// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/morph_renderer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/errors.h"
#include "core/render/image_covers_mesh.h"

namespace morphkit {
namespace {

// Affine map from picture coordinates (X, Y) to image coordinates: u = m[0] + m[1] X + m[2] Y,
// v = m[3] + m[4] X + m[5] Y. false for a degenerate picture triangle.
bool affine_map(const double s[3][2], const double q[3][2], double m[6]) {
  Eigen::Matrix2d S, Q;
  S << s[1][0] - s[0][0], s[2][0] - s[0][0], s[1][1] - s[0][1], s[2][1] - s[0][1];
  Q << q[1][0] - q[0][0], q[2][0] - q[0][0], q[1][1] - q[0][1], q[2][1] - q[0][1];
  const double det = S.determinant();
  if (!(std::abs(det) > 1e-12)) return false;
  const Eigen::Matrix2d A = Q * S.inverse();
  const Eigen::Vector2d b =
      Eigen::Vector2d(q[0][0], q[0][1]) - A * Eigen::Vector2d(s[0][0], s[0][1]);
  m[0] = b.x(), m[1] = A(0, 0), m[2] = A(0, 1);
  m[3] = b.y(), m[4] = A(1, 0), m[5] = A(1, 1);
  return true;
}

void blend_over(std::uint8_t* p, Rgba8 c, double coverage) {
  const double a = coverage * c.a / 255.0, under = p[3] / 255.0 * (1 - a);
  const double alpha = a + under;
  if (alpha <= 0) return;
  const double src[3] = {static_cast<double>(c.r), static_cast<double>(c.g),
                         static_cast<double>(c.b)};
  for (int q = 0; q < 3; ++q) {
    p[q] = static_cast<std::uint8_t>(std::lround((src[q] * a + p[q] * under) / alpha));
  }
  p[3] = static_cast<std::uint8_t>(std::lround(alpha * 255));
}

// An anti-aliased segment of width w: coverage falls linearly over one pixel around w / 2.
void draw_segment(RgbaImage& img, const double a[2], const double b[2], double w, Rgba8 c) {
  const double reach = w / 2 + 1;
  const int c0 = std::max(0, static_cast<int>(std::floor(std::min(a[0], b[0]) - reach)));
  const int c1 = std::min(img.width - 1, static_cast<int>(std::ceil(std::max(a[0], b[0]) + reach)));
  const int r0 = std::max(0, static_cast<int>(std::floor(std::min(a[1], b[1]) - reach)));
  const int r1 =
      std::min(img.height - 1, static_cast<int>(std::ceil(std::max(a[1], b[1]) + reach)));
  const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
  for (int r = r0; r <= r1; ++r) {
    for (int col = c0; col <= c1; ++col) {
      const double px = col + 0.5 - a[0], py = r + 0.5 - a[1];
      const double s = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - s * dx, py - s * dy);
      const double coverage = std::clamp(w / 2 + 0.5 - d, 0.0, 1.0);
      if (coverage > 0)
        blend_over(&img.pixels[4 * (static_cast<std::size_t>(r) * img.width + col)], c, coverage);
    }
  }
}

}  // namespace

MorphRenderer::Texture MorphRenderer::premultiply(const RgbaImage& image, double sx, double sy) {
  return Texture{premultiplied_texture(image, "texture"), sx, sy};
}

void MorphRenderer::check_cover(const Texture& tex, const Points2& mesh, const char* which) const {
  const int i = first_vertex_outside_image(mesh, tex.width, tex.height, tex.scale_x, tex.scale_y);
  if (i < 0) return;
  throw InvalidInput(std::string(which) + " image (" + std::to_string(tex.width) + "x" +
                     std::to_string(tex.height) + " pixels) does not cover the " + which +
                     " mesh: vertex " + std::to_string(i) + " at (" + std::to_string(mesh(i, 0)) +
                     ", " + std::to_string(mesh(i, 1)) + ") is outside it");
}

MorphRenderer::MorphRenderer(Triangles F, Points2 source, Points2 target, TriangleLayers layers,
                             const RenderOptions& options)
    : F_(std::move(F)),
      source_(std::move(source)),
      target_(std::move(target)),
      layers_(std::move(layers)),
      options_(options) {
  const RenderOptions& o = options_;
  if (o.width < 1 || o.height < 1 || o.width > 16384 || o.height > 16384) {
    throw InvalidInput("render: picture size must be in 1..16384");
  }
  if (!(o.view.x1 > o.view.x0 && o.view.y1 > o.view.y0) || !std::isfinite(o.view.x0) ||
      !std::isfinite(o.view.x1) || !std::isfinite(o.view.y0) || !std::isfinite(o.view.y1)) {
    throw InvalidInput("render: the view box must have x0 < x1 and y0 < y1");
  }
  if (!(o.wire_width >= 0.25 && o.wire_width <= 16)) {
    throw InvalidInput("render: wire width must be in 0.25..16 pixels");
  }
  if (source_.rows() != target_.rows())
    throw InvalidInput("render: source and target sizes differ");
  try {
    check_triangle_layers(layers_, static_cast<long>(F_.rows()));
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string("render: ") + e.what());
  }
  for (Eigen::Index f = 0; f < F_.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (F_(f, k) < 0 || F_(f, k) >= source_.rows()) {
        throw InvalidInput("render: triangle " + std::to_string(f) + " has an index out of range");
      }
    }
  }
  if (o.fill == Fill::texture) {
    if (!o.source_image && !o.target_image)
      throw InvalidInput("render: texture fill needs an image");
    if (o.source_image) {
      source_texture_ = premultiply(*o.source_image, o.source_scale_x, o.source_scale_y);
      check_cover(source_texture_, source_, "source");
    }
    if (o.target_image) {
      target_texture_ = premultiply(*o.target_image, o.target_scale_x, o.target_scale_y);
      check_cover(target_texture_, target_, "target");
    }
  }
  order_.resize(static_cast<std::size_t>(F_.rows()));
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) {
    const Eigen::VectorXd& d = layers_.depth;
    const double da = d.size() ? d[a] : 0, db = d.size() ? d[b] : 0;
    return da != db ? da > db : a > b;
  });
  for (Eigen::Index f = 0; f < F_.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F_(f, k), b = F_(f, (k + 1) % 3);
      edges_.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
}

void MorphRenderer::render(const Points2& frame, double t, const Eigen::VectorXd& rotations,
                           RgbaImage& out, CoverageCanvas& canvas) const {
  const RenderOptions& o = options_;
  if (frame.rows() != source_.rows())
    throw InvalidInput("render: frame has the wrong vertex count");
  if (canvas.width() != o.width || canvas.height() != o.height) {
    throw InvalidInput("render: canvas size differs from the options");
  }
  canvas.clear();
  const double sx = o.width / (o.view.x1 - o.view.x0), sy = o.height / (o.view.y1 - o.view.y0);
  const auto to_picture = [&](Eigen::Index i, double p[2]) {
    p[0] = (frame(i, 0) - o.view.x0) * sx;
    p[1] = o.y_up ? (o.view.y1 - frame(i, 1)) * sy : (frame(i, 1) - o.view.y0) * sy;
  };
  Eigen::VectorXd values;
  if (o.fill == Fill::color_by) {
    values = triangle_values(o.color_by, source_, frame, F_, rotations, layers_);
  }
  const bool diverging = o.color_by == ColorBy::rotation;
  const double span = o.value_hi - o.value_lo;
  const float tw = static_cast<float>(std::clamp(t, 0.0, 1.0));
  const Texture* src = o.source_image ? &source_texture_ : &target_texture_;
  const Texture* tgt = o.target_image ? &target_texture_ : &source_texture_;
  const bool use_src = tw < 1 || !o.target_image, use_tgt = tw > 0 || !o.source_image;
  for (int f : order_) {
    double p[3][2];
    for (int k = 0; k < 3; ++k) to_picture(F_(f, k), p[k]);
    if (o.fill != Fill::texture) {
      Rgba8 c = o.color;
      if (o.fill == Fill::color_by) {
        const double v = values[f];
        const double s = diverging ? (o.value_hi > 0 ? v / o.value_hi : 0)
                                   : (span > 0 ? (v - o.value_lo) / span : 0);
        c = o.color_by == ColorBy::part
                ? colormap(ColorScale::categorical, v)
                : colormap(diverging ? ColorScale::diverging : ColorScale::sequential, s);
      }
      const float a = c.a, col[4] = {c.r * a / 255.0f, c.g * a / 255.0f, c.b * a / 255.0f, a};
      canvas.fill_triangle(p[0], p[1], p[2],
                           [&](int, int, float* rgba) { std::copy(col, col + 4, rgba); });
      continue;
    }
    double ms[6], mt[6];
    const auto image_points = [&](const Points2& mesh, const Texture& tex, double q[3][2]) {
      for (int k = 0; k < 3; ++k) {
        q[k][0] = (mesh(F_(f, k), 0) + 0.5) * tex.scale_x - 0.5;
        q[k][1] = (mesh(F_(f, k), 1) + 0.5) * tex.scale_y - 0.5;
      }
    };
    double qs[3][2], qt[3][2];
    image_points(o.source_image ? source_ : target_, *src, qs);
    image_points(o.target_image ? target_ : source_, *tgt, qt);
    if (!affine_map(p, qs, ms) || !affine_map(p, qt, mt)) continue;
    canvas.fill_triangle(p[0], p[1], p[2], [&](int c, int r, float* rgba) {
      const double X = c + 0.5, Y = r + 0.5;
      float a[4] = {0, 0, 0, 0}, b[4] = {0, 0, 0, 0};
      if (use_src) {
        sample_bilinear(*src, static_cast<float>(ms[0] + ms[1] * X + ms[2] * Y),
                        static_cast<float>(ms[3] + ms[4] * X + ms[5] * Y), a);
      }
      if (use_tgt) {
        sample_bilinear(*tgt, static_cast<float>(mt[0] + mt[1] * X + mt[2] * Y),
                        static_cast<float>(mt[3] + mt[4] * X + mt[5] * Y), b);
      }
      if (!use_tgt)
        std::copy(a, a + 4, rgba);
      else if (!use_src)
        std::copy(b, b + 4, rgba);
      else
        for (int q = 0; q < 4; ++q) rgba[q] = (1 - tw) * a[q] + tw * b[q];
    });
  }
  if (o.opaque)
    canvas.resolve(out, o.background);
  else
    canvas.resolve(out);
  if (o.wireframe) {
    for (const auto& [a, b] : edges_) {
      double pa[2], pb[2];
      to_picture(a, pa), to_picture(b, pb);
      draw_segment(out, pa, pb, o.wire_width, o.wire_color);
    }
  }
}

RgbaImage MorphRenderer::render(const Points2& frame, double t,
                                const Eigen::VectorXd& rotations) const {
  CoverageCanvas canvas(options_.width, options_.height);
  RgbaImage out;
  render(frame, t, rotations, out, canvas);
  return out;
}

}  // namespace morphkit
