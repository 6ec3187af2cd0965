// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_compatible_mesh.h"

#include <climits>
#include <iterator>

#include "core/errors.h"
#include "formats/format_number.h"
#include "formats/json_checker.h"
#include "formats/json_triangle_layers.h"

namespace morphkit {
namespace {

using Json = JsonChecker::Json;

constexpr int kIndicesPerLine = 16;

std::string quoted(const std::string& s) {
  return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
}

void check_writable(const CompatibleMesh& mesh) {
  const auto fail = [](const std::string& problem) {
    throw InvalidInput("write_compatible_mesh_json: " + problem);
  };
  const Eigen::Index n = mesh.source.rows();
  if (mesh.target.rows() != n) fail("source and target vertex counts differ");
  if (!mesh.source.array().isFinite().all() || !mesh.target.array().isFinite().all())
    fail("non-finite vertex coordinate");
  if (mesh.num_input_vertices < 0 || mesh.num_input_vertices > n) {
    fail("num_input_vertices out of range");
  }
  const auto in_range = [n](int i) { return i >= 0 && i < n; };
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (!in_range(mesh.triangles(f, k))) fail("triangle vertex index out of range");
    }
  }
  for (int b : mesh.boundary) {
    if (!in_range(b)) fail("boundary vertex index out of range");
  }
  for (const std::vector<int>& hole : mesh.holes) {
    for (int b : hole) {
      if (!in_range(b)) fail("hole vertex index out of range");
    }
  }
  try {
    check_triangle_layers(mesh.layers, static_cast<long>(mesh.triangles.rows()));
  } catch (const InvalidInput& e) {
    fail(e.what());
  }
}

void write_side(std::ostream& out, const char* key, const Points2& V, const std::string& file,
                const std::string& image, int width, int height) {
  out << "  \"" << key << "\": {\n    \"vertices\": [";
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    out << (i ? ",\n      [" : "\n      [") << format_number(V(i, 0)) << ", "
        << format_number(V(i, 1)) << "]";
  }
  out << (V.rows() ? "\n    ]" : "]");
  if (!file.empty()) out << ",\n    \"file\": " << quoted(file);
  if (!image.empty()) out << ",\n    \"image\": " << quoted(image);
  if (width > 0 && height > 0) out << ",\n    \"image_size\": [" << width << ", " << height << "]";
  out << "\n  },\n";
}

void write_loop(std::ostream& out, const std::vector<int>& loop, const char* indent) {
  out << "[";
  for (std::size_t i = 0; i < loop.size(); ++i) {
    out << (i == 0                     ? "\n"
            : i % kIndicesPerLine == 0 ? ",\n"
                                       : ", ")
        << (i % kIndicesPerLine == 0 ? std::string(indent) + "  " : std::string()) << loop[i];
  }
  out << (loop.empty() ? std::string("]") : "\n" + std::string(indent) + "]");
}

std::vector<int> read_loop(const JsonChecker& check, const Json& v, const std::string& at,
                           long long n) {
  const Json& loop = check.array(v, at);
  if (loop.size() < 3) check.fail(at, "fewer than 3 vertices");
  std::vector<int> out;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    out.push_back(check.integer(loop[i], JsonChecker::index(at, i), 0, n - 1));
  }
  return out;
}

Points2 read_side(const JsonChecker& check, const Json& root, const char* key, std::string* file,
                  std::string* image, int* width, int* height) {
  const Json& side = check.object(check.member(root, "", key), key);
  const std::string path(key);
  Points2 V = check.points(check.member(side, path, "vertices"), path + ".vertices");
  if (const Json* f = check.optional_member(side, "file")) *file = check.string(*f, path + ".file");
  if (const Json* i = check.optional_member(side, "image")) {
    *image = check.string(*i, path + ".image");
  }
  if (const Json* size = check.optional_member(side, "image_size")) {
    const std::string at = path + ".image_size";
    check.array(*size, at, 2);
    *width = check.integer((*size)[0], at + "[0]", 1, INT_MAX);
    *height = check.integer((*size)[1], at + "[1]", 1, INT_MAX);
  }
  return V;
}

}  // namespace

