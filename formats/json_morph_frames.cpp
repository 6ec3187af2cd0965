// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_morph_frames.h"

#include <iterator>

#include "core/errors.h"
#include "formats/format_number.h"
#include "formats/json_checker.h"
#include "formats/json_triangle_layers.h"

namespace morphkit {
namespace {

using Json = JsonChecker::Json;

void check_writable(const MorphFrames& m) {
  const auto fail = [](const std::string& problem) {
    throw InvalidInput("write_morph_frames_json: " + problem);
  };
  const Eigen::Index nv = m.source.rows(), nf = m.triangles.rows();
  if (m.target.rows() != nv) fail("source and target vertex counts differ");
  if (!m.source.allFinite() || !m.target.allFinite()) fail("non-finite vertex coordinate");
  if (nf > 0 && (m.triangles.minCoeff() < 0 || m.triangles.maxCoeff() >= nv)) {
    fail("triangle vertex index out of range");
  }
  try {
    check_triangle_layers(m.layers, static_cast<long>(nf));
  } catch (const InvalidInput& e) {
    fail(e.what());
  }
  for (std::size_t i = 0; i < m.keyframes.size(); ++i) {
    const MorphFrame& k = m.keyframes[i];
    const std::string at = "keyframe " + std::to_string(i) + ": ";
    if (!(k.t >= 0 && k.t <= 1)) fail(at + "t outside [0, 1]");
    if (k.vertices.rows() != nv || !k.vertices.allFinite()) fail(at + "bad vertices");
  }
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const MorphFrame& f = m.frames[i];
    const std::string at = "frame " + std::to_string(i) + ": ";
    if (!(f.t >= 0 && f.t <= 1)) fail(at + "t outside [0, 1]");
    if (f.vertices.rows() != nv) fail(at + "vertex count differs from the source");
    if (!f.vertices.allFinite()) fail(at + "non-finite vertex coordinate");
    if (f.rotations.size() != 0 && (f.rotations.size() != nf || !f.rotations.allFinite())) {
      fail(at + "rotations need one finite value per triangle");
    }
  }
}

// One [x, y] per line, indented by `indent`; the closing bracket two spaces less.
void write_points(std::ostream& out, const Points2& V, const std::string& indent) {
  out << "[";
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    out << (i ? ",\n" : "\n") << indent << "[" << format_number(V(i, 0)) << ", "
        << format_number(V(i, 1)) << "]";
  }
  if (V.rows()) out << "\n" << indent.substr(2);
  out << "]";
}

void write_numbers(std::ostream& out, const Eigen::VectorXd& x) {
  out << "[";
  for (Eigen::Index i = 0; i < x.size(); ++i) out << (i ? ", " : "") << format_number(x[i]);
  out << "]";
}

Eigen::VectorXd read_numbers(const JsonChecker& check, const Json& v, const std::string& at,
                             Eigen::Index size) {
  check.array(v, at, static_cast<long>(size));
  Eigen::VectorXd x(size);
  for (Eigen::Index i = 0; i < size; ++i) {
    x[i] = check.number(v[static_cast<std::size_t>(i)], JsonChecker::index(at, i));
  }
  return x;
}

Points2 read_vertices(const JsonChecker& check, const Json& owner, const std::string& at,
                      Eigen::Index expected) {
  const std::string path = JsonChecker::field(at, "vertices");
  Points2 V = check.points(check.member(check.object(owner, at), at, "vertices"), path);
  if (expected >= 0 && V.rows() != expected) {
    check.fail(path, std::to_string(V.rows()) + " vertices, but source.vertices has " +
                         std::to_string(expected));
  }
  return V;
}

}  // namespace

