// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_compatible_mesh.h"

#include <climits>
#include <iterator>

#include "core/errors.h"
#include "core/geometry/vertex_components.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/mesh_components.h"
#include "core/triangulation/mesh_loops.h"
#include "formats/format_error.h"
#include "formats/format_number.h"
#include "formats/json_checker.h"
#include "formats/json_index_loop.h"
#include "formats/json_triangle_layers.h"

namespace morphkit {
namespace {

using Json = JsonChecker::Json;

std::string quoted(const std::string& s) {
  return Json(s).dump(-1, ' ', false, Json::error_handler_t::replace);
}

// Index and layer checks shared by both writers; `n` is the vertex count of every shape.
void check_writable(Eigen::Index n, const Triangles& triangles, const std::vector<int>& boundary,
                    const std::vector<std::vector<int>>& holes, int num_input_vertices,
                    const char* writer) {
  const auto fail = [writer](const std::string& problem) {
    throw InvalidInput(std::string(writer) + ": " + problem);
  };
  if (num_input_vertices < 0 || num_input_vertices > n) fail("num_input_vertices out of range");
  const auto in_range = [n](int i) { return i >= 0 && i < n; };
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (!in_range(triangles(f, k))) fail("triangle vertex index out of range");
    }
  }
  for (int b : boundary) {
    if (!in_range(b)) fail("boundary vertex index out of range");
  }
  for (const std::vector<int>& hole : holes) {
    for (int b : hole) {
      if (!in_range(b)) fail("hole vertex index out of range");
    }
  }
}

void check_writable(const CompatibleMesh& mesh) {
  const auto fail = [](const std::string& problem) {
    throw InvalidInput("write_compatible_mesh_json: " + problem);
  };
  const Eigen::Index n = mesh.source.rows();
  if (mesh.target.rows() != n) fail("source and target vertex counts differ");
  if (!mesh.source.array().isFinite().all() || !mesh.target.array().isFinite().all())
    fail("non-finite vertex coordinate");
  check_writable(n, mesh.triangles, mesh.boundary, mesh.holes, mesh.num_input_vertices,
                 "write_compatible_mesh_json");
  try {
    check_triangle_layers(mesh.layers, static_cast<long>(mesh.triangles.rows()));
  } catch (const InvalidInput& e) {
    fail(e.what());
  }
}

// One shape's object: `key` (or none, for an element of "shapes") at `indent`, its members two
// spaces deeper.
void write_side(std::ostream& out, const char* key, const std::string& indent, const Points2& V,
                const ShapeProvenance& p) {
  const std::string in2 = indent + "  ";
  out << indent;
  if (key) out << "\"" << key << "\": ";
  out << "{\n" << in2 << "\"vertices\": [";
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    out << (i ? ",\n" : "\n") << in2 << "  [" << format_number(V(i, 0)) << ", "
        << format_number(V(i, 1)) << "]";
  }
  out << (V.rows() ? "\n" + in2 + "]" : std::string("]"));
  if (!p.file.empty()) out << ",\n" << in2 << "\"file\": " << quoted(p.file);
  if (!p.image.empty()) out << ",\n" << in2 << "\"image\": " << quoted(p.image);
  if (p.image_width > 0 && p.image_height > 0) {
    out << ",\n" << in2 << "\"image_size\": [" << p.image_width << ", " << p.image_height << "]";
  }
  out << "\n" << indent << "}";
}

void write_triangles(std::ostream& out, const Triangles& F) {
  out << "  \"triangles\": [";
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    out << (f ? ",\n    [" : "\n    [") << F(f, 0) << ", " << F(f, 1) << ", " << F(f, 2) << "]";
  }
  out << (F.rows() ? "\n  ],\n" : "],\n");
}

// One part's loops: its outer loop and its holes.
struct PartLoops {
  std::vector<int> boundary;
  std::vector<std::vector<int>> holes;
};

// "boundary" and any "holes" at `indent`, without the enclosing braces.
void write_part_loops(std::ostream& out, const PartLoops& part, const std::string& indent) {
  out << indent << "\"boundary\": ";
  write_index_loop(out, part.boundary, indent);
  if (!part.holes.empty()) {
    out << ",\n" << indent << "\"holes\": [";
    const std::string inner = indent + "  ";
    for (std::size_t k = 0; k < part.holes.size(); ++k) {
      out << (k ? ",\n" : "\n") << inner;
      write_index_loop(out, part.holes[k], inner);
    }
    out << "\n" << indent << "]";
  }
}

// Part 0's loops, then a "components" array of the further parts when there are any.
void write_loops(std::ostream& out, const std::vector<PartLoops>& parts) {
  write_part_loops(out, parts[0], "  ");
  if (parts.size() > 1) {
    out << ",\n  \"components\": [";
    for (std::size_t k = 1; k < parts.size(); ++k) {
      out << (k > 1 ? ",\n    {\n" : "\n    {\n");
      write_part_loops(out, parts[k], "      ");
      out << "\n    }";
    }
    out << "\n  ]";
  }
  out << "\n}\n";
}

