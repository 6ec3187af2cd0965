// SPDX-License-Identifier: GPL-3.0-or-later
// cli-check: the reader side of the CLI tests (tests/cli/run_tool.cmake). Exit 0 when the file
// is what the test expects, 1 with one line on stderr otherwise.
//   cli-check mesh FILE [--input-vertices N] [--source P.json] [--target Q.json] [--min-steiner K]
//                       [--holes H] [--parts C]  (exactly H holes in all, C parts; default any)
//   cli-check keyframes FILE [--shapes K] [--input-vertices N] [--shape P.json]...
//                                            (a keyframe mesh of any version, valid in all K
//                                            shapes; the i-th --shape equal to shape i's rows)
//   cli-check report FILE KEY[=VALUE]...     (dotted keys; VALUE compared as JSON text; !KEY:
//                                            the key must be absent)
//   cli-check obj FILE --mesh MESH.json [--side source|target] [--flip-y] [--uv-frame WxH]
//                                            [--uv-side source|target] [--mtllib NAME]
//   cli-check frames FILE --mesh MESH.json [--count N] [--max-inverted K] [--rotations]
//                                            (MESH of any version; keyframes exact)
//   cli-check png FILE [--min-width W] [--min-height H]   (size read from the IHDR chunk)
//                      [--pixel X,Y=C,...]... [--pixel-not X,Y=C,...]...   (pixel (X, Y) from the
//                                            top left has / has not exactly these channel values)
//   cli-check same FILE OTHER                (byte-identical files)
//   cli-check gp-model FILE [--binary] [--same-as OTHER]   (a posture model, either format;
//                                            --same-as: the same numbers as OTHER's model)
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/interpolation/frame_quality.h"
#include "core/triangulation/check_compatible_mesh.h"
#include "core/triangulation/check_keyframe_mesh.h"
#include "core/triangulation/mesh_components.h"
#include "formats/binary_gp_model.h"
#include "formats/json_compatible_mesh.h"
#include "formats/json_gp_model.h"
#include "formats/json_morph_frames.h"
#include "formats/png_decoder.h"
#include "formats/read_gp_model_file.h"
#include "formats/read_polygon.h"

