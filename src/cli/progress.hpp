#pragma once
// Progress on stderr for long batches, sweeps and Monte Carlo runs: done/total,
// rate and time left (once 3 % is done), redrawn at most five times a second, and only when
// stderr is a terminal (nothing at all in pipes, files and tests).
#include <chrono>
#include <cstddef>

namespace traj::cli {

class Progress {
 public:
  // The time left is shown once this share of the work is done.
  static constexpr std::size_t kEtaAfterPercent = 3;
  // total = 0 when unknown (a stream on stdin).
  explicit Progress(std::size_t total);
  ~Progress();
  void tick(std::size_t n = 1);
  void finish();

 private:
  void draw(bool final);
  std::size_t total_, done_ = 0;
  bool enabled_, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace traj::cli