void write_loops(std::ostream& out, const std::vector<int>& boundary,
                 const std::vector<std::vector<int>>& holes) {
  write_loops(out, {PartLoops{boundary, holes}});
}

// The loops of `mesh` part by part (mesh_components()) when it is a valid mesh of several parts
// (check_compatible_mesh() keeps each part's loops consecutive, its outer loop first); else one
// entry with the loops as they are.
std::vector<PartLoops> part_loops(const CompatibleMesh& mesh) {
  int count = 1;
  vertex_components(mesh.triangles, static_cast<int>(mesh.source.rows()), &count);
  if (count == 1 || !check_compatible_mesh(mesh).ok) return {PartLoops{mesh.boundary, mesh.holes}};
  const std::vector<std::vector<int>> loops = mesh_loops(mesh);
  std::vector<PartLoops> out;
  for (const MeshComponent& c : mesh_components(mesh)) {
    out.push_back({loops[static_cast<std::size_t>(c.outer)], {}});
    for (const int h : c.holes) out.back().holes.push_back(loops[static_cast<std::size_t>(h)]);
  }
  return out;
}

Points2 read_side(const JsonChecker& check, const Json& value, const std::string& path,
                  ShapeProvenance* p) {
  const Json& side = check.object(value, path);
  Points2 V = check.points(check.member(side, path, "vertices"), path + ".vertices");
  if (const Json* f = check.optional_member(side, "file"))
    p->file = check.string(*f, path + ".file");
  if (const Json* i = check.optional_member(side, "image")) {
    p->image = check.string(*i, path + ".image");
  }
  if (const Json* size = check.optional_member(side, "image_size")) {
    const std::string at = path + ".image_size";
    check.array(*size, at, 2);
    p->image_width = check.integer((*size)[0], at + "[0]", 1, INT_MAX);
    p->image_height = check.integer((*size)[1], at + "[1]", 1, INT_MAX);
  }
  return V;
}

// Every version: the shapes (source and target for versions 1 and 2), the triangles and loops.
KeyframeMesh read_any(const JsonChecker& check, const Json& root, int version,
                      std::vector<ShapeProvenance>* provenance) {
  KeyframeMesh mesh;
  std::vector<ShapeProvenance> p;
  if (version != 3) {
    for (const char* key : {"source", "target"}) {
      p.emplace_back();
      mesh.shapes.push_back(read_side(check, check.member(root, "", key), key, &p.back()));
    }
  } else {
    if (check.optional_member(root, "source") || check.optional_member(root, "target")) {
      check.fail("shapes", "a version 3 file has \"shapes\" instead of \"source\" and \"target\"");
    }
    const Json& shapes = check.array(check.member(root, "", "shapes"), "shapes");
    if (shapes.size() < 3) check.fail("shapes", "fewer than 3 shapes (two are version 1 or 2)");
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      p.emplace_back();
      mesh.shapes.push_back(
          read_side(check, shapes[k], JsonChecker::index("shapes", k), &p.back()));
    }
  }
  const long long n = mesh.shapes[0].rows();
  for (std::size_t k = 1; k < mesh.shapes.size(); ++k) {
    if (mesh.shapes[k].rows() != n) {
      const std::string at = version != 3 ? std::string("target.vertices")
                                          : JsonChecker::index("shapes", k) + ".vertices";
      check.fail(at, std::to_string(mesh.shapes[k].rows()) + " vertices, but " +
                         (version != 3 ? std::string("source.vertices") : "shapes[0].vertices") +
                         " has " + std::to_string(n));
    }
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
  mesh.boundary = read_index_loop(check, check.member(root, "", "boundary"), "boundary", n);
  const auto read_holes = [&](const Json& object, const std::string& path) {
    if (const Json* holes = check.optional_member(object, "holes")) {
      const std::string at = JsonChecker::field(path, "holes");
      if (version < 2) check.fail(at, "holes need \"version\": 2");
      check.array(*holes, at);
      for (std::size_t k = 0; k < holes->size(); ++k) {
        mesh.holes.push_back(read_index_loop(check, (*holes)[k], JsonChecker::index(at, k), n));
      }
    }
  };
  read_holes(root, "");
  const Json* components = check.optional_member(root, "components");
  if (version == 4 && !components) check.fail("", "missing field \"components\" (version 4)");
  if (components) {
    if (version != 4) check.fail("components", "components need \"version\": 4");
    check.array(*components, "components");
    if (components->empty()) check.fail("components", "no part (one part is version 1 or 2)");
    for (std::size_t k = 0; k < components->size(); ++k) {
      const std::string at = JsonChecker::index("components", k);
      const Json& part = check.object((*components)[k], at);
      mesh.holes.push_back(read_index_loop(check, check.member(part, at, "boundary"),
                                           JsonChecker::field(at, "boundary"), n));
      read_holes(part, at);
    }
  }
  if (provenance) *provenance = std::move(p);
  return mesh;
}

