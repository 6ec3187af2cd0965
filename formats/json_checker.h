// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Internal to formats/json_*.cpp: parsing and checked access to nlohmann::json values, every
/// failure a FormatError naming the file and the JSON path ("source.vertices[3][1]").
/// Not for use outside formats/ (nlohmann is a private dependency of morphkit::formats).
#include <cstddef>
#include <istream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/geometry/polygon.h"

namespace morphkit {

class JsonChecker {
public:
  using Json = nlohmann::json;

  /// @param name  file name used in every error message ("<stdin>" for standard input).
  explicit JsonChecker(std::string name) : name_(std::move(name)) {}

  /// Parses text. @throws FormatError "not valid JSON: ..." with line and column.
  Json parse(const std::string& text) const;
  /// Reads the whole stream and parses it, refusing more than `limit_bytes` before holding them
  /// all (the JSON tree of a file takes several times its size, so the limit bounds memory too).
  /// @throws FormatError "file over the size limit of N MiB", or as parse(text).
  Json parse(std::istream& in, std::size_t limit_bytes) const;

  /// @throws FormatError "<path>: <problem>" (or just the problem when path is empty).
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const;

  /// Checks that v is an object; `path` empty for the top-level value.
  const Json& object(const Json& v, const std::string& path) const;
  /// The member `key` of object v (at `path`); throws if missing.
  const Json& member(const Json& v, const std::string& path, const char* key) const;
  /// The member `key` of object v, or nullptr if absent.
  const Json* optional_member(const Json& v, const char* key) const;
  /// Checks that v is an array, of exactly `size` elements when size >= 0.
  const Json& array(const Json& v, const std::string& path, long size = -1) const;
  double number(const Json& v, const std::string& path) const;
  /// An integer (no fraction, no exponent) in [lo, hi].
  int integer(const Json& v, const std::string& path, long long lo, long long hi) const;
  std::string string(const Json& v, const std::string& path) const;

  /// Requires an optional "version" member (when `required` is false) to be an integer in
  /// 1..`supported`. @return the version read, 1 when absent.
  int version(const Json& root, bool required, int supported = 1) const;
  /// An array of [x, y] number pairs as a #P by 2 matrix.
  Points2 points(const Json& v, const std::string& path) const;

  /// "path[i]" and "path.key" (key alone when path is empty).
  static std::string index(const std::string& path, std::size_t i);
  static std::string field(const std::string& path, const char* key);

private:
  std::string name_;
};

}  // namespace morphkit