namespace {

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void expect(bool ok, const std::string& what) {
  if (!ok) throw Failure(what);
}

void check_rows(const morphkit::Points2& mesh, const std::string& polygon_file) {
  const morphkit::Points2 P = morphkit::read_polygon(polygon_file).polygon;
  expect(mesh.rows() >= P.rows(), "mesh has fewer vertices than " + polygon_file);
  expect(mesh.topRows(P.rows()) == P, "mesh rows 0..N-1 differ from " + polygon_file);
}

void check_report(const std::string& file, const std::vector<std::string>& keys) {
  std::ifstream in(file);
  expect(bool(in), file + ": cannot open");
  const nlohmann::json report = nlohmann::json::parse(in);
  const auto pointer = [](const std::string& dotted) {
    std::string path = "/" + dotted;
    for (char& c : path) c = c == '.' ? '/' : c;
    return nlohmann::json::json_pointer(path);
  };
  for (const std::string& key_value : keys) {
    if (key_value.rfind('!', 0) == 0) {
      expect(!report.contains(pointer(key_value.substr(1))),
             file + ": unexpected key " + key_value.substr(1));
      continue;
    }
    const auto eq = key_value.find('=');
    const std::string key = key_value.substr(0, eq);
    const nlohmann::json::json_pointer path = pointer(key);
    expect(report.contains(path), file + ": no key " + key);
    if (eq == std::string::npos) continue;
    const nlohmann::json want = nlohmann::json::parse(key_value.substr(eq + 1));
    const nlohmann::json& got = report.at(path);
    expect(got == want, file + ": " + key + " is " + got.dump() + ", expected " + want.dump());
  }
}

morphkit::CompatibleMesh read_valid_mesh(const std::string& file) {
  std::ifstream in(file);
  expect(bool(in), file + ": cannot open");
  morphkit::CompatibleMesh mesh = morphkit::read_compatible_mesh_json(in, file);
  const morphkit::MeshValidity validity = morphkit::check_compatible_mesh(mesh);
  expect(validity.ok, file + ": invalid mesh: " + validity.problem);
  return mesh;
}

void check_mesh(const std::string& file, int input_vertices, const std::string& source,
                const std::string& target, int min_steiner, int holes, int parts) {
  const morphkit::CompatibleMesh mesh = read_valid_mesh(file);
  const int num_parts = static_cast<int>(morphkit::mesh_components(mesh).size());
  const int num_holes = static_cast<int>(mesh.holes.size()) + 1 - num_parts;
  if (holes >= 0) {
    expect(num_holes == holes,
           std::to_string(num_holes) + " holes, expected " + std::to_string(holes));
  }
  if (parts >= 0) {
    expect(num_parts == parts,
           std::to_string(num_parts) + " parts, expected " + std::to_string(parts));
  }
  if (input_vertices >= 0) {
    expect(mesh.num_input_vertices == input_vertices,
           "num_input_vertices is " + std::to_string(mesh.num_input_vertices) + ", expected " +
               std::to_string(input_vertices));
  }
  if (!source.empty()) check_rows(mesh.source, source);
  if (!target.empty()) check_rows(mesh.target, target);
  const int steiner = static_cast<int>(mesh.source.rows()) - mesh.num_input_vertices;
  expect(steiner >= min_steiner, "only " + std::to_string(steiner) + " Steiner points");
}

void check_keyframes(const std::string& file, int shapes, int input_vertices,
                     const std::vector<std::string>& polygons) {
  std::ifstream in(file, std::ios::binary);
  expect(static_cast<bool>(in), file + ": cannot open");
  const morphkit::KeyframeMesh mesh = morphkit::read_keyframe_mesh_json(in, file);
  const morphkit::MeshValidity validity = morphkit::check_keyframe_mesh(mesh);
  expect(validity.ok, file + ": invalid keyframe mesh: " + validity.problem);
  const int k = static_cast<int>(mesh.shapes.size());
  expect(shapes < 0 || k == shapes,
         std::to_string(k) + " shapes, expected " + std::to_string(shapes));
  expect(input_vertices < 0 || mesh.num_input_vertices == input_vertices,
         "num_input_vertices is " + std::to_string(mesh.num_input_vertices) + ", expected " +
             std::to_string(input_vertices));
  expect(static_cast<int>(polygons.size()) <= k, "more --shape files than shapes");
  for (std::size_t i = 0; i < polygons.size(); ++i) check_rows(mesh.shapes[i], polygons[i]);
}

// The OBJ must hold exactly the mesh's `side` vertices (z = 0, y negated with `flip_y`) and its
// triangles (corners 0, 2, 1 when flipped); with `uv_frame` "WxH" one `vt` per vertex, the source
// vertex's texture coordinates in that pixel frame ((x + 0.5) / W, 1 - (y + 0.5) / H), and faces
// `a/a b/b c/c` (`uv_side` "target": of the target vertex); with `mtllib` that line, a file of that
// name beside the OBJ, and in it a map_Kd naming an image that exists.
void check_obj(const std::string& file, const std::string& mesh_file, const std::string& side,
               bool flip_y, const std::string& uv_frame, const std::string& uv_side,
               const std::string& mtllib) {
  const morphkit::CompatibleMesh mesh = read_valid_mesh(mesh_file);
  const morphkit::Points2& V = side == "target" ? mesh.target : mesh.source;
  const morphkit::Points2& T = uv_side == "target" ? mesh.target : mesh.source;
  int width = 0, height = 0;
  if (!uv_frame.empty()) {
    char x = 0;
    expect(std::sscanf(uv_frame.c_str(), "%d%c%d", &width, &x, &height) == 3 && width > 0 &&
               height > 0,
           "--uv-frame: expected WxH");
  }
  std::ifstream in(file);
  expect(bool(in), file + ": cannot open");
  Eigen::Index v = 0, vt = 0, f = 0;
  std::string library;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      double x = 0, y = 0, z = 1;
      expect(bool(s >> x >> y >> z) && z == 0.0, file + ": bad vertex line: " + line);
      expect(v < V.rows() && x == V(v, 0) && y == (flip_y ? -V(v, 1) : V(v, 1)),
             file + ": vertex differs: " + line);
      ++v;
    } else if (tag == "vt") {
      double u = 0, w = 0;
      expect(width > 0 && bool(s >> u >> w), file + ": unexpected vt line: " + line);
      expect(vt < V.rows() && u >= 0 && u <= 1 && w >= 0 && w <= 1 &&
                 std::abs(u - (T(vt, 0) + 0.5) / width) < 1e-12 &&
                 std::abs(w - (1 - (T(vt, 1) + 0.5) / height)) < 1e-12,
             file + ": texture coordinate differs: " + line);
      ++vt;
    } else if (tag == "f") {
      const int order[2][3] = {{0, 1, 2}, {0, 2, 1}};
      for (int k : order[flip_y]) {
        std::string corner;
        expect(bool(s >> corner), file + ": bad face line: " + line);
        const std::string index = std::to_string(mesh.triangles(f, k) + 1);
        expect(f < mesh.triangles.rows() && corner == (width > 0 ? index + "/" + index : index),
               file + ": face differs from the mesh: " + line);
      }
      ++f;
    } else if (tag == "mtllib") {
      s >> library;
    }
  }
  expect(v == V.rows(),
         file + ": " + std::to_string(v) + " vertices, the mesh has " + std::to_string(V.rows()));
  expect(width == 0 || vt == V.rows(), file + ": " + std::to_string(vt) + " texture coordinates");
  expect(f == mesh.triangles.rows(), file + ": " + std::to_string(f) + " faces, the mesh has " +
                                         std::to_string(mesh.triangles.rows()));
  expect(library == mtllib, file + ": mtllib '" + library + "', expected '" + mtllib + "'");
  if (mtllib.empty()) return;
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  std::ifstream mtl(folder / mtllib);
  expect(bool(mtl), file + ": cannot open its material library " + mtllib);
  std::string image;
  for (std::string line; std::getline(mtl, line);) {
    if (line.rfind("map_Kd ", 0) == 0) image = line.substr(7);
  }
  expect(!image.empty() && std::filesystem::exists(folder / image),
         mtllib + ": map_Kd '" + image + "' does not name an existing image");
}

