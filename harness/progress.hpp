#pragma once
/// A progress line on stderr (done/total, rate, ETA), shown only for runs longer than a second
/// so quick runs and scripts stay quiet.

#include <cstdio>
#include <string>

#include "common/stopwatch.hpp"

namespace kinsim::cli {

class Progress {
 public:
  Progress(std::string what, long total, std::string unit)
      : what_(std::move(what)), unit_(std::move(unit)), total_(total) {}
  ~Progress() { finish(); }

  void step(long done) {
    done_ = done;
    const double s = clock_.seconds();
    if (s < 1.0 || s - last_ < 0.2) return;
    last_ = s;
    shown_ = true;
    const double rate = done_ / s;
    const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
    std::fprintf(stderr, "\r%s %ld/%ld %s  %.1f %s/s  ETA %.1f s   ", what_.c_str(), done_, total_,
                 unit_.c_str(), rate, unit_.c_str(), eta);
    std::fflush(stderr);
  }
  void finish() {
    if (!shown_) return;
    const double s = clock_.seconds();
    std::fprintf(stderr, "\r%s %ld/%ld %s  %.1f %s/s  in %.1f s          \n", what_.c_str(), done_,
                 total_, unit_.c_str(), done_ / s, unit_.c_str(), s);
    shown_ = false;
  }

 private:
  std::string what_, unit_;
  long total_ = 0, done_ = 0;
  Stopwatch clock_;
  double last_ = 0.0;
  bool shown_ = false;
};

}  // namespace kinsim::cli
