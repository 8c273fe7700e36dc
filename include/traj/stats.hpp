#pragma once
// Descriptive statistics for Monte Carlo runs, fed one value at a time.
// Moments and extremes stream (Welford's update: count, mean, variance, min,
// max in constant memory); percentiles are exact, from the values kept
// (8 bytes each), which is why a run keeps at most kMaxExactSamples samples.
// The result depends only on the values and the order they are added in:
// the callers add them in sample order, so merged shards reproduce a single
// run bit for bit.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "traj/api.hpp"

namespace traj TRAJ_API {

// The most samples whose values one run (or merge) keeps for exact percentiles.
inline constexpr std::uint64_t kMaxExactSamples = 10'000'000;

inline constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

struct Spread {
  long count = 0;
  // NaN where undefined: everything for count 0, stddev also for count 1.
  double mean = kUndefined;
  double stddev = kUndefined;  // sample standard deviation (n - 1)
  double min = kUndefined, max = kUndefined;
  double p05 = kUndefined, p50 = kUndefined, p95 = kUndefined;  // linear between order statistics
};

// Welford's streaming mean and variance (Knuth, TAOCP vol. 2, 4.2.2), shifted by
// the first value, with min and max.
class Moments {
 public:
  void add(double x);
  long count() const { return n_; }
  double mean() const { return n_ > 0 ? shift_ + mean_ : kUndefined; }
  double variance() const;  // sample (n - 1); NaN for n < 2
  double min() const { return n_ > 0 ? min_ : kUndefined; }
  double max() const { return n_ > 0 ? max_ : kUndefined; }

 private:
  long n_ = 0;
  double shift_ = 0.0;  // the first value: the update runs on x - shift_
  double mean_ = 0.0, m2_ = 0.0, min_ = 0.0, max_ = 0.0;
};

// The spread of one quantity: streaming moments, and the values for the percentiles.
class SpreadAccumulator {
 public:
  void reserve(std::size_t n) { kept_.reserve(n); }
  void add(double x);
  long count() const { return moments_.count(); }
  Spread result();  // sorts the kept values (order-free: the percentiles do not depend on the order added)

 private:
  Moments moments_;
  std::vector<double> kept_;
};

// Percentile q in [0, 1] of ascending, non-empty `sorted`, interpolating linearly between ranks.
double percentile(const std::vector<double>& sorted, double q);

// The scale from the 1-sigma ellipse to the one holding 95 % of a bivariate
// normal: the Mahalanobis radius k with 1 - exp(-k^2 / 2) = 0.95, k = sqrt(-2 ln 0.05)
// (the chi-square quantile with 2 degrees of freedom; not the 1-D 1.96).
inline constexpr double kEllipse95 = 2.4477468306808161;

// Covariance ellipse of points (a_i, b_i): its centre (the mean point), the
// 1-sigma semi-axes and the angle of the major axis from +a toward +b. The
// centre is NaN for no point, the rest for fewer than 2.
struct Ellipse {
  double mean_a = kUndefined, mean_b = kUndefined;  // the centre
  double cov_aa = kUndefined, cov_bb = kUndefined, cov_ab = kUndefined;
  double major = kUndefined, minor = kUndefined;  // 1-sigma semi-axes, same unit as the points
  double angle = kUndefined;                      // rad, in (-pi/2, pi/2]
};

// Streaming co-moments of (a, b) (Welford's update in two dimensions), constant memory.
class DispersionAccumulator {
 public:
  void add(double a, double b);
  long count() const { return n_; }
  Ellipse ellipse() const;

 private:
  long n_ = 0;
  double ka_ = 0.0, kb_ = 0.0;  // the first point: the update runs on the offsets from it
  double ma_ = 0.0, mb_ = 0.0, saa_ = 0.0, sbb_ = 0.0, sab_ = 0.0;
};

}  // namespace traj
