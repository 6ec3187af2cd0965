// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// argc/argv for tests that call run_tool() or CLI::App::parse() with a list of strings.
#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "tools/common/run_tool.h"

namespace morphkit::test {

class ToolArgv {
public:
  explicit ToolArgv(std::vector<std::string> args) : args_(std::move(args)) {
    for (std::string& a : args_) pointers_.push_back(a.data());
    pointers_.push_back(nullptr);
  }
  int argc() const { return static_cast<int>(args_.size()); }
  char** argv() { return pointers_.data(); }

private:
  std::vector<std::string> args_;
  std::vector<char*> pointers_;
};

/// Parses `tool args...` into a fresh Args with the tool's add_args(CLI::App&, Args&).
/// @throws CLI::ParseError as CLI::App::parse() does.
template <class Args, class AddArgs>
Args parse_tool_args(const std::string& tool, std::vector<std::string> args, AddArgs add_args) {
  args.insert(args.begin(), tool);
  ToolArgv argv(args);
  CLI::App app;
  Args a;
  add_args(app, a);
  app.parse(argv.argc(), argv.argv());
  return a;
}

/// What run_tool() returned and printed.
struct ToolRun {
  int code = -1;
  std::string out, err;
};

/// Runs run_tool(tool, ...) on `tool args...` with std::cout and std::cerr captured.
inline ToolRun run_captured(const std::string& tool, std::vector<std::string> args,
                            const std::function<void(CLI::App&)>& setup,
                            const std::function<int()>& run) {
  args.insert(args.begin(), tool);
  ToolArgv argv(args);
  std::ostringstream out, err;
  std::streambuf* old_out = std::cout.rdbuf(out.rdbuf());
  std::streambuf* old_err = std::cerr.rdbuf(err.rdbuf());
  ToolRun r;
  r.code =
      morphkit::tools::run_tool(tool.c_str(), "A test tool", argv.argc(), argv.argv(), setup, run);
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

/// The code run() returns in run_tool_args(): the command line parsed and the tool would run.
constexpr int kParsed = 99;

/// Runs `tool args...` through run_tool() with the tool's own add_args(), as its main() does, but
/// with a run() that only returns kParsed: usage errors come back as exit code 2 and the one
/// stderr line the user sees.
template <class Args, class AddArgs>
ToolRun run_tool_args(const std::string& tool, std::vector<std::string> args, AddArgs add_args) {
  Args a;
  return run_captured(
      tool, std::move(args), [&](CLI::App& app) { add_args(app, a); }, [] { return kParsed; });
}

/// "" when `r` is the usage error of `tool` a user sees: exit code 2, nothing on stdout, and one
/// stderr line "<tool>: error: ..." that contains `says`; otherwise what differs (for CHECK).
inline std::string usage_error_problem(const ToolRun& r, const std::string& tool,
                                       const std::string& says) {
  const std::string seen = " (exit code " + std::to_string(r.code) + ", stderr '" + r.err + "')";
  if (r.code != 2) return "not exit code 2" + seen;
  if (!r.out.empty()) return "stdout is not empty: " + r.out;
  const std::size_t newline = r.err.find('\n');
  if (r.err.rfind(tool + ": error: ", 0) != 0 || newline + 1 != r.err.size()) {
    return "not one error line" + seen;
  }
  if (r.err.find(says) == std::string::npos) return "stderr does not say '" + says + "'" + seen;
  return "";
}

}  // namespace morphkit::test
