// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/run_tool.h"

#include <clocale>
#include <iostream>
#include <new>
#include <string>

#include "core/errors.h"
#include "formats/format_error.h"
#include "tools/common/exit_code.h"

#ifndef MORPHKIT_VERSION
#error "MORPHKIT_VERSION must be defined by the build"
#endif

namespace morphkit::tools {
namespace {

// Messages must stay on one line even when a library put a newline in what().
std::string one_line(std::string message) {
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  while (!message.empty() && message.back() == ' ') message.pop_back();
  return message;
}

int report_error(const char* name, ExitCode code, const std::string& message,
                 const std::string& hint = "") {
  std::string line = std::string(name) + ": error: " + one_line(message);
  if (!hint.empty() && line.find("(hint: ") == std::string::npos) line += " (hint: " + hint + ")";
  std::cerr << line << '\n' << std::flush;
  return code;
}

}  // namespace

std::string version_string(const char* name) {
  return std::string(name) + " (morphkit) " + MORPHKIT_VERSION;
}

int run_tool(const char* name, const char* description, int argc, char** argv,
             const std::function<void(CLI::App&)>& setup, const std::function<int()>& run) {
  std::setlocale(LC_ALL, "C");
  CLI::App app(description, name);
  try {
    app.set_version_flag("--version", version_string(name), "Print the version and exit");
    setup(app);
    app.parse(argc, argv);
    return run();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version: on stdout, code 0
    return report_error(name, kExitUsage, e.what(), std::string("see '") + name + " --help'");
  } catch (const FormatError& e) {
    return report_error(name, kExitBadInput, e.what());
  } catch (const InvalidInput& e) {
    return report_error(name, kExitBadInput, e.what());
  } catch (const OutputError& e) {
    return report_error(name, kExitOutput, e.what(),
                        "check that the folder exists and is writable, and the disk is not full");
  } catch (const SolverError& e) {
    return report_error(name, kExitFailed, e.what());
  } catch (const std::bad_alloc&) {
    return report_error(name, kExitFailed, "out of memory");
  } catch (const std::exception& e) {
    return report_error(name, kExitFailed, e.what());
  } catch (...) {
    return report_error(name, kExitFailed, "unknown error");
  }
}

}  // namespace morphkit::tools