// A PNG file of at least min_width x min_height pixels, read from its IHDR chunk.
void check_png(const std::string& file, int min_width, int min_height) {
  std::ifstream in(file, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  expect(in.gcount() == 24 && h[0] == 0x89 && h[1] == 'P' && h[2] == 'N' && h[3] == 'G' &&
             h[12] == 'I' && h[13] == 'H' && h[14] == 'D' && h[15] == 'R',
         file + ": not a PNG file");
  const auto be32 = [&](int at) {
    return static_cast<long>(h[at]) << 24 | h[at + 1] << 16 | h[at + 2] << 8 | h[at + 3];
  };
  const long width = be32(16), height = be32(20);
  expect(width >= min_width && height >= min_height,
         file + ": " + std::to_string(width) + " x " + std::to_string(height) +
             " pixels, expected at least " + std::to_string(min_width) + " x " +
             std::to_string(min_height));
}

// Each of `pixels` ("X,Y=C0,C1,...": the channels of pixel (X, Y), top left (0, 0)) holds in the
// PNG `file` when `equal`, or does not hold when not.
void check_pixels(const std::string& file, const std::vector<std::string>& pixels, bool equal) {
  if (pixels.empty()) return;
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const morphkit::DecodedImage image =
      morphkit::decode_png(bytes, file, morphkit::ImageMode::kNative);
  for (const std::string& p : pixels) {
    std::istringstream s(p);
    int x = -1, y = -1;
    char comma = 0, eq = 0;
    expect(bool(s >> x >> comma >> y >> eq) && comma == ',' && eq == '=', "bad --pixel " + p);
    std::vector<int> want;
    for (int c; s >> c;) {
      want.push_back(c);
      s >> comma;
    }
    expect(x >= 0 && y >= 0 && x < image.width && y < image.height &&
               static_cast<int>(want.size()) == image.channels,
           file + ": --pixel " + p + " does not fit a " + std::to_string(image.width) + " x " +
               std::to_string(image.height) + " image of " + std::to_string(image.channels) +
               " channels");
    std::vector<int> got;
    for (int c = 0; c < image.channels; ++c)
      got.push_back(
          image.pixels[image.channels * (static_cast<std::size_t>(y) * image.width + x) + c]);
    std::string text;
    for (const int c : got) text += (text.empty() ? "" : ",") + std::to_string(c);
    expect((got == want) == equal, file + ": pixel " + std::to_string(x) + "," + std::to_string(y) +
                                       " is " + text + (equal ? ", expected " : ", must not be ") +
                                       p.substr(p.find('=') + 1));
  }
}

// Morph frames of `mesh_file`: same triangles and end meshes, end frames exact, at most
// `max_inverted` inverted triangles in any frame (-1: not checked).
void check_frames(const std::string& file, const std::string& mesh_file, int count,
                  int max_inverted, bool rotations) {
  std::ifstream mesh_in(mesh_file);
  expect(bool(mesh_in), mesh_file + ": cannot open");
  morphkit::KeyframeMesh mesh = morphkit::read_keyframe_mesh_json(mesh_in, mesh_file);
  if (mesh.shapes.size() == 2) {
    mesh = morphkit::KeyframeMesh::from_pair(read_valid_mesh(mesh_file));  // posed sources too
  } else {
    const morphkit::MeshValidity validity = morphkit::check_keyframe_mesh(mesh);
    expect(validity.ok, mesh_file + ": invalid mesh: " + validity.problem);
  }
  std::ifstream in(file);
  expect(bool(in), file + ": cannot open");
  const morphkit::MorphFrames m = morphkit::read_morph_frames_json(in, file);
  expect(m.triangles == mesh.triangles, file + ": triangles differ from " + mesh_file);
  const std::size_t k = mesh.shapes.size();
  // Keyframe j shows shape j mod K (the loop's last is shape 0), in increasing time.
  expect(k == 2 || !m.keyframes.empty(), file + ": no keyframes for " + std::to_string(k));
  for (std::size_t j = 0; j < m.keyframes.size(); ++j) {
    expect(m.keyframes[j].vertices == mesh.shapes[j % k],
           file + ": keyframe " + std::to_string(j) + " is not shape " + std::to_string(j % k));
    expect(j == 0 || m.keyframes[j].t > m.keyframes[j - 1].t, file + ": keyframe times");
  }
  const morphkit::Points2& target =
      m.keyframes.empty() ? mesh.shapes[1] : m.keyframes.back().vertices;
  expect(m.source == mesh.shapes[0] && m.target == target,
         file + ": source or target differs from " + mesh_file);
  expect(
      count < 0 || static_cast<int>(m.frames.size()) == count,
      file + ": " + std::to_string(m.frames.size()) + " frames, expected " + std::to_string(count));
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const morphkit::MorphFrame& f = m.frames[i];
    const std::string at = file + ": frame " + std::to_string(i) + ": ";
    if (f.t == 0.0) expect(f.vertices == m.source, at + "t = 0 but not the source");
    if (f.t == 1.0) expect(f.vertices == m.target, at + "t = 1 but not the target");
    for (const morphkit::MorphFrame& key : m.keyframes) {
      if (f.t == key.t)
        expect(f.vertices == key.vertices, at + "at a keyframe time, not its shape");
    }
    expect(!rotations || f.rotations.size() == mesh.triangles.rows(), at + "no rotations");
    const int inverted = morphkit::frame_quality(m.source, f.vertices, mesh.triangles).inverted;
    expect(max_inverted < 0 || inverted <= max_inverted,
           at + std::to_string(inverted) + " inverted triangles");
  }
}

