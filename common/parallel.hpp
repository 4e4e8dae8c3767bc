#pragma once
/// The one place where kinsim spreads work over threads. Every parallel loop goes through
/// here, so thread counts are honoured uniformly and results never depend on them: each index
/// is processed by exactly one task, and tasks never share mutable state.

#include <algorithm>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace kinsim {

/// 0 means "all hardware threads".
inline int resolve_threads(int threads) {
  if (threads > 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

/// The task arena of `threads` threads, made on first use and kept: making one per loop costs
/// tens of microseconds, and a rendered frame runs several loops. Never destroyed, so loops
/// that run while the program exits still find theirs.
inline tbb::task_arena& arena_of(int threads) {
  static std::mutex mutex;
  static auto* arenas = new std::map<int, std::unique_ptr<tbb::task_arena>>();
  const std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<tbb::task_arena>& arena = (*arenas)[threads];
  if (!arena) arena = std::make_unique<tbb::task_arena>(threads);
  return *arena;
}

/// Calls body(begin, end) over disjoint chunks of [0, count) on `threads` threads.
template <typename Body>
void parallel_for_chunks(std::size_t count, int threads, std::size_t grain, Body&& body) {
  if (count == 0) return;
  const int n = resolve_threads(threads);
  if (n == 1 || count <= grain) {
    body(std::size_t{0}, count);
    return;
  }
  arena_of(n).execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, std::max<std::size_t>(1, grain)),
                      [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
  });
}

/// Calls body(i) for every i in [0, count).
template <typename Body>
void parallel_for(std::size_t count, int threads, Body&& body, std::size_t grain = 1) {
  parallel_for_chunks(count, threads, grain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) body(i);
  });
}

}  // namespace kinsim