void write_morph_frames_json(std::ostream& out, const MorphFrames& m) {
  check_writable(m);
  out << "{\n  \"type\": \"morph_frames\",\n  \"version\": 1,\n  \"triangles\": [";
  for (Eigen::Index f = 0; f < m.triangles.rows(); ++f) {
    out << (f ? ",\n    [" : "\n    [") << m.triangles(f, 0) << ", " << m.triangles(f, 1) << ", "
        << m.triangles(f, 2) << "]";
  }
  out << (m.triangles.rows() ? "\n  ],\n" : "],\n");
  write_triangle_layers(out, m.layers);
  out << "  \"source\": {\n    \"vertices\": ";
  write_points(out, m.source, "      ");
  out << "\n  },\n  \"target\": {\n    \"vertices\": ";
  write_points(out, m.target, "      ");
  out << "\n  },\n";
  if (!m.keyframes.empty()) {
    out << "  \"keyframes\": [";
    for (std::size_t i = 0; i < m.keyframes.size(); ++i) {
      out << (i ? ",\n" : "\n") << "    {\n      \"t\": " << format_number(m.keyframes[i].t)
          << ",\n      \"vertices\": ";
      write_points(out, m.keyframes[i].vertices, "        ");
      out << "\n    }";
    }
    out << "\n  ],\n";
  }
  out << "  \"frames\": [";
  for (std::size_t i = 0; i < m.frames.size(); ++i) {
    const MorphFrame& f = m.frames[i];
    out << (i ? ",\n" : "\n") << "    {\n      \"t\": " << format_number(f.t)
        << ",\n      \"vertices\": ";
    write_points(out, f.vertices, "        ");
    if (f.rotations.size()) {
      out << ",\n      \"rotations\": ";
      write_numbers(out, f.rotations);
    }
    out << "\n    }";
  }
  out << (m.frames.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

MorphFrames read_morph_frames_json(std::istream& in, const std::string& name) {
  const JsonChecker check(name);
  const Json root = check.parse(in, kMaxMorphFramesJsonBytes);
  check.object(root, "");
  const std::string type = check.string(check.member(root, "", "type"), "type");
  if (type != "morph_frames") {
    check.fail("type", "expected \"morph_frames\", got \"" + type + "\"");
  }
  check.version(root, true);
  MorphFrames m;
  m.source = read_vertices(check, check.member(root, "", "source"), "source", -1);
  const Eigen::Index nv = m.source.rows();
  m.target = read_vertices(check, check.member(root, "", "target"), "target", nv);
  const Json& triangles = check.array(check.member(root, "", "triangles"), "triangles");
  const Eigen::Index nf = static_cast<Eigen::Index>(triangles.size());
  m.triangles.resize(nf, 3);
  for (std::size_t f = 0; f < triangles.size(); ++f) {
    const std::string at = JsonChecker::index("triangles", f);
    const Json& abc = check.array(triangles[f], at, 3);
    for (int k = 0; k < 3; ++k) {
      m.triangles(static_cast<Eigen::Index>(f), k) =
          check.integer(abc[static_cast<std::size_t>(k)], JsonChecker::index(at, k), 0, nv - 1);
    }
  }
  m.layers = read_triangle_layers(check, root, static_cast<long>(nf));
  if (const Json* keyframes = check.optional_member(root, "keyframes")) {
    check.array(*keyframes, "keyframes");
    for (std::size_t i = 0; i < keyframes->size(); ++i) {
      const std::string at = JsonChecker::index("keyframes", i);
      const Json& keyframe = check.object((*keyframes)[i], at);
      MorphFrame k;
      const std::string t_at = JsonChecker::field(at, "t");
      k.t = check.number(check.member(keyframe, at, "t"), t_at);
      if (!(k.t >= 0 && k.t <= 1))
        check.fail(t_at, "t = " + format_number(k.t) + " outside [0, 1]");
      k.vertices = read_vertices(check, keyframe, at, nv);
      m.keyframes.push_back(std::move(k));
    }
  }
  const Json& frames = check.array(check.member(root, "", "frames"), "frames");
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string at = JsonChecker::index("frames", i);
    const Json& frame = check.object(frames[i], at);
    MorphFrame f;
    const std::string t_at = JsonChecker::field(at, "t");
    f.t = check.number(check.member(frame, at, "t"), t_at);
    if (!(f.t >= 0 && f.t <= 1)) check.fail(t_at, "t = " + format_number(f.t) + " outside [0, 1]");
    f.vertices = read_vertices(check, frame, at, nv);
    if (const Json* r = check.optional_member(frame, "rotations")) {
      f.rotations = read_numbers(check, *r, JsonChecker::field(at, "rotations"), nf);
    }
    m.frames.push_back(std::move(f));
  }
  return m;
}

}  // namespace morphkit
