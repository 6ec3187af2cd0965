// SPDX-License-Identifier: GPL-3.0-or-later
#include "tools/common/log.h"

#include <catch2/catch.hpp>

#include <sstream>

#include "tools/common/progress_bar.h"

using morphkit::tools::Log;
using morphkit::tools::ProgressBar;

TEST_CASE("Log: silent by default, -v shows info, -vv shows detail") {
  for (int verbosity : {0, 1, 2}) {
    std::ostringstream err;
    const Log log("t", verbosity, err, false);
    log.info("step");
    log.detail("more");
    const std::string want[] = {"", "t: step\n", "t: step\nt: more\n"};
    CHECK(err.str() == want[verbosity]);
  }
}

TEST_CASE("ProgressBar: draws nothing when stderr is not a terminal") {
  std::ostringstream err;
  const Log log("t", 2, err, false);
  ProgressBar bar(log, "work");
  bar.callback()(0.5);
  bar.finish();
  CHECK(err.str().empty());
}

TEST_CASE("ProgressBar: draws nothing without -v, even on a terminal") {
  std::ostringstream err;
  const Log log("t", 0, err, true);
  ProgressBar bar(log, "work");
  bar.update(0.5);
  CHECK(err.str().empty());
}

TEST_CASE("ProgressBar: on a terminal with -v, redraws per percent and erases its line") {
  std::ostringstream err;
  const Log log("t", 1, err, true);
  {
    ProgressBar bar(log, "work");
    const auto progress = bar.callback();
    progress(0.5);
    progress(0.501);  // same percent: no redraw
    progress(2.0);    // clamped to 100 %
    CHECK(err.str() ==
          "\rt: work [###############               ] 50%"
          "\rt: work [##############################] 100%");
  }
  CHECK_THAT(err.str(), Catch::EndsWith("\r\033[K"));
}
