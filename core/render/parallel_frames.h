// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Independent frames on a few threads: output does not depend on the thread count.
#include <functional>

namespace morphkit {

/// Calls work(i, worker) once for every i in 0 .. count - 1 on min(threads, count) threads;
/// `worker` (0 .. threads - 1) names the calling thread so that it can own scratch memory. Frames
/// are handed out in increasing order. `progress` (optional) is called with the fraction done
/// after each frame, never by two threads at once. If work throws, the remaining frames are
/// skipped and, once every thread has stopped, the exception of the lowest failing i is rethrown.
/// @throws InvalidInput if threads < 1 or count < 0.
void parallel_frames(int count, int threads, const std::function<void(int, int)>& work,
                     const std::function<void(double)>& progress = {});

}  // namespace morphkit
