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

// A confidence interval; NaN ends where undefined.
struct Interval {
  double lo = kUndefined, hi = kUndefined;
};

// The confidence of the statistics' intervals unless --confidence says otherwise.
inline constexpr double kDefaultConfidence = 0.95;

struct Spread {
  long count = 0;
  // NaN where undefined: everything for count 0, stddev also for count 1.
  double mean = kUndefined;
  double stddev = kUndefined;  // sample standard deviation (n - 1)
  double min = kUndefined, max = kUndefined;
  double p05 = kUndefined, p50 = kUndefined, p95 = kUndefined;  // linear between order statistics
  // The confidence intervals (SpreadAccumulator::result's `confidence`), NaN where undefined:
  // the mean's and stddev's for count < 2, a percentile's end when the sample is too small
  // for an order statistic to bound it at that confidence.
  double mean_lo = kUndefined, mean_hi = kUndefined;      // Student t
  double stddev_lo = kUndefined, stddev_hi = kUndefined;  // chi-square with count - 1 degrees of freedom
  double p05_lo = kUndefined, p05_hi = kUndefined;        // order statistics, from the binomial
  double p50_lo = kUndefined, p50_hi = kUndefined;
  double p95_lo = kUndefined, p95_hi = kUndefined;
};

// ---- the distributions the confidence intervals come from (each a function of its
// arguments only: the same interval for the same values on every machine and shard split)

// Regularized incomplete beta I_x(a, b), a, b > 0, x in [0, 1]: by its continued fraction
// (Abramowitz & Stegun 26.5.8), evaluated by the modified Lentz method.
double incomplete_beta(double a, double b, double x);
// Regularized lower incomplete gamma P(a, x), a > 0, x >= 0 (its series for x < a + 1, the
// continued fraction of Q = 1 - P above; A&S 6.5.29, 6.5.31).
double incomplete_gamma(double a, double x);
// Quantile p in (0, 1) of Student's t with `dof` > 0 degrees of freedom.
double student_t_quantile(double p, double dof);
// Quantile p in (0, 1) of the chi-square distribution with `dof` > 0 degrees of freedom.
double chi_square_quantile(double p, double dof);
// P(X <= k) for X ~ Binomial(n, q), q in (0, 1).
double binomial_cdf(std::uint64_t k, std::uint64_t n, double q);

// The distribution-free confidence interval of the q-quantile of a continuous distribution
// from n values: order statistics x_(lo) <= x_(hi) (1-based ranks) with
// P(x_(lo) <= xi_q <= x_(hi)) = F(hi - 1) - F(lo - 1) >= confidence, F the Binomial(n, q)
// CDF, each tail at most (1 - confidence) / 2 (lo the largest rank, hi the smallest, that
// keep it). A rank of 0 says no order statistic bounds that side (n too small).
struct RankInterval {
  std::uint64_t lo = 0, hi = 0;
};
RankInterval order_statistic_interval(std::uint64_t n, double q, double confidence);

// The central interval [mean - t s / sqrt(n), mean + t s / sqrt(n)], t the Student t
// quantile (1 + confidence) / 2 with n - 1 degrees of freedom; NaN for n < 2.
Interval mean_interval(double mean, double stddev, long n, double confidence);
// s sqrt((n - 1) / chi2_{(1 + c) / 2}) to s sqrt((n - 1) / chi2_{(1 - c) / 2}), n - 1 degrees
// of freedom (exact for normal values); NaN for n < 2.
Interval stddev_interval(double stddev, long n, double confidence);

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
  // Selects the order statistics from the kept values (order-free: the percentiles do not
  // depend on the order added); the intervals at `confidence` in (0, 1).
  Spread result(double confidence = kDefaultConfidence);
  // Only the interval of the mean, the stddev, or the q-quantile (result()'s, for a stopping
  // rule checked often: O(1) for the moments, two selections for a quantile).
  Interval mean_interval(double confidence) const;
  Interval stddev_interval(double confidence) const;
  Interval quantile_interval(double q, double confidence);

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

// Normal-theory confidence intervals of the 1-sigma semi-axes of `e` from n points: each
// axis as a standard deviation, the chi-square interval with n - 1 degrees of freedom
// (stddev_interval). The eigenvalues of a normal sample's covariance have the asymptotic
// variance 2 lambda^2 / (n - 1) for distinct eigenvalues (Anderson 1963), which this
// interval has to first order; it is exact for axes of known direction, and too narrow for a
// nearly circular ellipse (major close to minor).
struct EllipseIntervals {
  Interval major, minor;
};
EllipseIntervals ellipse_intervals(const Ellipse& e, long n, double confidence);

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
