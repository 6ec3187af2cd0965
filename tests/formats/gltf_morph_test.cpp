// SPDX-License-Identifier: GPL-3.0-or-later
// write_gltf_morph(): the files are taken apart here (JSON, base64 buffer, GLB chunks) and every
// accessor compared with the morph it came from.
#include "formats/gltf_morph.h"

#include <catch2/catch.hpp>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "formats/format_error.h"
#include "formats/format_number.h"
#include "formats/format_test_support.h"
#include "formats/random_morph.h"

using namespace morphkit;
using test::random_morph;

namespace {

using Json = nlohmann::json;

struct Gltf {
  Json json;
  std::string buffer;  // buffer 0
};

std::string base64_decode(const std::string& text) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned bits = 0;
  int count = 0;
  for (const char c : text) {
    if (c == '=') break;
    const std::size_t v = kAlphabet.find(c);
    REQUIRE(v != std::string::npos);
    bits = bits << 6 | static_cast<unsigned>(v), count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>(bits >> count & 255);
    }
  }
  return out;
}

std::uint32_t le32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(s[at + i]);
  return v;
}

Gltf read_gltf(const std::string& path) {
  const std::string text = test::read_file(path);
  Gltf g;
  g.json = Json::parse(text);
  const std::string uri = g.json["buffers"][0]["uri"];
  const std::string prefix = "data:application/octet-stream;base64,";
  REQUIRE(uri.rfind(prefix, 0) == 0);
  g.buffer = base64_decode(uri.substr(prefix.size()));
  return g;
}

Gltf read_glb(const std::string& path) {
  const std::string file = test::read_file(path);
  REQUIRE(file.size() >= 28);
  CHECK(file.substr(0, 4) == "glTF");
  CHECK(le32(file, 4) == 2u);
  CHECK(le32(file, 8) == file.size());
  const std::uint32_t json_length = le32(file, 12);
  CHECK(le32(file, 16) == 0x4E4F534Au);  // "JSON"
  Gltf g;
  g.json = Json::parse(file.substr(20, json_length));
  const std::size_t bin = 20 + json_length;
  REQUIRE(file.size() >= bin + 8);
  CHECK(le32(file, bin + 4) == 0x004E4942u);  // "BIN\0"
  g.buffer = file.substr(bin + 8, le32(file, bin));
  CHECK_FALSE(g.json["buffers"][0].contains("uri"));
  return g;
}

// The values of accessor `index` (tightly packed, as the writer lays them out).
template <class T>
std::vector<T> values(const Gltf& g, const Json& index) {
  const Json& a = g.json["accessors"][index.get<std::size_t>()];
  const Json& view = g.json["bufferViews"][a["bufferView"].get<int>()];
  const std::string type = a["type"];
  const std::size_t n = a["count"].get<std::size_t>() * (type == "VEC3"   ? 3
                                                         : type == "VEC2" ? 2
                                                                          : 1);
  const std::size_t offset = view.value("byteOffset", 0u) + a.value("byteOffset", 0u);
  REQUIRE(view["byteLength"].get<std::size_t>() == n * sizeof(T));
  REQUIRE(offset + n * sizeof(T) <= g.buffer.size());
  std::vector<T> out(n);
  std::memcpy(out.data(), g.buffer.data() + offset, n * sizeof(T));
  return out;
}

const Json& primitive(const Gltf& g) { return g.json["meshes"][0]["primitives"][0]; }

