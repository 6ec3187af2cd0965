// SPDX-License-Identifier: GPL-3.0-or-later
// write_gltf_morph() with textures, read back by tinygltf (an independent reader and PNG decoder)
// on the bundled human and airplane: UVs, images, names, which way up, and the cross-dissolve a
// viewer composes from the two layers against morph-render's renderer.
#include <tiny_gltf.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/interpolation/arap_interpolator.h"
#include "core/render/morph_renderer.h"
#include "core/render/render_test_support.h"
#include "formats/format_test_support.h"
#include "formats/gltf_morph.h"
#include "formats/json_compatible_mesh.h"
#include "formats/obj.h"
#include "formats/png_image.h"

using namespace morphkit;

namespace {

const std::string kSilhouettes = std::string(MORPHKIT_TESTDATA_DIR) + "/silhouettes/";

// ct-triangulate's mesh of human.png and airplane.png (128 x 128 pixels), 5 ARAP frames.
MorphFrames human_airplane() {
  const std::string path =
      std::string(MORPHKIT_TESTDATA_DIR) + "/arap-interp/human_airplane_png.json";
  std::ifstream in(path);
  const CompatibleMesh mesh = read_compatible_mesh_json(in, path);
  const ArapInterpolator arap(mesh);
  MorphFrames m{mesh.triangles, mesh.source, mesh.target, {}, {}, {}};
  for (const double t : {0.0, 0.25, 0.5, 0.75, 1.0}) m.frames.push_back({t, arap.evaluate(t), {}});
  return m;
}

// Twice the size, each pixel repeated: a texture whose size is not the mesh's pixel frame.
RgbaImage doubled(const RgbaImage& a) {
  RgbaImage b(2 * a.width, 2 * a.height);
  for (int y = 0; y < b.height; ++y) {
    for (int x = 0; x < b.width; ++x) b.set(x, y, a.at(x / 2, y / 2));
  }
  return b;
}

// The floats of accessor `index` (tightly packed, as the writer lays them out).
std::vector<float> floats(const tinygltf::Model& g, int index) {
  const tinygltf::Accessor& a = g.accessors.at(index);
  const tinygltf::BufferView& v = g.bufferViews.at(a.bufferView);
  REQUIRE(a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT);
  std::vector<float> out(a.count * tinygltf::GetNumComponentsInType(a.type));
  REQUIRE(v.byteOffset + a.byteOffset + out.size() * 4 <= g.buffers[0].data.size());
  std::memcpy(out.data(), g.buffers[0].data.data() + v.byteOffset + a.byteOffset, out.size() * 4);
  return out;
}

std::vector<std::uint32_t> indices(const tinygltf::Model& g, int index) {
  const tinygltf::Accessor& a = g.accessors.at(index);
  const tinygltf::BufferView& v = g.bufferViews.at(a.bufferView);
  REQUIRE(a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  std::vector<std::uint32_t> out(a.count);
  std::memcpy(out.data(), g.buffers[0].data.data() + v.byteOffset + a.byteOffset, out.size() * 4);
  return out;
}

tinygltf::Model load(const std::string& path) {
  tinygltf::Model g;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  REQUIRE(loader.LoadBinaryFromFile(&g, &error, &warning, path));
  CHECK(error.empty());
  CHECK(warning.empty());
  return g;
}

// Texture point (u, v) as a point in the pixels of an image of `size` (centres at integers).
Points2 image_points(const std::vector<float>& uv, int width, int height) {
  Points2 p(static_cast<Eigen::Index>(uv.size() / 2), 2);
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    p(i, 0) = uv[2 * i] * width - 0.5, p(i, 1) = uv[2 * i + 1] * height - 0.5;
  }
  return p;
}

RgbaImage pixels_of(const tinygltf::Image& image) {
  REQUIRE(image.component == 4);
  REQUIRE(image.bits == 8);
  RgbaImage out(image.width, image.height);
  REQUIRE(image.image.size() == out.pixels.size());
  std::memcpy(out.pixels.data(), image.image.data(), out.pixels.size());
  return out;
}

}  // namespace

