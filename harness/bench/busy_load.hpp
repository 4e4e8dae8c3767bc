#pragma once
/// The load generator of `kinsim bench core --load N`: N threads that keep N cores busy with a
/// CPU-bound loop of the kind a concurrent build or benchmark runs (integer and float
/// arithmetic over a working set larger than L1 and smaller than L2, plus a pass over a larger
/// buffer that goes to the shared cache and memory), so the timed sections meet the contention a
/// shared machine gives: fewer free cores than threads asked for, and a shared last-level cache.
/// The threads start when the object is made and stop when it is destroyed; they share nothing
/// with the timed code but the machine.

#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace kinsim::harness {

class BusyLoad {
 public:
  /// Starts `threads` busy threads (0: none).
  explicit BusyLoad(int threads);
  ~BusyLoad();
  BusyLoad(const BusyLoad&) = delete;
  BusyLoad& operator=(const BusyLoad&) = delete;

  int threads() const { return int(workers_.size()); }
  /// Loop passes done so far by all threads (that they ran at all).
  std::uint64_t passes() const { return passes_.load(std::memory_order_relaxed); }

 private:
  void work(unsigned seed);

  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> passes_{0};
  std::vector<std::thread> workers_;
};

}  // namespace kinsim::harness