std::string file_bytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  expect(static_cast<bool>(in), file + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void check_same(const std::string& file, const std::string& other) {
  expect(file_bytes(file) == file_bytes(other), file + " and " + other + " differ");
}

// Compared through their JSON text, which holds every number exactly.
void check_gp_model(const std::string& file, bool binary, const std::string& same_as) {
  const std::string bytes = file_bytes(file);
  expect(!binary || bytes.compare(0, 8, morphkit::kGpModelBinaryMagic) == 0,
         file + ": not a binary model (no magic)");
  std::ostringstream a, b;
  morphkit::write_gp_model_json(a, morphkit::read_gp_model_file(file));
  if (same_as.empty()) return;
  morphkit::write_gp_model_json(b, morphkit::read_gp_model_file(same_as));
  expect(a.str() == b.str(), file + " and " + same_as + " hold different models");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Checks the outputs of morphkit tools for the CLI tests", "cli-check");
  app.require_subcommand(1);
  std::string file, source, target;
  std::string mesh_file, side = "source";
  int input_vertices = -1, min_steiner = 0, holes = -1, parts = -1;
  std::vector<std::string> keys;
  CLI::App* mesh = app.add_subcommand("mesh", "A compatible-mesh JSON that must be valid");
  mesh->add_option("FILE", file)->required();
  mesh->add_option("--input-vertices", input_vertices);
  mesh->add_option("--source", source, "polygon JSON equal to the first source rows");
  mesh->add_option("--target", target, "polygon JSON equal to the first target rows");
  mesh->add_option("--min-steiner", min_steiner);
  mesh->add_option("--holes", holes, "the mesh must have exactly this many holes");
  mesh->add_option("--parts", parts, "the mesh must have exactly this many parts");
  int shape_count = -1;
  std::vector<std::string> shape_files;
  CLI::App* keyframes = app.add_subcommand("keyframes", "A keyframe mesh JSON, valid in all K");
  keyframes->add_option("FILE", file)->required();
  keyframes->add_option("--shapes", shape_count, "the mesh must have exactly K shapes");
  keyframes->add_option("--input-vertices", input_vertices);
  keyframes->add_option("--shape", shape_files, "polygon JSON equal to the first rows of shape i");
  CLI::App* report = app.add_subcommand("report", "A report JSON with the given keys");
  report->add_option("FILE", file)->required();
  report->add_option("KEYS", keys);
  CLI::App* obj = app.add_subcommand("obj", "A Wavefront OBJ triangle mesh");
  obj->add_option("FILE", file)->required();
  obj->add_option("--mesh", mesh_file, "the compatible-mesh JSON written with it")->required();
  obj->add_option("--side", side)->check(CLI::IsMember({"source", "target"}));
  bool flip_y = false;
  std::string uv_frame, uv_side = "source", mtllib;
  obj->add_flag("--flip-y", flip_y, "y negated and corners reversed (y up from pixels)");
  obj->add_option("--uv-frame", uv_frame, "WxH: vt of the --uv-side vertices in that frame");
  obj->add_option("--uv-side", uv_side)->check(CLI::IsMember({"source", "target"}));
  obj->add_option("--mtllib", mtllib, "the material library the OBJ must name");
  int count = -1, max_inverted = -1;
  bool rotations = false;
  CLI::App* frames = app.add_subcommand("frames", "A morph-frames JSON made from a mesh");
  frames->add_option("FILE", file)->required();
  frames->add_option("--mesh", mesh_file, "the compatible-mesh JSON it was made from")->required();
  frames->add_option("--count", count, "number of frames");
  frames->add_option("--max-inverted", max_inverted, "inverted triangles allowed per frame");
  frames->add_flag("--rotations", rotations, "every frame must have per-triangle rotations");
  int min_width = 0, min_height = 0;
  CLI::App* png = app.add_subcommand("png", "A PNG picture of at least the given size");
  png->add_option("FILE", file)->required();
  png->add_option("--min-width", min_width);
  png->add_option("--min-height", min_height);
  std::vector<std::string> pixels, not_pixels;
  png->add_option("--pixel", pixels, "X,Y=C0,C1,...: pixel (X, Y) has these channel values");
  png->add_option("--pixel-not", not_pixels, "X,Y=C0,C1,...: pixel (X, Y) has other values");
  std::string other;
  CLI::App* same = app.add_subcommand("same", "Two byte-identical files");
  same->add_option("FILE", file)->required();
  same->add_option("OTHER", other)->required();
  bool binary = false;
  CLI::App* gp_model = app.add_subcommand("gp-model", "A posture model, JSON or binary");
  gp_model->add_option("FILE", file)->required();
  gp_model->add_flag("--binary", binary, "must be the binary format");
  gp_model->add_option("--same-as", other, "a model file holding the same model");
  CLI11_PARSE(app, argc, argv);
  try {
    if (mesh->parsed()) check_mesh(file, input_vertices, source, target, min_steiner, holes, parts);
    if (keyframes->parsed()) check_keyframes(file, shape_count, input_vertices, shape_files);
    if (report->parsed()) check_report(file, keys);
    if (obj->parsed()) check_obj(file, mesh_file, side, flip_y, uv_frame, uv_side, mtllib);
    if (frames->parsed()) check_frames(file, mesh_file, count, max_inverted, rotations);
    if (png->parsed()) {
      check_png(file, min_width, min_height);
      check_pixels(file, pixels, true);
      check_pixels(file, not_pixels, false);
    }
    if (same->parsed()) check_same(file, other);
    if (gp_model->parsed()) check_gp_model(file, binary, other);
  } catch (const std::exception& e) {
    std::cerr << "cli-check: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
