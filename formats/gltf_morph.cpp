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
#include "formats/write_file_atomically.h"

namespace morphkit {
namespace {

constexpr int kArrayBuffer = 34962;         // bufferView.target for vertex attributes
constexpr int kElementArrayBuffer = 34963;  // bufferView.target for indices

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Appends raw little-endian data as one buffer view (4-byte aligned: every element is 4 bytes),
// and an accessor on it; returns the accessor index.
class Builder {
public:
  explicit Builder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  template <class T>
  int accessor(const std::vector<T>& data, int component, int type, std::size_t count, int target,
               const std::vector<double>& min = {}, const std::vector<double>& max = {}) {
    std::vector<unsigned char>& bytes = model_.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bytes.size();
    view.byteLength = data.size() * sizeof(T);
    if (target) view.target = target;
    bytes.resize(bytes.size() + view.byteLength);
    std::memcpy(bytes.data() + view.byteOffset, data.data(), view.byteLength);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    a.componentType = component;
    a.type = type;
    a.count = count;
    a.minValues = min;
    a.maxValues = max;
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

private:
  tinygltf::Model& model_;
};

// Per-component min and max of packed vec3 data, as glTF requires for POSITION accessors.
std::pair<std::vector<double>, std::vector<double>> bounds3(const std::vector<float>& xyz) {
  std::vector<double> lo(3, 0.0);
  for (std::size_t k = 0; k < 3 && k < xyz.size(); ++k) lo[k] = xyz[k];
  std::vector<double> hi = lo;
  for (std::size_t i = 0; i < xyz.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], static_cast<double>(xyz[i]));
    hi[i % 3] = std::max(hi[i % 3], static_cast<double>(xyz[i]));
  }
  return {lo, hi};
}

void check(const MorphFrames& m) {
  const Eigen::Index nv = m.source.rows();
  if (m.frames.empty()) throw InvalidInput("write_gltf_morph: no frames");
  if (m.triangles.rows() == 0) throw InvalidInput("write_gltf_morph: no triangles");
  if (m.triangles.minCoeff() < 0 || m.triangles.maxCoeff() >= nv) {
    throw InvalidInput("write_gltf_morph: triangle vertex index out of range");
  }
  for (const MorphFrame& f : m.frames) {
    if (f.vertices.rows() != nv) throw InvalidInput("write_gltf_morph: frame vertex count differs");
  }
}

}  // namespace

void write_gltf_morph(const std::string& path, const MorphFrames& m,
                      const GltfMorphOptions& options) {
  check(m);
  const std::size_t nv = static_cast<std::size_t>(m.source.rows());
  const std::size_t nf = static_cast<std::size_t>(m.triangles.rows());
  const std::size_t nk = m.frames.size();
  const double flip = options.y_down ? -1.0 : 1.0;
  const auto xyz = [&](const Points2& V, std::size_t i) {
    return std::array<float, 3>{static_cast<float>(V(i, 0)), static_cast<float>(flip * V(i, 1)),
                                0.f};
  };

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "morphkit arap-interp";
  Builder b(model);

  std::vector<std::uint32_t> indices;
  for (std::size_t f = 0; f < nf; ++f) {
    const int c = options.y_down ? 2 : 1, d = options.y_down ? 1 : 2;
    for (int k : {0, c, d}) indices.push_back(static_cast<std::uint32_t>(m.triangles(f, k)));
  }
  std::vector<float> base, uv;
  const Eigen::RowVector2d lo = m.source.colwise().minCoeff(), hi = m.source.colwise().maxCoeff();
  const bool image = options.image_width > 0 && options.image_height > 0;
  for (std::size_t i = 0; i < nv; ++i) {
    for (float c : xyz(m.source, i)) base.push_back(c);
    const double x = m.source(i, 0), y = m.source(i, 1);
    if (image) {
      uv.push_back(static_cast<float>(x / options.image_width));
      uv.push_back(static_cast<float>(y / options.image_height));
    } else {
      // Without an image: the bounding box, upright (v grows downwards in glTF).
      const double w = std::max(hi.x() - lo.x(), 1e-300), h = std::max(hi.y() - lo.y(), 1e-300);
      uv.push_back(static_cast<float>((x - lo.x()) / w));
      uv.push_back(static_cast<float>(options.y_down ? (y - lo.y()) / h : (hi.y() - y) / h));
    }
  }

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.material = 0;
  primitive.indices = b.accessor(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                 TINYGLTF_TYPE_SCALAR, indices.size(), kElementArrayBuffer);
  const auto [base_lo, base_hi] = bounds3(base);
  primitive.attributes["POSITION"] = b.accessor(
      base, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, nv, kArrayBuffer, base_lo, base_hi);
  primitive.attributes["TEXCOORD_0"] =
      b.accessor(uv, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, nv, kArrayBuffer);
  for (const MorphFrame& frame : m.frames) {
    std::vector<float> delta;
    for (std::size_t i = 0; i < nv; ++i) {
      const auto p = xyz(frame.vertices, i), q = xyz(m.source, i);
      for (int k = 0; k < 3; ++k) delta.push_back(p[k] - q[k]);
    }
    const auto [lo3, hi3] = bounds3(delta);
    primitive.targets.push_back(
        {{"POSITION", b.accessor(delta, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, nv,
                                 kArrayBuffer, lo3, hi3)}});
  }
  tinygltf::Mesh mesh;
  mesh.name = "morph";
  mesh.primitives.push_back(primitive);
  mesh.weights.assign(nk, 0.0);
  mesh.weights[0] = 1.0;
  model.meshes.push_back(mesh);

  tinygltf::Material material;
  material.name = "shape";
  material.doubleSided = true;
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  model.materials.push_back(material);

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
