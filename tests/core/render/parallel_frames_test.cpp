// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/parallel_frames.h"

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.h"

using morphkit::parallel_frames;

TEST_CASE("parallel_frames: every frame once, on the named workers, progress to 1", "[render]") {
  for (int threads : {1, 2, 3, 8}) {
    for (int count : {0, 1, 5, 37}) {
      std::vector<std::atomic<int>> calls(count);
      std::atomic<int> bad_worker{0}, inside_progress{0}, overlapping{0};
      std::vector<double> reported;
      parallel_frames(
          count, threads,
          [&](int i, int worker) {
            ++calls[i];
            if (worker < 0 || worker >= std::min(threads, count)) ++bad_worker;
          },
          [&](double f) {
            if (inside_progress++ > 0) ++overlapping;
            reported.push_back(f);
            --inside_progress;
          });
      INFO(threads << " threads, " << count << " frames");
      for (int i = 0; i < count; ++i) CHECK(calls[i] == 1);
      CHECK(bad_worker == 0);
      CHECK(overlapping == 0);
      REQUIRE(reported.size() == static_cast<size_t>(count));
      for (int k = 0; k < count; ++k) CHECK(reported[k] == static_cast<double>(k + 1) / count);
    }
  }
}

TEST_CASE("parallel_frames: a worker owns its scratch memory", "[render]") {
  // Each worker writes only its own slot; frames seen by the workers add up to all of them.
  std::vector<std::vector<int>> by_worker(4);
  parallel_frames(200, 4, [&](int i, int worker) { by_worker[worker].push_back(i); });
  std::set<int> all;
  for (const auto& frames : by_worker) {
    CHECK(std::is_sorted(frames.begin(), frames.end()));  // handed out in increasing order
    all.insert(frames.begin(), frames.end());
  }
  CHECK(all.size() == 200);
}

TEST_CASE("parallel_frames: the exception of the lowest failing frame is rethrown", "[render]") {
  for (int threads : {1, 2, 4}) {
    for (int repeat = 0; repeat < 20; ++repeat) {
      std::mutex lock;
      std::set<int> failed;
      std::atomic<int> ran_twice{0};
      std::vector<std::atomic<int>> calls(60);
      std::string caught;
      try {
        parallel_frames(60, threads, [&](int i, int) {
          if (calls[i]++ > 0) ++ran_twice;
          if (i % 7 == 3 && i > 10) {
            const std::lock_guard<std::mutex> guard(lock);
            failed.insert(i);
            throw std::runtime_error(std::to_string(i));
          }
        });
      } catch (const std::runtime_error& e) {
        caught = e.what();
      }
      INFO(threads << " threads");
      REQUIRE_FALSE(failed.empty());
      CHECK(caught == std::to_string(*failed.begin()));
      CHECK(ran_twice == 0);
      if (threads == 1) CHECK(failed == std::set<int>{17});  // nothing runs after a failure
    }
  }
}

TEST_CASE("parallel_frames: bad arguments throw InvalidInput", "[render]") {
  const auto nothing = [](int, int) {};
  CHECK_THROWS_AS(parallel_frames(5, 0, nothing), morphkit::InvalidInput);
  CHECK_THROWS_AS(parallel_frames(-1, 2, nothing), morphkit::InvalidInput);
}
