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

Spread SpreadAccumulator::result(double confidence) {
  Spread s;
  s.count = moments_.count();
  if (s.count == 0) return s;
  s.mean = moments_.mean();
  s.stddev = std::sqrt(moments_.variance());
  s.min = moments_.min();
  s.max = moments_.max();
  const Interval m = traj::mean_interval(s.mean, s.stddev, s.count, confidence);
  const Interval sd = traj::stddev_interval(s.stddev, s.count, confidence);
  s.mean_lo = m.lo;
  s.mean_hi = m.hi;
  s.stddev_lo = sd.lo;
  s.stddev_hi = sd.hi;
  // The order statistics the percentiles and their intervals read (0-based), selected in
  // ascending order (std::nth_element, O(n) each, each searching above the last) rather than
  // by a full sort: the same values.
  const std::size_t n = kept_.size();
  struct Percentile {
    double q;
    double Spread::*value, Spread::*lo, Spread::*hi;
    RankInterval ranks;
  };
  Percentile ps[] = {{0.05, &Spread::p05, &Spread::p05_lo, &Spread::p05_hi, {}},
                     {0.50, &Spread::p50, &Spread::p50_lo, &Spread::p50_hi, {}},
                     {0.95, &Spread::p95, &Spread::p95_lo, &Spread::p95_hi, {}}};
  std::vector<std::size_t> want;
  for (Percentile& p : ps) {
    const auto lo = static_cast<std::size_t>(std::floor(p.q * static_cast<double>(n - 1)));
    want.push_back(lo);
    if (lo + 1 < n) want.push_back(lo + 1);
    p.ranks = order_statistic_interval(n, p.q, confidence);
    if (p.ranks.lo > 0) want.push_back(p.ranks.lo - 1);
    if (p.ranks.hi > 0) want.push_back(p.ranks.hi - 1);
  }
  std::sort(want.begin(), want.end());
  want.erase(std::unique(want.begin(), want.end()), want.end());
  std::vector<double> got(want.size());
  std::size_t start = 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    std::nth_element(kept_.begin() + static_cast<std::ptrdiff_t>(start),
                     kept_.begin() + static_cast<std::ptrdiff_t>(want[i]), kept_.end());
    got[i] = kept_[want[i]];
    start = want[i] + 1;  // everything from here on is >= got[i]
  }
  const auto order = [&](std::size_t k) {  // the (k+1)-th smallest value
    return got[static_cast<std::size_t>(std::lower_bound(want.begin(), want.end(), k) - want.begin())];
  };
  for (const Percentile& p : ps) {
    const double pos = p.q * static_cast<double>(n - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const double f = pos - static_cast<double>(lo);
    const double a = order(lo);
    s.*p.value = (f == 0.0 || lo + 1 >= n) ? a : a + f * (order(lo + 1) - a);
    if (p.ranks.lo > 0) s.*p.lo = order(p.ranks.lo - 1);
    if (p.ranks.hi > 0) s.*p.hi = order(p.ranks.hi - 1);
  }
  return s;
}

Interval SpreadAccumulator::mean_interval(double confidence) const {
  return traj::mean_interval(moments_.mean(), std::sqrt(moments_.variance()), moments_.count(), confidence);
}

Interval SpreadAccumulator::stddev_interval(double confidence) const {
  return traj::stddev_interval(std::sqrt(moments_.variance()), moments_.count(), confidence);
}

