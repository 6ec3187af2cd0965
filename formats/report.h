// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

namespace morphkit {

/// A machine-readable metrics report (JSON object), keys kept in insertion order so output is
/// deterministic. A new report holds "version": 1 as its first key. Dotted keys create nested
/// objects: set("source.min_angle", 12.5). Setting a key again replaces its value in place. The
/// keys are each tool's to document (docs/formats.md).
/// @throws InvalidInput from set() for an empty key part ("a..b") or a key below a non-object
/// value.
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
  /// Any other integer type (Eigen::Index, std::size_t, ...), stored exactly.
  template <class T, std::enable_if_t<std::is_integral_v<T> && !std::is_same_v<T, bool>, int> = 0>
  void set(const std::string& key, T value) {
    if constexpr (std::is_signed_v<T>) {
      set_signed(key, static_cast<std::int64_t>(value));
    } else {
      set_unsigned(key, static_cast<std::uint64_t>(value));
    }
  }

  /// The JSON text, 2-space indented, ending in a newline. Doubles are rounded to 10 significant
  /// digits when set (so 0.1 + 0.2 prints 0.3); NaN and infinities print as null.
  std::string to_json() const;

private:
  void set_signed(const std::string& key, std::int64_t value);
  void set_unsigned(const std::string& key, std::uint64_t value);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morphkit
