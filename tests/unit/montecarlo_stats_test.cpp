// Counter-based random numbers and the Monte Carlo statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "traj/random.hpp"
#include "traj/stats.hpp"

namespace traj {
namespace {

constexpr double kExact = 1e-12;

TEST(RandomTest, DrawDependsOnlyOnSeedSampleStream) {
  EXPECT_EQ(counter_bits(7, 123, 2), counter_bits(7, 123, 2));
  EXPECT_NE(counter_bits(7, 123, 2), counter_bits(8, 123, 2));
  EXPECT_NE(counter_bits(7, 123, 2), counter_bits(7, 124, 2));
  EXPECT_NE(counter_bits(7, 123, 2), counter_bits(7, 123, 3));
}

TEST(RandomTest, UniformAndNormalMoments) {
  // 2e5 draws: the standard error of the mean is ~0.002 (normal), ~0.0006 (uniform).
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0, umin = 1, umax = 0;
  for (int i = 0; i < n; ++i) {
    const double u = counter_uniform(42, i, 0);
    umin = std::min(umin, u);
    umax = std::max(umax, u);
    su += u;
    const double z = counter_normal(42, i, 1);
    sn += z;
    sn2 += z * z;
  }
  EXPECT_GT(umin, 0.0);
  EXPECT_LE(umax, 1.0);
  EXPECT_NEAR(su / n, 0.5, 0.003);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.01);
}

Spread spread_of(const std::vector<double>& v) {
  SpreadAccumulator a;
  for (double x : v) a.add(x);
  return a.result();
}

TEST(StatsTest, SpreadOfKnownValues) {
  const Spread s = spread_of({4, 1, 3, 2, 5});
  EXPECT_EQ(s.count, 5);
  EXPECT_NEAR(s.mean, 3.0, kExact);
  EXPECT_NEAR(s.stddev, std::sqrt(2.5), kExact);
  EXPECT_NEAR(s.p50, 3.0, kExact);
  EXPECT_NEAR(s.p05, 1.2, kExact);  // 0.05 * 4 = 0.2 of the way from 1 to 2
  EXPECT_NEAR(s.p95, 4.8, kExact);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 5.0);
}

TEST(StatsTest, PercentilesBySelectionEqualTheSortedOnes) {
  // result() selects the order statistics (nth_element) instead of sorting:
  // the same values as percentile() on the sorted samples, bit for bit,
  // for sizes around the interpolation points and with repeated values.
  std::uint64_t state = 12345;
  for (std::size_t n : {1u, 2u, 3u, 20u, 21u, 101u, 1000u, 4097u}) {
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      v.push_back(static_cast<double>((state >> 33) % (n / 2 + 1)) * 0.37);  // repeats
    }
    const Spread s = spread_of(v);
    std::sort(v.begin(), v.end());
    EXPECT_EQ(s.p05, percentile(v, 0.05)) << n;
    EXPECT_EQ(s.p50, percentile(v, 0.50)) << n;
    EXPECT_EQ(s.p95, percentile(v, 0.95)) << n;
  }
}

TEST(StatsTest, NoValuesIsUndefinedNotZero) {
  const Spread none = spread_of({});
  EXPECT_EQ(none.count, 0);
  for (double v : {none.mean, none.stddev, none.min, none.max, none.p05, none.p50, none.p95}) EXPECT_TRUE(std::isnan(v));
  const Spread one = spread_of({7.5});
  EXPECT_EQ(one.mean, 7.5);
  EXPECT_EQ(one.p95, 7.5);
  EXPECT_TRUE(std::isnan(one.stddev));  // n - 1 = 0: no sample standard deviation
  const Ellipse e = DispersionAccumulator{}.ellipse();
  EXPECT_TRUE(std::isnan(e.major) && std::isnan(e.cov_aa) && std::isnan(e.angle));
}

