// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <memory>
#include <string>

namespace morphkit {

/// A machine-readable metrics report (JSON object), keys kept in insertion order so output is
/// deterministic. Dotted keys create nested objects: set("source.min_angle", 12.5).
class Report {
public:
  Report();
  ~Report();
  Report(Report&&) noexcept;
  Report& operator=(Report&&) noexcept;

  void set(const std::string& key, double value);
  void set(const std::string& key, int value);
  void set(const std::string& key, bool value);
  void set(const std::string& key, const std::string& value);
  void set(const std::string& key, const char* value) { set(key, std::string(value)); }

  /// The JSON text, 2-space indented, ending in a newline. Doubles with up to 10 significant digits.
  std::string to_json() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morphkit