// Checks every accessor of `g` against the morph.
void check_morph(const Gltf& g, const MorphFrames& m, const GltfMorphOptions& o) {
  const double flip = o.frame.flip_y ? -1 : 1;
  const Json& p = primitive(g);
  CHECK(p["mode"] == 4);  // triangles
  std::vector<std::uint32_t> indices;
  for (Eigen::Index f = 0; f < m.triangles.rows(); ++f) {
    for (const int k : o.frame.flip_y ? std::vector<int>{0, 2, 1} : std::vector<int>{0, 1, 2}) {
      indices.push_back(static_cast<std::uint32_t>(m.triangles(f, k)));
    }
  }
  CHECK(values<std::uint32_t>(g, p["indices"]) == indices);
  CHECK(g.json["accessors"][p["indices"].get<int>()]["componentType"] == 5125);
  const std::vector<float> position = values<float>(g, p["attributes"]["POSITION"]);
  const std::vector<float> uv = values<float>(g, p["attributes"]["TEXCOORD_0"]);
  const Eigen::Index nv = m.source.rows();
  REQUIRE(position.size() == static_cast<std::size_t>(3 * nv));
  REQUIRE(uv.size() == static_cast<std::size_t>(2 * nv));
  const Eigen::RowVector2d lo = m.source.colwise().minCoeff(), hi = m.source.colwise().maxCoeff();
  for (Eigen::Index i = 0; i < nv; ++i) {
    CHECK(position[3 * i] == static_cast<float>(m.source(i, 0)));
    CHECK(position[3 * i + 1] == static_cast<float>(flip * m.source(i, 1)));
    CHECK(position[3 * i + 2] == 0.f);
    const double x = m.source(i, 0), y = m.source(i, 1);
    if (o.source.frame_width > 0) {  // pixel centres at texel centres
      CHECK(uv[2 * i] == static_cast<float>((x + 0.5) / o.source.frame_width));
      CHECK(uv[2 * i + 1] == static_cast<float>((y + 0.5) / o.source.frame_height));
    } else {
      CHECK(uv[2 * i] == Approx((x - lo.x()) / (hi.x() - lo.x())).margin(1e-6));
      CHECK(uv[2 * i + 1] == Approx(o.frame.flip_y ? (y - lo.y()) / (hi.y() - lo.y())
                                                   : (hi.y() - y) / (hi.y() - lo.y()))
                                 .margin(1e-6));
    }
  }
  const Json& pos = g.json["accessors"][p["attributes"]["POSITION"].get<int>()];
  for (int k = 0; k < 3; ++k) {
    float mn = position[k], mx = position[k];
    for (std::size_t i = k; i < position.size(); i += 3) {
      mn = std::min(mn, position[i]), mx = std::max(mx, position[i]);
    }
    CHECK(pos["min"][k].get<double>() == mn);
    CHECK(pos["max"][k].get<double>() == mx);
  }
  REQUIRE(p["targets"].size() == m.frames.size());
  for (std::size_t k = 0; k < m.frames.size(); ++k) {
    const std::vector<float> delta = values<float>(g, p["targets"][k]["POSITION"]);
    REQUIRE(delta.size() == position.size());
    bool exact = true;
    for (Eigen::Index i = 0; i < nv; ++i) {
      exact &= delta[3 * i] == static_cast<float>(m.frames[k].vertices(i, 0)) - position[3 * i];
      exact &= delta[3 * i + 1] ==
               static_cast<float>(flip * m.frames[k].vertices(i, 1)) - position[3 * i + 1];
      exact &= delta[3 * i + 2] == 0.f;
    }
    CHECK(exact);
  }
  std::vector<double> weights(m.frames.size(), 0.0);
  weights[0] = 1;
  CHECK(g.json["meshes"][0]["weights"].get<std::vector<double>>() == weights);
  const Json& animation = g.json["animations"][0];
  CHECK(animation["channels"][0]["target"]["path"] == "weights");
  CHECK(animation["channels"][0]["target"]["node"] == 0);
  const Json& sampler = animation["samplers"][0];
  CHECK(sampler["interpolation"] == "LINEAR");
  const std::vector<float> times = values<float>(g, sampler["input"]);
  const std::vector<float> w = values<float>(g, sampler["output"]);
  const std::size_t nk = m.frames.size();
  REQUIRE(times.size() == nk);
  REQUIRE(w.size() == nk * nk);
  for (std::size_t k = 0; k < nk; ++k) {
    CHECK(times[k] == static_cast<float>(k * o.seconds_per_frame));
    for (std::size_t j = 0; j < nk; ++j) CHECK(w[k * nk + j] == (j == k ? 1.f : 0.f));
  }
  CHECK(g.json["meshes"][0]["name"] == "morph");
  CHECK(animation["name"] == "morph");
  const Json& extras = g.json["meshes"][0]["extras"];
  REQUIRE(extras["targetNames"].size() == nk);
  REQUIRE(extras["frame_times"].size() == nk);
  for (std::size_t k = 0; k < nk; ++k) {
    CHECK(extras["frame_times"][k].get<double>() == m.frames[k].t);
    CHECK(extras["targetNames"][k] == "t=" + format_number(m.frames[k].t));
  }
  CHECK(g.json["materials"][0]["doubleSided"] == true);
  CHECK(g.json["scenes"][0]["nodes"] == Json::array({0}));
  CHECK(g.json["nodes"][0]["mesh"] == 0);
}

}  // namespace

