// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <iosfwd>
#include <string>

namespace morphkit::tools {

/// Diagnostics on stderr, silent by default (data goes to stdout, never through Log).
/// Verbosity 0: nothing; 1 (`-v`): info(); 2 (`-vv`): detail() as well. Lines read "<tool>:
/// <message>".
class Log {
public:
  /// @param tool       prefix of every line.
  /// @param verbosity  number of `-v` flags.
  /// @param err        where lines go (std::cerr in tools, a string stream in tests).
  /// @param is_tty     whether `err` is a terminal; the default asks isatty(2).
  Log(std::string tool, int verbosity);
  Log(std::string tool, int verbosity, std::ostream& err, bool is_tty);

  void info(const std::string& message) const;    ///< shown with -v
  void detail(const std::string& message) const;  ///< shown with -vv
  /// Always shown, as "<tool>: warning: <message>": a result that holds but needs attention.
  void warn(const std::string& message) const;

  int verbosity() const { return verbosity_; }
  const std::string& tool() const { return tool_; }
  std::ostream& stream() const { return *err_; }
  /// Progress bars are drawn only on a terminal and with -v, so logs and CI output stay clean.
  bool progress_enabled() const { return is_tty_ && verbosity_ >= 1; }

private:
  std::string tool_;
  int verbosity_ = 0;
  std::ostream* err_ = nullptr;
  bool is_tty_ = false;
};

}  // namespace morphkit::tools
