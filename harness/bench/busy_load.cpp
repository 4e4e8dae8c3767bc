#include "harness/bench/busy_load.hpp"

#include <cmath>
#include <cstddef>

namespace kinsim::harness {

BusyLoad::BusyLoad(int threads) {
  for (int t = 0; t < threads; ++t) workers_.emplace_back([this, t] { work(unsigned(t) + 1u); });
}

BusyLoad::~BusyLoad() {
  stop_.store(true, std::memory_order_relaxed);
  for (std::thread& w : workers_) w.join();
}

void BusyLoad::work(unsigned seed) {
  /// 128 KB that stays in L2, and 8 MB walked in cache lines, which goes to the shared cache
  /// and memory: what a compiler or a second benchmark does to the caches it shares with us.
  std::vector<std::uint32_t> hot(32 * 1024), cold(2 * 1024 * 1024);
  for (std::size_t i = 0; i < hot.size(); ++i) hot[i] = std::uint32_t(i * 2654435761u + seed);
  for (std::size_t i = 0; i < cold.size(); ++i) cold[i] = std::uint32_t(i ^ seed);
  std::uint32_t x = seed * 0x9e3779b9u;
  double f = 1.0 + seed;
  std::size_t line = 0;
  while (!stop_.load(std::memory_order_relaxed)) {
    /// Dependent random updates of the hot set (integer ALU and loads)...
    for (int k = 0; k < 4096; ++k) {
      x ^= x << 13, x ^= x >> 17, x ^= x << 5;
      std::uint32_t& h = hot[x & (hot.size() - 1)];
      h = h * 1664525u + x;
    }
    /// ...a float chain (the FP units)...
    for (int k = 0; k < 1024; ++k) f = std::sqrt(f * 1.000001 + 0.5);
    /// ...and 256 cache lines of the cold buffer.
    for (int k = 0; k < 256; ++k) {
      cold[line] += x;
      line = (line + 16) & (cold.size() - 1);
    }
    x += std::uint32_t(f);
    passes_.fetch_add(1, std::memory_order_relaxed);
  }
  /// Keep the work observable so it is not optimized away.
  volatile std::uint32_t sink = x + hot[0] + cold[0];
  (void)sink;
}

}  // namespace kinsim::harness
