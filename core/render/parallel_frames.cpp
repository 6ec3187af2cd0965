// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/render/parallel_frames.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/errors.h"

namespace morphkit {

void parallel_frames(int count, int threads, const std::function<void(int, int)>& work,
                     const std::function<void(double)>& progress) {
  if (threads < 1 || count < 0) throw InvalidInput("parallel_frames: threads must be >= 1");
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::mutex lock;
  int done = 0, first_failure = count;
  std::exception_ptr error;
  const auto loop = [&](int worker) {
    for (int i = next++; i < count && !failed; i = next++) {
      try {
        work(i, worker);
      } catch (...) {
        const std::lock_guard<std::mutex> guard(lock);
        failed = true;
        if (i < first_failure) first_failure = i, error = std::current_exception();
        return;
      }
      const std::lock_guard<std::mutex> guard(lock);
      ++done;
      if (progress) progress(static_cast<double>(done) / count);
    }
  };
  const int n = std::min(threads, count);
  std::vector<std::thread> pool;
  for (int w = 1; w < n; ++w) pool.emplace_back(loop, w);
  loop(0);
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace morphkit
