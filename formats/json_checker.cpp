// SPDX-License-Identifier: GPL-3.0-or-later
#include "formats/json_checker.h"

#include <cfenv>
#include <cstdint>

#include "formats/format_error.h"

namespace morphkit {
namespace {

// nlohmann messages start with "[json.exception.parse_error.101] "; the id means nothing to users.
std::string without_exception_id(const std::string& what) {
  const std::size_t end = what.find("] ");
  return what.rfind("[json.exception.", 0) == 0 && end != std::string::npos ? what.substr(end + 2)
                                                                            : what;
}

std::string got(const nlohmann::json& v) { return std::string(", got ") + v.type_name(); }

}  // namespace

JsonChecker::Json JsonChecker::parse(std::istream& in, std::size_t limit_bytes) const {
  std::string text;
  // A file's size, reserved at once: growing the string by doubling costs twice the page faults
  // (a tenth of a second for a 20 MB posture model). A pipe cannot seek: it grows.
  std::streambuf* buffer_in = in.rdbuf();
  const std::streampos here = buffer_in->pubseekoff(0, std::ios::cur, std::ios::in);
  const std::streampos end = buffer_in->pubseekoff(0, std::ios::end, std::ios::in);
  if (here != std::streampos(-1) && end != std::streampos(-1)) {
    if (buffer_in->pubseekpos(here, std::ios::in) != here) fail("", "read error: cannot seek");
    const std::streamoff size = end - here;
    if (size > 0 && static_cast<std::size_t>(size) <= limit_bytes) {
      text.reserve(static_cast<std::size_t>(size));
    }
  }
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit_bytes) {
      fail("", "file over the size limit of " + std::to_string(limit_bytes >> 20) + " MiB");
    }
  }
  return parse(text);
}

JsonChecker::Json JsonChecker::parse(const std::string& text) const {
  // Numbers like 1e400 overflow in strtod, which nlohmann reports (as FormatError below) but which
  // also raises FE_OVERFLOW: keep floating-point traps, if the caller enabled any, off meanwhile.
  struct NonStopFloatingPoint {
    std::fenv_t saved;
    NonStopFloatingPoint() { std::feholdexcept(&saved); }
    ~NonStopFloatingPoint() { std::fesetenv(&saved); }
  } non_stop;
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    fail("", "not valid JSON: " + without_exception_id(e.what()));
  }
}

void JsonChecker::fail(const std::string& path, const std::string& problem) const {
  throw FormatError(name_, path.empty() ? problem : path + ": " + problem);
}

const JsonChecker::Json& JsonChecker::object(const Json& v, const std::string& path) const {
  if (!v.is_object()) fail(path, "expected an object" + got(v));
  return v;
}

const JsonChecker::Json& JsonChecker::member(const Json& v, const std::string& path,
                                             const char* key) const {
  const Json* m = optional_member(object(v, path), key);
  if (!m) fail(path, std::string("missing field \"") + key + "\"");
  return *m;
}

const JsonChecker::Json* JsonChecker::optional_member(const Json& v, const char* key) const {
  if (!v.is_object()) return nullptr;
  const auto it = v.find(key);
  return it == v.end() ? nullptr : &*it;
}

const JsonChecker::Json& JsonChecker::array(const Json& v, const std::string& path,
                                            long size) const {
  if (!v.is_array()) fail(path, "expected an array" + got(v));
  if (size >= 0 && v.size() != static_cast<std::size_t>(size)) {
    fail(path, "expected " + std::to_string(size) + " elements, got " + std::to_string(v.size()));
  }
  return v;
}

double JsonChecker::number(const Json& v, const std::string& path) const {
  if (!v.is_number()) fail(path, "expected a number" + got(v));
  return v.get<double>();
}

int JsonChecker::integer(const Json& v, const std::string& path, long long lo, long long hi) const {
  if (!v.is_number_integer()) fail(path, "expected an integer" + got(v));
  const bool fits = !v.is_number_unsigned() || v.get<std::uint64_t>() <= INT64_MAX;
  const std::int64_t value = v.get<std::int64_t>();
  if (!fits || value < lo || value > hi) {
    fail(path, "integer " + v.dump() + " out of range [" + std::to_string(lo) + ", " +
                   std::to_string(hi) + "]");
  }
  return static_cast<int>(value);
}

std::string JsonChecker::string(const Json& v, const std::string& path) const {
  if (!v.is_string()) fail(path, "expected a string" + got(v));
  return v.get<std::string>();
}

int JsonChecker::version(const Json& root, bool required, int supported) const {
  const Json* v = required ? &member(root, "", "version") : optional_member(root, "version");
  if (!v) return 1;
  if (!v->is_number_integer() || v->get<std::int64_t>() < 1 || v->get<std::int64_t>() > supported) {
    fail("version", "unsupported version " + v->dump() + " (this build reads version " +
                        (supported == 1 ? std::string("1") : "1 to " + std::to_string(supported)) +
                        ")");
  }
  return static_cast<int>(v->get<std::int64_t>());
}

Points2 JsonChecker::points(const Json& v, const std::string& path) const {
  array(v, path);
  Points2 P(static_cast<Eigen::Index>(v.size()), 2);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string at = index(path, i);
    const Json& xy = array(v[i], at, 2);
    P(static_cast<Eigen::Index>(i), 0) = number(xy[0], index(at, 0));
    P(static_cast<Eigen::Index>(i), 1) = number(xy[1], index(at, 1));
  }
  return P;
}

std::string JsonChecker::index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

std::string JsonChecker::field(const std::string& path, const char* key) {
  return path.empty() ? std::string(key) : path + "." + key;
}

}  // namespace morphkit