Json parse_mesh(const JsonChecker& check, std::istream& in, int* version) {
  Json root = check.parse(in, kMaxCompatibleMeshJsonBytes);
  check.object(root, "");
  const std::string type = check.string(check.member(root, "", "type"), "type");
  if (type != "compatible_mesh") {
    check.fail("type", "expected \"compatible_mesh\", got \"" + type + "\"");
  }
  *version = check.version(root, true, 4);
  return root;
}

}  // namespace

void write_compatible_mesh_json(std::ostream& out, const CompatibleMesh& mesh,
                                const MeshProvenance& provenance) {
  check_writable(mesh);
  const MeshProvenance& p = provenance;
  const std::vector<PartLoops> parts = part_loops(mesh);
  out << "{\n  \"type\": \"compatible_mesh\",\n  \"version\": "
      << (parts.size() > 1     ? 4
          : mesh.holes.empty() ? 1
                               : 2)
      << ",\n  \"num_input_vertices\": " << mesh.num_input_vertices << ",\n";
  write_side(out, "source", "  ", mesh.source,
             {p.source_file, p.source_image, p.source_image_width, p.source_image_height});
  out << ",\n";
  write_side(out, "target", "  ", mesh.target,
             {p.target_file, p.target_image, p.target_image_width, p.target_image_height});
  out << ",\n";
  write_triangles(out, mesh.triangles);
  write_triangle_layers(out, mesh.layers);
  write_loops(out, parts);
}

void write_keyframe_mesh_json(std::ostream& out, const KeyframeMesh& mesh,
                              const std::vector<ShapeProvenance>& provenance) {
  const std::size_t count = mesh.shapes.size();
  if (count < 2) throw InvalidInput("write_keyframe_mesh_json: fewer than 2 shapes");
  if (!provenance.empty() && provenance.size() != count) {
    throw InvalidInput("write_keyframe_mesh_json: provenance for " +
                       std::to_string(provenance.size()) + " shapes, the mesh has " +
                       std::to_string(count));
  }
  const auto shape_provenance = [&](std::size_t k) {
    return provenance.empty() ? ShapeProvenance{} : provenance[k];
  };
  if (count == 2) {
    const ShapeProvenance s = shape_provenance(0), t = shape_provenance(1);
    write_compatible_mesh_json(out, mesh.pair(0, 1),
                               {s.file, t.file, s.image, t.image, s.image_width, s.image_height,
                                t.image_width, t.image_height});
    return;
  }
  const Eigen::Index n = mesh.shapes[0].rows();
  for (const Points2& V : mesh.shapes) {
    if (V.rows() != n) throw InvalidInput("write_keyframe_mesh_json: shape vertex counts differ");
    if (!V.array().isFinite().all()) {
      throw InvalidInput("write_keyframe_mesh_json: non-finite vertex coordinate");
    }
  }
  check_writable(n, mesh.triangles, mesh.boundary, mesh.holes, mesh.num_input_vertices,
                 "write_keyframe_mesh_json");
  out << "{\n  \"type\": \"compatible_mesh\",\n  \"version\": 3,\n  \"num_input_vertices\": "
      << mesh.num_input_vertices << ",\n  \"shapes\": [\n";
  for (std::size_t k = 0; k < count; ++k) {
    write_side(out, nullptr, "    ", mesh.shapes[k], shape_provenance(k));
    out << (k + 1 < count ? ",\n" : "\n  ],\n");
  }
  write_triangles(out, mesh.triangles);
  write_loops(out, mesh.boundary, mesh.holes);
}

CompatibleMesh read_compatible_mesh_json(std::istream& in, const std::string& name,
                                         MeshProvenance* provenance, const std::string& tool) {
  const JsonChecker check(name);
  int version = 0;
  const Json root = parse_mesh(check, in, &version);
  std::vector<ShapeProvenance> p;
  const KeyframeMesh keyframes = read_any(check, root, version, &p);
  if (keyframes.shapes.size() > 2) {
    throw FormatError(name, "the mesh has " + std::to_string(keyframes.shapes.size()) +
                                " shapes: keyframe sequences are not supported by " + tool +
                                " yet");
  }
  CompatibleMesh mesh = keyframes.pair(0, 1);
  mesh.layers = read_triangle_layers(check, root, static_cast<long>(mesh.triangles.rows()));
  if (provenance) {
    *provenance = {p[0].file,        p[1].file,         p[0].image,       p[1].image,
                   p[0].image_width, p[0].image_height, p[1].image_width, p[1].image_height};
  }
  return mesh;
}

KeyframeMesh read_keyframe_mesh_json(std::istream& in, const std::string& name,
                                     std::vector<ShapeProvenance>* provenance) {
  const JsonChecker check(name);
  int version = 0;
  const Json root = parse_mesh(check, in, &version);
  return read_any(check, root, version, provenance);
}

}  // namespace morphkit
