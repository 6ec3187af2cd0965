// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/run_tool.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <clocale>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/errors.h"
#include "formats/format_error.h"
#include "tools/common/exit_code.h"
#include "tools/common/input_file.h"
#include "tools/common/output_file.h"
#include "tools/tool_test_argv.h"

namespace {

using Captured = morphkit::test::ToolRun;

// Runs run_tool("t", ...) with stdout and stderr captured.
Captured capture(
    std::vector<std::string> args, const std::function<int()>& run,
    const std::function<void(CLI::App&)>& setup = [](CLI::App&) {}) {
  return morphkit::test::run_captured("t", std::move(args), setup, run);
}

template <class E, class... A>
std::function<int()> throws(A... args) {
  return [=]() -> int { throw E(args...); };
}

}  // namespace

TEST_CASE("run_tool: returns the code of run() and prints nothing") {
  const Captured c = capture({}, [] { return 0; });
  CHECK(c.code == 0);
  CHECK(c.out.empty());
  CHECK(c.err.empty());
  CHECK(capture({}, [] { return 1; }).code == 1);
}

TEST_CASE("run_tool: sets the C locale") {
  capture({}, [] { return 0; });
  CHECK(std::string(std::setlocale(LC_ALL, nullptr)) == "C");
}

TEST_CASE("run_tool: maps each exception to its exit code and one stderr line") {
  using namespace morphkit;
  struct Case {
    std::function<int()> run;
    int code;
    std::string line;
  };
  const std::vector<Case> cases = {
      {throws<FormatError>("in.json", "bad"), tools::kExitBadInput, "t: error: in.json: bad\n"},
      {throws<InvalidInput>("p.json: zero area"), tools::kExitBadInput,
       "t: error: p.json: zero area\n"},
      {throws<OutputError>("o.json", "cannot write"), tools::kExitOutput,
       "t: error: o.json: cannot write (hint: check that the folder exists and is writable, and "
       "the disk is not full)\n"},
      {throws<SolverError>("singular"), tools::kExitFailed, "t: error: singular\n"},
      {throws<std::runtime_error>("boom"), tools::kExitFailed, "t: error: boom\n"},
      {[]() -> int { throw 42; }, tools::kExitFailed, "t: error: unknown error\n"},
  };
  for (const Case& test : cases) {
    const Captured c = capture({}, test.run);
    CHECK(c.code == test.code);
    CHECK(c.err == test.line);
    CHECK(c.out.empty());
  }
}

TEST_CASE("run_tool: a multi-line message is printed on one line") {
  const Captured c = capture({}, throws<std::runtime_error>("first\nsecond\n"));
  CHECK(c.err == "t: error: first second\n");
}

TEST_CASE("run_tool: a message with its own hint gets no second hint") {
  const Captured c = capture({}, throws<morphkit::OutputError>("o", "x (hint: use -)"));
  CHECK(c.err == "t: error: o: x (hint: use -)\n");
}

TEST_CASE("run_tool: usage errors exit 2 with a hint and do not run") {
  bool ran = false;
  const auto run = [&] {
    ran = true;
    return 0;
  };
  const Captured c = capture({"--no-such-flag"}, run);
  CHECK(c.code == morphkit::tools::kExitUsage);
  CHECK_THAT(c.err, Catch::StartsWith("t: error: ") && Catch::EndsWith("(hint: see 't --help')\n"));
  CHECK(std::count(c.err.begin(), c.err.end(), '\n') == 1);
  CHECK(c.out.empty());
  CHECK_FALSE(ran);
}

TEST_CASE("run_tool: --help and --version print on stdout and exit 0") {
  const Captured help = capture({"--help"}, [] { return 1; });
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Catch::Contains("A test tool") && Catch::Contains("--version"));
  CHECK(help.err.empty());
  const Captured version = capture({"--version"}, [] { return 1; });
  CHECK(version.code == 0);
  CHECK(version.out == "t (morphkit) 0.1.0\n");
  CHECK(version.err.empty());
}

TEST_CASE("input_file: a missing input is exit 3, not a usage error") {
  std::string path;
  const auto setup = [&](CLI::App& app) {
    app.add_option("IN", path)->check(morphkit::tools::input_file());
  };
  CHECK(capture(
            {"/no/such/file.json"}, [] { return 0; }, setup)
            .code == 3);
  CHECK(capture(
            {"/no/such/file.json"}, [] { return 0; }, setup)
            .err == "t: error: /no/such/file.json: no such file\n");
  CHECK(capture(
            {"-"}, [] { return 0; }, setup)
            .code == 0);
  CHECK(capture(
            {"/"}, [] { return 0; }, setup)
            .code == 3);
}

TEST_CASE("output_file: a folder is refused with exit 4, a device or a new file is fine") {
  std::string path;
  const auto setup = [&](CLI::App& app) {
    app.add_option("OUT", path)->check(morphkit::tools::output_file());
  };
  CHECK(capture(
            {"/dev/null"}, [] { return 0; }, setup)
            .code == 0);
  CHECK(capture(
            {"/"}, [] { return 0; }, setup)
            .code == 4);
  CHECK(capture(
            {"-"}, [] { return 0; }, setup)
            .code == 0);
  CHECK(capture(
            {"/no/such/folder/new.json"}, [] { return 0; }, setup)
            .code == 0);
}
