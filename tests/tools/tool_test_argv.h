// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// argc/argv for tests that call run_tool() or CLI::App::parse() with a list of strings.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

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

}  // namespace morphkit::test
