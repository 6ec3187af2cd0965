// SPDX-License-Identifier: GPL-3.0-or-later
// morph rendering with the real textures of ../shared/data/textures on the bundled silhouettes
// (the demo's case): skipped with a warning when the shared data is absent.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include <fstream>
#include "core/render/morph_renderer.h"

#include "formats/json_compatible_mesh.h"
#include "formats/png_image.h"

using namespace morphkit;

TEST_CASE("morph rendering: real textures at t = 0 and t = 1 match the images (PSNR >= 40 dB)",
          "[render]") {
  const std::string textures = std::string(MORPHKIT_SHARED_DATA_DIR) + "/textures/";
  if (!std::filesystem::exists(textures + "astronaut.png") ||
      !std::filesystem::exists(textures + "chelsea.png")) {
    WARN("skipped: " << textures << " is absent (../shared/data not available)");
    return;
  }
  // ct-triangulate's mesh of testdata/silhouettes/human.png and airplane.png (128 x 128 pixels).
  const std::string path =
      std::string(MORPHKIT_TESTDATA_DIR) + "/arap-interp/human_airplane_png.json";
  std::ifstream in(path);
  const CompatibleMesh mesh = read_compatible_mesh_json(in, path);
  const RgbaImage source = read_rgba_image(textures + "astronaut.png");  // 512 x 512
  const RgbaImage target = read_rgba_image(textures + "chelsea.png");    // 451 x 300, not square
  for (const double t : {0.0, 1.0}) {
    const RgbaImage& expected = t == 0 ? source : target;
    RenderOptions o;
    // The silhouettes' 128 x 128 frame shown at the texture's size: output pixel = texel.
    o.width = expected.width, o.height = expected.height;
    o.view = {-0.5, -0.5, 127.5, 127.5};
    o.fill = Fill::texture, o.source_image = &source, o.target_image = &target;
    o.source_scale_x = source.width / 128.0, o.source_scale_y = source.height / 128.0;
    o.target_scale_x = target.width / 128.0, o.target_scale_y = target.height / 128.0;
    const MorphRenderer renderer(mesh.triangles, mesh.source, mesh.target, {}, o);
    const RgbaImage frame = renderer.render(t == 0 ? mesh.source : mesh.target, t);
    double sum = 0;
    long n = 0;
    for (int y = 0; y < frame.height; ++y) {
      for (int x = 0; x < frame.width; ++x) {
        const Rgba8 p = frame.at(x, y), q = expected.at(x, y);
        if (p.a != 255) continue;  // inside the shape (boundary pixels are partly covered)
        sum += std::pow(p.r - q.r, 2) + std::pow(p.g - q.g, 2) + std::pow(p.b - q.b, 2);
        n += 3;
      }
    }
    REQUIRE(n > 3 * 5000);
    const double psnr = sum == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 * n / sum);
    INFO("t = " << t << ": PSNR " << psnr << " dB over " << n / 3 << " pixels");
    CHECK(psnr >= 40);
  }
}