TEST_CASE("write_gltf_morph: .gltf is JSON with an embedded buffer, .glb is binary") {
  test::ScratchDir dir;
  const MorphFrames m = random_morph(5, false);
  write_gltf_morph(dir.path("m.gltf"), m);
  const Json j = Json::parse(test::read_file(dir.path("m.gltf")));
  CHECK(j["asset"]["version"] == "2.0");
  CHECK(j["meshes"][0]["primitives"][0]["targets"].size() == m.frames.size());
  CHECK(j["meshes"][0]["primitives"][0]["attributes"].contains("TEXCOORD_0"));
  CHECK(j["animations"][0]["channels"][0]["target"]["path"] == "weights");
  CHECK_THAT(j["buffers"][0]["uri"].get<std::string>(),
             Catch::StartsWith("data:application/octet-stream;base64,"));
  write_gltf_morph(dir.path("m.glb"), m);
  CHECK(test::read_file(dir.path("m.glb")).substr(0, 4) == "glTF");
  write_gltf_morph(dir.path("m.GLB"), m);
  CHECK(test::read_file(dir.path("m.GLB")) == test::read_file(dir.path("m.glb")));
}

TEST_CASE("write_gltf_morph: every accessor holds the morph, in JSON and binary alike") {
  for (unsigned seed = 20; seed < 24; ++seed) {
    const MorphFrames m = random_morph(seed, seed % 2 == 1);
    GltfMorphOptions o;
    o.seconds_per_frame = 0.25 + 0.01 * seed;
    o.frame.flip_y = seed % 2 == 0;
    if (seed >= 22) o.source.frame_width = 2000, o.source.frame_height = 1000;
    INFO("seed " << seed);
    test::ScratchDir dir;
    write_gltf_morph(dir.path("m.gltf"), m, o);
    write_gltf_morph(dir.path("m.glb"), m, o);
    const Gltf text = read_gltf(dir.path("m.gltf"));
    const Gltf binary = read_glb(dir.path("m.glb"));
    check_morph(text, m, o);
    check_morph(binary, m, o);
    CHECK(binary.buffer.substr(0, text.buffer.size()) == text.buffer);
    write_gltf_morph(dir.path("again.gltf"), m, o);  // deterministic bytes
    CHECK(test::read_file(dir.path("again.gltf")) == test::read_file(dir.path("m.gltf")));
  }
}

TEST_CASE("write_gltf_morph: one frame, one triangle") {
  const MorphFrames m = test::still_triangle(1);
  test::ScratchDir dir;
  write_gltf_morph(dir.path("one.glb"), m);
  const Gltf g = read_glb(dir.path("one.glb"));
  check_morph(g, m, {});
  CHECK(values<float>(g, primitive(g)["attributes"]["TEXCOORD_0"]) ==
        std::vector<float>{0, 1, 1, 1, 0, 0});
}

TEST_CASE("write_gltf_morph: inconsistent morphs are refused and nothing is written") {
  test::ScratchDir dir;
  const MorphFrames good = random_morph(6, false);
  MorphFrames m = good;
  m.frames.clear();
  CHECK_THROWS_WITH(write_gltf_morph(dir.path("e.glb"), m), "write_gltf_morph: no frames");
  m = good;
  m.triangles.resize(0, 3);
  CHECK_THROWS_WITH(write_gltf_morph(dir.path("e.glb"), m), "write_gltf_morph: no triangles");
  m = good;
  m.triangles(2, 1) = 6;
  CHECK_THROWS_WITH(write_gltf_morph(dir.path("e.glb"), m),
                    "write_gltf_morph: triangle vertex index out of range");
  m.triangles(2, 1) = -1;
  CHECK_THROWS_AS(write_gltf_morph(dir.path("e.glb"), m), InvalidInput);
  m = good;
  m.frames[3].vertices.conservativeResize(5, 2);
  CHECK_THROWS_WITH(write_gltf_morph(dir.path("e.gltf"), m),
                    "write_gltf_morph: frame vertex count differs");
  CHECK(dir.entries().empty());
  CHECK_THROWS_AS(write_gltf_morph(dir.path("none/m.glb"), good), OutputError);
}
