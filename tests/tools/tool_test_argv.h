// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// argc/argv for tests that call run_tool() or CLI::App::parse() with a list of strings.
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

}  // namespace morphkit::test
