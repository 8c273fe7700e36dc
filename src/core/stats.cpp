#include "traj/stats.hpp"

#include <algorithm>
#include <cmath>

namespace traj {

// The update runs on x - K with K the first value (a shifted Welford): the
// mean of the shifted values is of the size of the spread, not of the values,
// so a 1e6 m offset on a 3 m spread costs no digits of the variance.
void Moments::add(double x) {
  ++n_;
  if (n_ == 1) {
    shift_ = min_ = max_ = x;
    mean_ = m2_ = 0.0;
    return;
  }
  const double y = x - shift_;
  const double d = y - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (y - mean_);  // the centred sum of squares: no cancellation as in sum(x^2) - n mean^2
  min_ = std::min(min_, x);
  max_ = std::max(max_, x);
}

double Moments::variance() const { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : kUndefined; }

void SpreadAccumulator::add(double x) {
  moments_.add(x);
  kept_.push_back(x);
}

Spread SpreadAccumulator::result() {
  Spread s;
  s.count = moments_.count();
  if (s.count == 0) return s;
  s.mean = moments_.mean();
  s.stddev = std::sqrt(moments_.variance());
  s.min = moments_.min();
  s.max = moments_.max();
  // The order statistics percentile() reads, by selection (std::nth_element,
  // O(n) each, in ascending order so each searches above the last) rather
  // than a full sort: the same values.
  const std::size_t n = kept_.size();
  std::size_t start = 0;
  const auto at = [&](double q) {
    const double pos = q * static_cast<double>(n - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const double f = pos - static_cast<double>(lo);
    std::nth_element(kept_.begin() + static_cast<std::ptrdiff_t>(start), kept_.begin() + static_cast<std::ptrdiff_t>(lo),
                     kept_.end());
    start = lo;
    const double a = kept_[lo];
    if (f == 0.0 || lo + 1 >= n) return a;
    const double b = *std::min_element(kept_.begin() + static_cast<std::ptrdiff_t>(lo + 1), kept_.end());
    return a + f * (b - a);
  };
  s.p05 = at(0.05);
  s.p50 = at(0.50);
  s.p95 = at(0.95);
  return s;
}

double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kUndefined;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double f = pos - static_cast<double>(lo);
  return f == 0.0 ? sorted[lo] : sorted[lo] + f * (sorted[hi] - sorted[lo]);
}

void DispersionAccumulator::add(double a, double b) {
  ++n_;
  if (n_ == 1) {  // shifted by the first point, as Moments
    ka_ = a;
    kb_ = b;
    return;
  }
  const double n = static_cast<double>(n_);
  const double ya = a - ka_, yb = b - kb_;
  const double da = ya - ma_, db = yb - mb_;
  ma_ += da / n;
  mb_ += db / n;
  saa_ += da * (ya - ma_);
  sbb_ += db * (yb - mb_);
  sab_ += da * (yb - mb_);
}

Ellipse DispersionAccumulator::ellipse() const {
  Ellipse e;
  if (n_ == 0) return e;
  e.mean_a = ka_ + ma_;
  e.mean_b = kb_ + mb_;
  if (n_ < 2) return e;
  const double d = static_cast<double>(n_ - 1);
  e.cov_aa = saa_ / d;
  e.cov_bb = sbb_ / d;
  e.cov_ab = sab_ / d;
  // Eigenvalues of the symmetric 2x2 covariance.
  const double mid = 0.5 * (e.cov_aa + e.cov_bb);
  const double rad = std::hypot(0.5 * (e.cov_aa - e.cov_bb), e.cov_ab);
  e.major = std::sqrt(std::max(0.0, mid + rad));
  e.minor = std::sqrt(std::max(0.0, mid - rad));
  e.angle = 0.5 * std::atan2(2.0 * e.cov_ab, e.cov_aa - e.cov_bb);
  return e;
}

}  // namespace traj