TEST_CASE("write_gltf_morph: textured glTF read back by tinygltf: UVs, images, names, y up") {
  const MorphFrames m = human_airplane();
  const RgbaImage source = read_rgba_image(kSilhouettes + "human_texture.png");
  const RgbaImage target = doubled(read_rgba_image(kSilhouettes + "airplane_texture.png"));
  GltfMorphOptions o;
  o.frame = mesh_file_frame(true);  // a silhouette mesh, as arap-interp decides
  o.source = {&source, 128, 128};
  o.target = {&target, 128, 128};
  test::ScratchDir dir;
  write_gltf_morph(dir.path("m.glb"), m, o);
  const tinygltf::Model g = load(dir.path("m.glb"));

  REQUIRE(g.meshes.size() == 1);
  const tinygltf::Mesh& mesh = g.meshes[0];
  CHECK(mesh.name == "morph");
  CHECK(g.animations.at(0).name == "morph");
  const tinygltf::Value& names = mesh.extras.Get("targetNames");
  const tinygltf::Value& times = mesh.extras.Get("frame_times");
  REQUIRE(names.ArrayLen() == 5);
  REQUIRE(times.ArrayLen() == 5);
  CHECK(names.Get(2).Get<std::string>() == "t=0.5");
  CHECK(times.Get(3).GetNumberAsDouble() == 0.75);
  CHECK(g.extensionsUsed == std::vector<std::string>{"KHR_materials_unlit"});

  REQUIRE(mesh.primitives.size() == 2);  // the source, and the target layer in front
  const Points2* sides[2] = {&m.source, &m.target};
  for (int layer = 0; layer < 2; ++layer) {
    INFO("layer " << layer);
    const tinygltf::Primitive& p = mesh.primitives[layer];
    const std::vector<float> uv = floats(g, p.attributes.at("TEXCOORD_0"));
    REQUIRE(uv.size() == static_cast<std::size_t>(2 * m.source.rows()));
    for (std::size_t i = 0; i < uv.size(); ++i) {
      const double expected = ((*sides[layer])(i / 2, i % 2) + 0.5) / 128;  // pixel / frame
      CHECK(uv[i] >= 0.f);
      CHECK(uv[i] <= 1.f);
      CHECK(uv[i] == Approx(expected).margin(1e-7));
    }
    const tinygltf::Material& material = g.materials.at(p.material);
    CHECK(material.extensions.count("KHR_materials_unlit") == 1);
    CHECK(material.alphaMode == (layer == 0 ? "OPAQUE" : "BLEND"));
    const int image = g.textures.at(material.pbrMetallicRoughness.baseColorTexture.index).source;
    const RgbaImage decoded = pixels_of(g.images.at(image));
    const RgbaImage& input = layer == 0 ? source : target;
    CHECK(decoded.width == input.width);
    CHECK(decoded.height == input.height);
    CHECK(decoded.pixels == input.pixels);
  }

  // y up: the head of the human (its top-most vertex in the y-down image) above its feet.
  Eigen::Index head = 0, feet = 0;
  m.source.col(1).minCoeff(&head);
  m.source.col(1).maxCoeff(&feet);
  const std::vector<float> position = floats(g, mesh.primitives[0].attributes.at("POSITION"));
  CHECK(position[3 * head + 1] > position[3 * feet + 1] + 100);
  std::ostringstream obj;
  ObjOptions obj_options;
  obj_options.frame = o.frame;
  write_obj(obj, m.source, m.triangles, obj_options);
  std::istringstream lines(obj.str());
  std::vector<double> obj_y;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream fields(line);
    std::string tag;
    double x = 0, y = 0;
    if (fields >> tag >> x >> y && tag == "v") obj_y.push_back(y);
  }
  REQUIRE(obj_y.size() == static_cast<std::size_t>(m.source.rows()));
  CHECK(obj_y[head] > obj_y[feet] + 100);
}

