// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/gltf_morph.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/format_number.h"
#include "formats/png_image.h"
#include "formats/texture_coordinates.h"
#include "formats/write_file_atomically.h"

namespace morphkit {
namespace {

constexpr int kArrayBuffer = 34962;         // bufferView.target for vertex attributes
constexpr int kElementArrayBuffer = 34963;  // bufferView.target for indices
constexpr int kLinear = 9729, kLinearMipmapLinear = 9987, kClampToEdge = 33071;
constexpr const char* kUnlit = "KHR_materials_unlit";

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Appends raw little-endian data as buffer views (each padded to 4 bytes, the largest element
// size), and accessors on them; returns the view or accessor index.
class Builder {
public:
  explicit Builder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  int view(const void* data, std::size_t size, int target) {
    std::vector<unsigned char>& bytes = model_.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = size;
    if (target) view.target = target;
    bytes.resize(bytes.size() + (size + 3) / 4 * 4, 0);
    if (size) std::memcpy(bytes.data() + view.byteOffset, data, size);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  template <class T>
  int accessor(const std::vector<T>& data, int component, int type, std::size_t count, int target,
               const std::vector<double>& min = {}, const std::vector<double>& max = {}) {
    tinygltf::Accessor a;
    a.bufferView = view(data.data(), data.size() * sizeof(T), target);
    a.componentType = component;
    a.type = type;
    a.count = count;
    a.minValues = min;
    a.maxValues = max;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int vec(const std::vector<float>& data, int type, int n, bool bounds = false) {
    std::vector<double> lo, hi;
    if (bounds) {  // per-component min and max, as glTF requires for POSITION accessors
      lo.assign(n, 0.0);
      for (std::size_t k = 0; k < lo.size() && k < data.size(); ++k) lo[k] = data[k];
      hi = lo;
      for (std::size_t i = 0; i < data.size(); ++i) {
        lo[i % n] = std::min(lo[i % n], static_cast<double>(data[i]));
        hi[i % n] = std::max(hi[i % n], static_cast<double>(data[i]));
      }
    }
    return accessor(data, TINYGLTF_COMPONENT_TYPE_FLOAT, type, data.size() / n, kArrayBuffer, lo,
                    hi);
  }

private:
  tinygltf::Model& model_;
};

void check(const MorphFrames& m, const GltfMorphOptions& o) {
  const Eigen::Index nv = m.source.rows();
  if (m.frames.empty()) throw InvalidInput("write_gltf_morph: no frames");
  if (m.triangles.rows() == 0) throw InvalidInput("write_gltf_morph: no triangles");
  if (m.triangles.minCoeff() < 0 || m.triangles.maxCoeff() >= nv) {
    throw InvalidInput("write_gltf_morph: triangle vertex index out of range");
  }
  for (const MorphFrame& f : m.frames) {
    if (f.vertices.rows() != nv) throw InvalidInput("write_gltf_morph: frame vertex count differs");
  }
  for (const GltfTexture* t : {&o.source, &o.target}) {
    if (t->image && (t->frame_width < 1 || t->frame_height < 1 || t->image->width < 1)) {
      throw InvalidInput("write_gltf_morph: a texture without its pixel frame");
    }
  }
}

// TEXCOORD_0 of `V` (packed u, v): in the side's pixel frame, or without one the bounding box of
// V, upright (v grows downwards in glTF).
std::vector<float> uvs(const Points2& V, const GltfTexture& t, const MeshFileFrame& frame) {
  Points2 uv;
  if (t.frame_width > 0 && t.frame_height > 0) {
    uv = texture_coordinates(V, t.frame_width, t.frame_height);
  } else {
    const Eigen::RowVector2d lo = V.colwise().minCoeff(), hi = V.colwise().maxCoeff();
    const double w = std::max(hi.x() - lo.x(), 1e-300), h = std::max(hi.y() - lo.y(), 1e-300);
    uv.resize(V.rows(), 2);
    uv.col(0) = (V.col(0).array() - lo.x()) / w;
    if (frame.flip_y) {
      uv.col(1) = (V.col(1).array() - lo.y()) / h;
    } else {
      uv.col(1) = (hi.y() - V.col(1).array()) / h;
    }
  }
  std::vector<float> out;
  for (Eigen::Index i = 0; i < uv.rows(); ++i) {
    out.push_back(static_cast<float>(uv(i, 0)));
    out.push_back(static_cast<float>(uv(i, 1)));
  }
  return out;
}

// A material named `name` showing `image` (unlit, clamped, embedded as PNG); returns its index.
int textured_material(tinygltf::Model& model, Builder& b, const RgbaImage& image,
                      const std::string& name, bool blend) {
  const std::string png = encode_png(image, 6);
  tinygltf::Image gltf_image;
  gltf_image.name = name;
  gltf_image.mimeType = "image/png";
  gltf_image.bufferView = b.view(png.data(), png.size(), 0);
  model.images.push_back(gltf_image);
  if (model.samplers.empty()) {
    tinygltf::Sampler sampler;
    sampler.magFilter = kLinear, sampler.minFilter = kLinearMipmapLinear;
    sampler.wrapS = sampler.wrapT = kClampToEdge;
    model.samplers.push_back(sampler);
  }
  tinygltf::Texture texture;
  texture.sampler = 0;
  texture.source = static_cast<int>(model.images.size()) - 1;
  model.textures.push_back(texture);
  tinygltf::Material material;
  material.name = name;
  material.doubleSided = true;
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.baseColorTexture.index =
      static_cast<int>(model.textures.size()) - 1;
  if (blend) material.alphaMode = "BLEND";
  material.extensions[kUnlit] = tinygltf::Value(tinygltf::Value::Object());
  model.materials.push_back(material);
  if (model.extensionsUsed.empty()) model.extensionsUsed.push_back(kUnlit);
  return static_cast<int>(model.materials.size()) - 1;
}

// The target layer of the cross-dissolve: `source_layer` 1e-3 of the source's size in front, the
// target image at the target's UVs, blended with opacity COLOR_0.a = frame i's t at frame i.
tinygltf::Primitive target_layer(tinygltf::Model& model, Builder& b,
                                 const tinygltf::Primitive& source_layer,
                                 const std::vector<float>& base, const MorphFrames& m,
                                 const GltfMorphOptions& options) {
  const std::size_t nv = base.size() / 3;
  tinygltf::Primitive layer = source_layer;
  const Eigen::RowVector2d extent = m.source.colwise().maxCoeff() - m.source.colwise().minCoeff();
  std::vector<float> front = base, colour;
  for (std::size_t i = 0; i < nv; ++i)
    front[3 * i + 2] = static_cast<float>(1e-3 * extent.maxCoeff());
  for (std::size_t i = 0; i < nv; ++i) colour.insert(colour.end(), {1.f, 1.f, 1.f, 0.f});
  layer.attributes["POSITION"] = b.vec(front, TINYGLTF_TYPE_VEC3, 3, true);
  layer.attributes["TEXCOORD_0"] =
      b.vec(uvs(m.target, options.target, options.frame), TINYGLTF_TYPE_VEC2, 2);
  layer.attributes["COLOR_0"] = b.vec(colour, TINYGLTF_TYPE_VEC4, 4);
  for (std::size_t k = 0; k < m.frames.size(); ++k) {
    const float t = static_cast<float>(m.frames[k].t);
    for (std::size_t i = 0; i < nv; ++i) {
      colour[4 * i] = colour[4 * i + 1] = colour[4 * i + 2] = 0.f, colour[4 * i + 3] = t;
    }
    layer.targets[k]["COLOR_0"] = b.vec(colour, TINYGLTF_TYPE_VEC4, 4);
  }
  layer.material = textured_material(model, b, *options.target.image, "target", true);
  return layer;
}

}  // namespace

void write_gltf_morph(const std::string& path, const MorphFrames& m,
                      const GltfMorphOptions& options) {
  check(m, options);
  const std::size_t nv = static_cast<std::size_t>(m.source.rows());
  const std::size_t nf = static_cast<std::size_t>(m.triangles.rows());
  const std::size_t nk = m.frames.size();
  const MeshFileFrame& frame = options.frame;
  const auto xyz = [&](const Points2& V, std::size_t i) {
    return std::array<float, 3>{static_cast<float>(V(i, 0)), static_cast<float>(frame.y(V(i, 1))),
                                0.f};
  };

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "morphkit arap-interp";
  Builder b(model);

  std::vector<std::uint32_t> indices;
  for (std::size_t f = 0; f < nf; ++f) {
    for (int k : frame.corners()) indices.push_back(static_cast<std::uint32_t>(m.triangles(f, k)));
  }
  std::vector<float> base;
  for (std::size_t i = 0; i < nv; ++i) {
    for (float c : xyz(m.source, i)) base.push_back(c);
  }
  // With one image only, it shows at every t on its own side's mesh (as morph-render draws it).
  const bool target_only = !options.source.image && options.target.image;
  const GltfTexture& first = target_only ? options.target : options.source;

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.indices = b.accessor(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                 TINYGLTF_TYPE_SCALAR, indices.size(), kElementArrayBuffer);
  primitive.attributes["POSITION"] = b.vec(base, TINYGLTF_TYPE_VEC3, 3, true);
  primitive.attributes["TEXCOORD_0"] =
      b.vec(uvs(target_only ? m.target : m.source, first, frame), TINYGLTF_TYPE_VEC2, 2);
  tinygltf::Value::Array target_names, frame_times;
  for (const MorphFrame& f : m.frames) {
    std::vector<float> delta;
    for (std::size_t i = 0; i < nv; ++i) {
      const auto p = xyz(f.vertices, i), q = xyz(m.source, i);
      for (int k = 0; k < 3; ++k) delta.push_back(p[k] - q[k]);
    }
    primitive.targets.push_back({{"POSITION", b.vec(delta, TINYGLTF_TYPE_VEC3, 3, true)}});
    target_names.emplace_back("t=" + format_number(f.t));
    frame_times.emplace_back(f.t);
  }
  tinygltf::Mesh mesh;
  mesh.name = "morph";
  mesh.weights.assign(nk, 0.0);
  mesh.weights[0] = 1.0;
  mesh.extras =
      tinygltf::Value(tinygltf::Value::Object{{"targetNames", tinygltf::Value(target_names)},
                                              {"frame_times", tinygltf::Value(frame_times)}});

  if (first.image) {
    primitive.material =
        textured_material(model, b, *first.image, target_only ? "target" : "source", false);
  } else {
    tinygltf::Material material;
    material.name = "shape";
    material.doubleSided = true;
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    model.materials.push_back(material);
    primitive.material = 0;
  }
  mesh.primitives.push_back(primitive);
  if (options.source.image && options.target.image) {
    mesh.primitives.push_back(target_layer(model, b, primitive, base, m, options));
  }
  model.meshes.push_back(mesh);

  tinygltf::Node node;
  node.mesh = 0;
  node.name = "morph";
  model.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::vector<float> times, weights(nk * nk, 0.f);
  for (std::size_t k = 0; k < nk; ++k) {
    times.push_back(static_cast<float>(k * options.seconds_per_frame));
    weights[k * nk + k] = 1.f;
  }
  tinygltf::AnimationSampler sampler;
  sampler.input = b.accessor(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, nk, 0,
                             {times.front()}, {times.back()});
  sampler.output =
      b.accessor(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, weights.size(), 0);
  sampler.interpolation = "LINEAR";
  tinygltf::AnimationChannel channel;
  channel.sampler = 0;
  channel.target_node = 0;
  channel.target_path = "weights";
  tinygltf::Animation animation;
  animation.name = "morph";
  animation.samplers.push_back(sampler);
  animation.channels.push_back(channel);
  model.animations.push_back(animation);
  model.buffers[0].uri.clear();

  const bool binary = ends_with(path, ".glb") || ends_with(path, ".GLB");
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary)) {
    throw OutputError(path, "glTF serialisation failed");
  }
  write_bytes_atomically(path, out.str());
}

}  // namespace morphkit