// The streaming (Welford) moments against the two-pass textbook computation,
// on values with a large offset (where the one-pass sum of squares cancels).
TEST(StatsTest, StreamingMomentsEqualTwoPass) {
  std::vector<double> v;
  for (int i = 0; i < 100000; ++i) v.push_back(1e6 + 3.0 * counter_normal(9, i, 0));
  double sum = 0.0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  const Spread s = spread_of(v);
  EXPECT_LE(std::fabs(s.mean - mean) / mean, kExact);
  EXPECT_LE(std::fabs(s.stddev - sd) / sd, kExact);
  EXPECT_EQ(s.min, *std::min_element(v.begin(), v.end()));
  EXPECT_EQ(s.max, *std::max_element(v.begin(), v.end()));
  // Co-moments: b = 2a + noise, against the two-pass covariance.
  DispersionAccumulator d;
  std::vector<double> b;
  for (std::size_t i = 0; i < v.size(); ++i) {
    b.push_back(2.0 * v[i] + counter_normal(9, i, 1));
    d.add(v[i], b[i]);
  }
  double mb = 0.0;
  for (double x : b) mb += x;
  mb /= static_cast<double>(b.size());
  double sab = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) sab += (v[i] - mean) * (b[i] - mb);
  const double cov = sab / static_cast<double>(v.size() - 1);
  EXPECT_LE(std::fabs(d.ellipse().cov_ab - cov) / cov, kExact);
  EXPECT_LE(std::fabs(d.ellipse().cov_aa - sd * sd) / (sd * sd), kExact);
}

TEST(StatsTest, EllipseOfCorrelatedPoints) {
  // Points on the line b = a: all spread along 45 deg, none across.
  DispersionAccumulator line;
  for (double a : {-2, -1, 0, 1, 2}) line.add(a, a);
  const Ellipse e = line.ellipse();
  EXPECT_NEAR(e.angle, 3.14159265358979323846 / 4, kExact);
  EXPECT_NEAR(e.major, std::sqrt(2 * 2.5), kExact);
  EXPECT_NEAR(e.minor, 0.0, 1e-7);
  // Axis-aligned: a spread 3x that of b.
  DispersionAccumulator box;
  const double a[] = {-3, 3, -3, 3}, b[] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i) box.add(a[i], b[i]);
  const Ellipse f = box.ellipse();
  EXPECT_NEAR(f.angle, 0.0, kExact);
  EXPECT_NEAR(f.major / f.minor, 3.0, kExact);
}

TEST(StatsTest, EllipseCentreIsTheMeanPoint) {
  DispersionAccumulator d;
  EXPECT_TRUE(std::isnan(d.ellipse().mean_a));
  d.add(1e6 + 2.0, -40.0);
  EXPECT_EQ(d.ellipse().mean_a, 1e6 + 2.0);  // one point: a centre, no covariance
  EXPECT_TRUE(std::isnan(d.ellipse().cov_aa));
  for (double a : {1e6 + 4.0, 1e6 + 9.0}) d.add(a, -40.0 + a - 1e6);
  EXPECT_NEAR(d.ellipse().mean_a, 1e6 + 5.0, 1e6 * kExact);
  EXPECT_NEAR(d.ellipse().mean_b, -40.0 + 13.0 / 3.0, kExact * 40);
}

TEST(StatsTest, NinetyFivePercentEllipseScale) {
  // A bivariate normal's Mahalanobis radius r has P(r <= k) = 1 - exp(-k^2 / 2).
  EXPECT_NEAR(1.0 - std::exp(-kEllipse95 * kEllipse95 / 2.0), 0.95, 1e-15);
  // And it holds 95 % of normal draws (1e5 pairs, an axis ratio of 3 at 30 deg).
  constexpr double kFractionTol = 0.003;  // ~4 binomial sigmas at n = 1e5
  const double c = std::cos(0.5236), s = std::sin(0.5236);
  DispersionAccumulator d;
  std::vector<std::pair<double, double>> pts;
  for (int i = 0; i < 100000; ++i) {
    const double u = 3.0 * counter_normal(4, i, 0), v = counter_normal(4, i, 1);
    pts.emplace_back(c * u - s * v, s * u + c * v);
    d.add(pts.back().first, pts.back().second);
  }
  const Ellipse e = d.ellipse();
  EXPECT_NEAR(e.angle, 0.5236, 0.01);
  int inside = 0;
  for (const auto& [a, b] : pts) {
    const double da = a - e.mean_a, db = b - e.mean_b;
    const double along = da * std::cos(e.angle) + db * std::sin(e.angle);
    const double across = -da * std::sin(e.angle) + db * std::cos(e.angle);
    const double ka = along / (kEllipse95 * e.major), kb = across / (kEllipse95 * e.minor);
    inside += ka * ka + kb * kb <= 1.0;
  }
  EXPECT_NEAR(inside / 1e5, 0.95, kFractionTol);
}

}  // namespace
}  // namespace traj
