#pragma once
/// Progress on stderr (done/total, rate, ETA) for runs longer than a second, so quick runs and
/// scripts stay quiet. On a terminal one line redrawn in place; into a file or pipe (Slurm logs,
/// CI, `2> log`) a plain line every 10 s and a summary line at the end, never a `\r`.

#include <unistd.h>

#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "common/stopwatch.hpp"

namespace kinsim::harness {

class Progress {
 public:
  /// Seconds since the run began.
  using Clock = std::function<double()>;

  Progress(std::string what, long total, std::string unit)
      : Progress(std::move(what), total, std::move(unit), stderr, ::isatty(::fileno(stderr)) == 1,
                 wall_clock()) {}
  /// Lines into `stream`, redrawn when `terminal`, timed by `clock` (a log's cadence is tested
  /// without waiting for it).
  Progress(std::string what, long total, std::string unit, std::FILE* stream, bool terminal,
           Clock clock)
      : what_(std::move(what)),
        unit_(std::move(unit)),
        total_(total),
        stream_(stream),
        terminal_(terminal),
        clock_(std::move(clock)) {}
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void step(long done) {
    done_ = done;
    const double s = clock_();
    if (s < 1.0) return;
    shown_ = true;
    if (s - last_ < (terminal_ ? 0.2 : 10.0)) return;
    last_ = s;
    const double rate = done_ / s;
    const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
    std::fprintf(stream_,
                 terminal_ ? "\r%s %ld/%ld %s  %.1f %s/s  ETA %.1f s   "
                           : "%s %ld/%ld %s  %.1f %s/s  ETA %.1f s\n",
                 what_.c_str(), done_, total_, unit_.c_str(), rate, unit_.c_str(), eta);
    std::fflush(stream_);
  }
  /// The summary line (once; nothing when the run took under a second).
  void finish() {
    if (!shown_) return;
    const double s = clock_();
    std::fprintf(stream_,
                 terminal_ ? "\r%s %ld/%ld %s  %.1f %s/s  in %.1f s          \n"
                           : "%s %ld/%ld %s  %.1f %s/s  in %.1f s\n",
                 what_.c_str(), done_, total_, unit_.c_str(), done_ / s, unit_.c_str(), s);
    std::fflush(stream_);
    shown_ = false;
  }

 private:
  static Clock wall_clock() {
    auto watch = std::make_shared<Stopwatch>();
    return [watch] { return watch->seconds(); };
  }

  std::string what_, unit_;
  long total_ = 0, done_ = 0;
  std::FILE* stream_;
  bool terminal_;
  Clock clock_;
  double last_ = 0.0;  ///< seconds at the last line; the first comes after a second or 10 s
  bool shown_ = false;
};

}  // namespace kinsim::harness