Interval SpreadAccumulator::quantile_interval(double q, double confidence) {
  Interval out;
  const RankInterval r = order_statistic_interval(kept_.size(), q, confidence);
  if (r.lo > 0) {
    std::nth_element(kept_.begin(), kept_.begin() + static_cast<std::ptrdiff_t>(r.lo - 1), kept_.end());
    out.lo = kept_[r.lo - 1];
  }
  if (r.hi > 0) {
    const std::size_t from = r.lo > 0 ? r.lo : 0;  // everything from r.lo on is >= out.lo
    std::nth_element(kept_.begin() + static_cast<std::ptrdiff_t>(from),
                     kept_.begin() + static_cast<std::ptrdiff_t>(r.hi - 1), kept_.end());
    out.hi = kept_[r.hi - 1];
  }
  return out;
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

namespace traj {

namespace {

constexpr double kTiny = 1e-300;  // keeps the Lentz recurrences off zero
constexpr double kEps = 1e-16;
constexpr int kMaxTerms = 1'000'000;  // never reached for n up to kMaxExactSamples

// The continued fraction of I_x(a, b) (A&S 26.5.8), x < (a + 1) / (a + b + 2), by the
// modified Lentz method: its even and odd coefficients in turn.
double beta_fraction(double a, double b, double x) {
  const auto keep = [](double v) { return std::fabs(v) < kTiny ? kTiny : v; };
  double c = 1.0;
  double d = 1.0 / keep(1.0 - (a + b) * x / (a + 1.0));
  double h = d;
  for (int m = 1; m < kMaxTerms; ++m) {
    const double dm = m;
    const double even = dm * (b - dm) * x / ((a + 2.0 * dm - 1.0) * (a + 2.0 * dm));
    d = 1.0 / keep(1.0 + even * d);
    c = keep(1.0 + even / c);
    h *= d * c;
    const double odd = -(a + dm) * (a + b + dm) * x / ((a + 2.0 * dm) * (a + 2.0 * dm + 1.0));
    d = 1.0 / keep(1.0 + odd * d);
    c = keep(1.0 + odd / c);
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1.0) < kEps) break;
  }
  return h;
}

// The root of the increasing `cdf` at p, by bisection from [0, hi] (hi doubled until it
// brackets): to the last bit, in a fixed number of steps for the same arguments.
template <class F>
double invert(F cdf, double p, double hi) {
  double lo = 0.0;
  while (cdf(hi) < p) {
    lo = hi;
    hi *= 2.0;
  }
  for (int i = 0; i < 2000; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) return std::exp(log_front) * beta_fraction(a, b, x) / a;
  return 1.0 - std::exp(log_front) * beta_fraction(b, a, 1.0 - x) / b;
}

double incomplete_gamma(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double log_front = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {  // the series sum x^k / (a (a+1) ... (a+k))
    double term = 1.0 / a, sum = term, ap = a;
    for (int k = 0; k < kMaxTerms && std::fabs(term) >= std::fabs(sum) * kEps; ++k) {
      ap += 1.0;
      term *= x / ap;
      sum += term;
    }
    return sum * std::exp(log_front);
  }
  // Q(a, x) by its continued fraction (modified Lentz).
  const auto keep = [](double v) { return std::fabs(v) < kTiny ? kTiny : v; };
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int i = 1; i < kMaxTerms; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = 1.0 / keep(an * d + b);
    c = keep(b + an / c);
    const double step = d * c;
    h *= step;
    if (std::fabs(step - 1.0) < kEps) break;
  }
  return 1.0 - std::exp(log_front) * h;
}

double student_t_quantile(double p, double dof) {
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -student_t_quantile(1.0 - p, dof);
  const auto cdf = [dof](double t) { return 1.0 - 0.5 * incomplete_beta(0.5 * dof, 0.5, dof / (dof + t * t)); };
  return invert(cdf, p, 1.0);
}

double chi_square_quantile(double p, double dof) {
  const auto cdf = [dof](double x) { return incomplete_gamma(0.5 * dof, 0.5 * x); };
  return invert(cdf, p, std::max(1.0, dof));
}

double binomial_cdf(std::uint64_t k, std::uint64_t n, double q) {
  if (k >= n) return 1.0;
  return incomplete_beta(static_cast<double>(n - k), static_cast<double>(k) + 1.0, 1.0 - q);
}

RankInterval order_statistic_interval(std::uint64_t n, double q, double confidence) {
  RankInterval r;
  if (n == 0) return r;
  const double tail = 0.5 * (1.0 - confidence);
  // lo: the largest rank with F(lo - 1) <= tail, F increasing in its first argument.
  if (binomial_cdf(0, n, q) <= tail) {
    std::uint64_t a = 0, b = n - 1;  // F(a) <= tail; the answer is in [a, b]
    while (a < b) {
      const std::uint64_t mid = a + (b - a + 1) / 2;
      if (binomial_cdf(mid, n, q) <= tail) a = mid; else b = mid - 1;
    }
    r.lo = a + 1;
  }
  // hi: the smallest rank with F(hi - 1) >= 1 - tail.
  if (binomial_cdf(n - 1, n, q) >= 1.0 - tail) {
    std::uint64_t a = 0, b = n - 1;  // F(b) >= 1 - tail; the answer is in [a, b]
    while (a < b) {
      const std::uint64_t mid = a + (b - a) / 2;
      if (binomial_cdf(mid, n, q) >= 1.0 - tail) b = mid; else a = mid + 1;
    }
    r.hi = b + 1;
  }
  return r;
}

Interval mean_interval(double mean, double stddev, long n, double confidence) {
  if (n < 2 || !std::isfinite(stddev)) return {};
  const double t = student_t_quantile(0.5 * (1.0 + confidence), static_cast<double>(n - 1));
  const double half = t * stddev / std::sqrt(static_cast<double>(n));
  return {mean - half, mean + half};
}

Interval stddev_interval(double stddev, long n, double confidence) {
  if (n < 2 || !std::isfinite(stddev)) return {};
  const double dof = static_cast<double>(n - 1);
  return {stddev * std::sqrt(dof / chi_square_quantile(0.5 * (1.0 + confidence), dof)),
          stddev * std::sqrt(dof / chi_square_quantile(0.5 * (1.0 - confidence), dof))};
}

EllipseIntervals ellipse_intervals(const Ellipse& e, long n, double confidence) {
  return {stddev_interval(e.major, n, confidence), stddev_interval(e.minor, n, confidence)};
}

}  // namespace traj
