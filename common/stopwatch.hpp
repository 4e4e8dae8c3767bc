#pragma once
/// Wall-clock timing for benchmarks and progress lines, and CPU time for benchmarks on a
/// shared machine, where wall time also counts the time other processes take.

#include <chrono>
#include <ctime>

namespace kinsim {

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  void restart() { start_ = Clock::now(); }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double millis() const { return seconds() * 1e3; }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
};

/// CPU time of the whole process (every thread) since construction or restart().
class CpuStopwatch {
 public:
  CpuStopwatch() : start_(now()) {}
  void restart() { start_ = now(); }
  double millis() const { return (now() - start_) * 1e3; }

 private:
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }
  double start_;
};

}  // namespace kinsim