void write_compatible_mesh_json(std::ostream& out, const CompatibleMesh& mesh,
                                const MeshProvenance& provenance) {
  check_writable(mesh);
  const MeshProvenance& p = provenance;
  out << "{\n  \"type\": \"compatible_mesh\",\n  \"version\": " << (mesh.holes.empty() ? 1 : 2)
      << ",\n  \"num_input_vertices\": " << mesh.num_input_vertices << ",\n";
  write_side(out, "source", mesh.source, p.source_file, p.source_image, p.source_image_width,
             p.source_image_height);
  write_side(out, "target", mesh.target, p.target_file, p.target_image, p.target_image_width,
             p.target_image_height);
  out << "  \"triangles\": [";
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f) {
    out << (f ? ",\n    [" : "\n    [") << mesh.triangles(f, 0) << ", " << mesh.triangles(f, 1)
        << ", " << mesh.triangles(f, 2) << "]";
  }
  out << (mesh.triangles.rows() ? "\n  ],\n" : "],\n");
  write_triangle_layers(out, mesh.layers);
  out << "  \"boundary\": ";
  write_loop(out, mesh.boundary, "  ");
  if (!mesh.holes.empty()) {
    out << ",\n  \"holes\": [";
    for (std::size_t k = 0; k < mesh.holes.size(); ++k) {
      out << (k ? ",\n    " : "\n    ");
      write_loop(out, mesh.holes[k], "    ");
    }
    out << "\n  ]";
  }
  out << "\n}\n";
}

CompatibleMesh read_compatible_mesh_json(std::istream& in, const std::string& name,
                                         MeshProvenance* provenance) {
  const JsonChecker check(name);
  const Json root = check.parse(in, kMaxCompatibleMeshJsonBytes);
  check.object(root, "");
  const std::string type = check.string(check.member(root, "", "type"), "type");
  if (type != "compatible_mesh") {
    check.fail("type", "expected \"compatible_mesh\", got \"" + type + "\"");
  }
  const int version = check.version(root, true, 2);

  MeshProvenance p;
  CompatibleMesh mesh;
  mesh.source = read_side(check, root, "source", &p.source_file, &p.source_image,
                          &p.source_image_width, &p.source_image_height);
  mesh.target = read_side(check, root, "target", &p.target_file, &p.target_image,
                          &p.target_image_width, &p.target_image_height);
  const long long n = mesh.source.rows();
  if (mesh.target.rows() != n) {
    check.fail("target.vertices", std::to_string(mesh.target.rows()) +
                                      " vertices, but source.vertices has " + std::to_string(n));
  }
  mesh.num_input_vertices =
      check.integer(check.member(root, "", "num_input_vertices"), "num_input_vertices", 3, INT_MAX);
  if (mesh.num_input_vertices > n) {
    check.fail("num_input_vertices", std::to_string(mesh.num_input_vertices) +
                                         " exceeds the number of vertices (" + std::to_string(n) +
                                         ")");
  }

  const Json& triangles = check.array(check.member(root, "", "triangles"), "triangles");
  mesh.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const std::string at = JsonChecker::index("triangles", f);
    const Json& abc = check.array(triangles[f], at, 3);
    for (int k = 0; k < 3; ++k) {
      mesh.triangles(static_cast<Eigen::Index>(f), k) =
          check.integer(abc[static_cast<std::size_t>(k)], JsonChecker::index(at, k), 0, n - 1);
    }
  }
  mesh.layers = read_triangle_layers(check, root, static_cast<long>(mesh.triangles.rows()));
  mesh.boundary = read_loop(check, check.member(root, "", "boundary"), "boundary", n);
  if (const Json* holes = check.optional_member(root, "holes")) {
    if (version < 2) check.fail("holes", "holes need \"version\": 2");
    check.array(*holes, "holes");
    for (std::size_t k = 0; k < holes->size(); ++k) {
      mesh.holes.push_back(read_loop(check, (*holes)[k], JsonChecker::index("holes", k), n));
    }
  }
  if (provenance) *provenance = p;
  return mesh;
}

}  // namespace morphkit