TEST_CASE("write_gltf_morph: the two layers compose morph-render's middle frame (PSNR >= 40 dB)") {
  const MorphFrames m = human_airplane();
  const RgbaImage source = read_rgba_image(kSilhouettes + "human_texture.png");
  const RgbaImage target = doubled(read_rgba_image(kSilhouettes + "airplane_texture.png"));
  GltfMorphOptions o;
  o.frame = mesh_file_frame(true);
  o.source = {&source, 128, 128};
  o.target = {&target, 128, 128};
  test::ScratchDir dir;
  write_gltf_morph(dir.path("m.gltf"), m, o);
  tinygltf::Model g;
  {
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    REQUIRE(loader.LoadASCIIFromFile(&g, &error, &warning, dir.path("m.gltf")));
  }
  const std::size_t middle = 2;  // t = 0.5
  const tinygltf::Primitive& a = g.meshes.at(0).primitives.at(0);
  const tinygltf::Primitive& b = g.meshes.at(0).primitives.at(1);

  // The frame as a viewer morphs it: POSITION + target `middle`, back in the y-down frame; the
  // target layer's opacity COLOR_0.a + its target's; the textures at the UVs of each layer.
  const std::vector<float> base = floats(g, a.attributes.at("POSITION"));
  const std::vector<float> front = floats(g, b.attributes.at("POSITION"));
  const std::vector<float> delta = floats(g, a.targets.at(middle).at("POSITION"));
  CHECK(floats(g, b.targets.at(middle).at("POSITION")) == delta);
  const std::vector<float> colour = floats(g, b.attributes.at("COLOR_0"));
  const std::vector<float> colour_delta = floats(g, b.targets.at(middle).at("COLOR_0"));
  const Eigen::Index nv = m.source.rows();
  Points2 frame(nv, 2);
  for (Eigen::Index i = 0; i < nv; ++i) {
    frame(i, 0) = base[3 * i] + delta[3 * i];
    frame(i, 1) = -(base[3 * i + 1] + delta[3 * i + 1]);
    CHECK(front[3 * i + 2] > base[3 * i + 2]);  // in front of the source layer
    CHECK(colour[4 * i + 3] + colour_delta[4 * i + 3] == 0.5f);
  }
  const float alpha = colour[3] + colour_delta[3];
  const std::vector<std::uint32_t> file_triangles = indices(g, a.indices);
  Triangles F(m.triangles.rows(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {  // written 0, 2, 1: y was flipped
    F.row(f) << file_triangles[3 * f], file_triangles[3 * f + 2], file_triangles[3 * f + 1];
  }
  const auto image = [&](const tinygltf::Primitive& p) {
    return pixels_of(g.images.at(
        g.textures.at(g.materials.at(p.material).pbrMetallicRoughness.baseColorTexture.index)
            .source));
  };
  const RgbaImage source_file = image(a), target_file = image(b);
  RenderOptions viewer;
  viewer.width = viewer.height = 256;
  viewer.view = {-0.5, -0.5, 127.5, 127.5};
  viewer.fill = Fill::texture;
  viewer.source_image = &source_file, viewer.target_image = &target_file;
  const MorphRenderer composed(
      F,
      image_points(floats(g, a.attributes.at("TEXCOORD_0")), source_file.width, source_file.height),
      image_points(floats(g, b.attributes.at("TEXCOORD_0")), target_file.width, target_file.height),
      {}, viewer);
  const RgbaImage shown = composed.render(frame, alpha);

  // morph-render's middle frame: --source-image, --target-image, --image-frame 128x128,
  // --view image --size 256x256.
  RenderOptions r = viewer;
  r.source_image = &source, r.target_image = &target;
  r.target_scale_x = r.target_scale_y = 2;
  const MorphRenderer renderer(m.triangles, m.source, m.target, {}, r);
  const RgbaImage expected = renderer.render(m.frames[middle].vertices, m.frames[middle].t);
  long inside = 0;
  const double db = test::psnr(
      shown, expected, [&](int x, int y) { return expected.at(x, y).a == 255 && ++inside; });
  INFO("PSNR " << db << " dB over " << inside << " pixels");
  CHECK(inside > 10000);
  CHECK(db >= 40);
  // A viewer that does not morph COLOR_0 shows the source layer alone: far from the dissolve.
  const double source_only = test::psnr(composed.render(frame, 0.0), expected,
                                        [&](int x, int y) { return expected.at(x, y).a == 255; });
  INFO("source layer alone: PSNR " << source_only << " dB");
  CHECK(source_only < 30);
}
