#include "progress.hpp"

#include <cstdio>

#include <fmt/format.h>
#include <unistd.h>


namespace traj::cli {

Progress::Progress(std::size_t total)
    : total_(total), enabled_(::isatty(2) == 1), start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::tick(std::size_t n) {
  done_ += n;
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  draw(false);
}

void Progress::finish() {
  if (!enabled_ || !drawn_) return;
  draw(true);
  std::fputc('\n', stderr);
  drawn_ = false;
  enabled_ = false;
}

void Progress::draw(bool final) {
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = secs > 0.0 ? static_cast<double>(done_) / secs : 0.0;
  std::string line = total_ > 0 ? fmt::format("\r{}/{} ({:.0f}%)", done_, total_, 100.0 * done_ / total_)
                                : fmt::format("\r{}", done_);
  line += fmt::format("  {:.0f}/s", rate);
  // The time left only once a few percent is done: the first blocks' rate (start-up, the
  // threads' first work) said "249235 s left" of a run that took a minute.
  const bool settled = done_ * 100 >= total_ * kEtaAfterPercent && done_ > 0;
  if (total_ > 0 && rate > 0.0 && !final && settled) line += fmt::format("  {:.0f} s left", (total_ - done_) / rate);
  line += "   ";
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace traj::cli
