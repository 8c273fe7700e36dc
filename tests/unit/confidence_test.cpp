// The distributions behind the Monte Carlo statistics' confidence intervals, against
// published values (quantile tables of Student's t and the chi-square distribution,
// closed forms of the incomplete beta and gamma functions, exact binomial sums).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "traj/random.hpp"
#include "traj/stats.hpp"

namespace traj {
namespace {

constexpr double kQuantile = 1e-9;  // the tables' values are given to 10 or more digits
constexpr double kClosedForm = 1e-13;

TEST(ConfidenceTest, IncompleteBetaAndGammaClosedForms) {
  for (double x : {0.01, 0.3, 0.5, 0.9}) {
    EXPECT_NEAR(incomplete_beta(1.0, 1.0, x), x, kClosedForm);
    EXPECT_NEAR(incomplete_beta(3.0, 1.0, x), x * x * x, kClosedForm);
    EXPECT_NEAR(incomplete_beta(1.0, 4.0, x), 1.0 - std::pow(1.0 - x, 4.0), kClosedForm);
  }
  for (double x : {0.1, 1.0, 2.5, 10.0}) {
    EXPECT_NEAR(incomplete_gamma(1.0, x), 1.0 - std::exp(-x), kClosedForm);
    EXPECT_NEAR(incomplete_gamma(0.5, x), std::erf(std::sqrt(x)), kClosedForm);
  }
}

TEST(ConfidenceTest, StudentTQuantilesOfTheTables) {
  EXPECT_NEAR(student_t_quantile(0.975, 1.0), 12.706204736174707, kQuantile);
  EXPECT_NEAR(student_t_quantile(0.975, 10.0), 2.2281388519649385, kQuantile);
  EXPECT_NEAR(student_t_quantile(0.995, 30.0), 2.7499956535672259, kQuantile);
  EXPECT_NEAR(student_t_quantile(0.025, 10.0), -2.2281388519649385, kQuantile);
  EXPECT_NEAR(student_t_quantile(0.975, 1e7), 1.959963984540054, 1e-6);  // the normal's, to O(1/dof)
}

TEST(ConfidenceTest, ChiSquareQuantilesOfTheTables) {
  EXPECT_NEAR(chi_square_quantile(0.95, 1.0), 3.8414588206941236, kQuantile);  // 1.959964^2
  EXPECT_NEAR(chi_square_quantile(0.975, 10.0), 20.483177350807395, kQuantile);
  EXPECT_NEAR(chi_square_quantile(0.025, 10.0), 3.2469727802368371, kQuantile);
  EXPECT_NEAR(chi_square_quantile(0.5, 2.0), 2.0 * std::log(2.0), kQuantile);  // exponential median
}

TEST(ConfidenceTest, BinomialCdfIsTheSum) {
  // n = 20, q = 0.05: (0.95)^20, + 20 (0.05)(0.95)^19, + 190 (0.05)^2 (0.95)^18.
  EXPECT_NEAR(binomial_cdf(0, 20, 0.05), 0.3584859224085419, kClosedForm);
  EXPECT_NEAR(binomial_cdf(1, 20, 0.05), 0.7358395249438492, kClosedForm);
  EXPECT_NEAR(binomial_cdf(2, 20, 0.05), 0.9245163262115028, kClosedForm);
  EXPECT_EQ(binomial_cdf(20, 20, 0.05), 1.0);
}

TEST(ConfidenceTest, OrderStatisticRanksOfTheMedian) {
  // The classic table entry: of 100 values, x_(40) to x_(61) bound the median at >= 95 %.
  const RankInterval r = order_statistic_interval(100, 0.5, 0.95);
  EXPECT_EQ(r.lo, 40u);
  EXPECT_EQ(r.hi, 61u);
  // 500 values (exact binomial sums): p05 16..36, p50 228..273, p95 465..485.
  EXPECT_EQ(order_statistic_interval(500, 0.05, 0.95).lo, 16u);
  EXPECT_EQ(order_statistic_interval(500, 0.05, 0.95).hi, 36u);
  EXPECT_EQ(order_statistic_interval(500, 0.5, 0.95).lo, 228u);
  EXPECT_EQ(order_statistic_interval(500, 0.5, 0.95).hi, 273u);
  EXPECT_EQ(order_statistic_interval(500, 0.95, 0.95).lo, 465u);
  EXPECT_EQ(order_statistic_interval(500, 0.95, 0.95).hi, 485u);
}

TEST(ConfidenceTest, TooFewValuesLeaveAPercentileEndUnbounded) {
  // 20 values: P(no value below p05) = 0.358 > 2.5 %, so nothing bounds p05 from below.
  const RankInterval r = order_statistic_interval(20, 0.05, 0.95);
  EXPECT_EQ(r.lo, 0u);
  EXPECT_GT(r.hi, 0u);
  SpreadAccumulator a;
  for (int i = 0; i < 20; ++i) a.add(i);
  const Spread s = a.result(0.95);
  EXPECT_TRUE(std::isnan(s.p05_lo));
  EXPECT_EQ(s.p05_hi, static_cast<double>(r.hi - 1));  // the value i is the (i+1)-th smallest
}

TEST(ConfidenceTest, SpreadIntervalsOfKnownValues) {
  // 1..10: mean 5.5, s = sqrt(55/6); t(0.975, 9) = 2.2621571627982053.
  SpreadAccumulator a;
  for (int i = 10; i >= 1; --i) a.add(i);
  const Spread s = a.result(0.95);
  const double sd = std::sqrt(55.0 / 6.0);
  const double half = 2.2621571627982053 * sd / std::sqrt(10.0);
  EXPECT_NEAR(s.mean_lo, 5.5 - half, kQuantile);
  EXPECT_NEAR(s.mean_hi, 5.5 + half, kQuantile);
  // chi2(0.975, 9) = 19.022767798641635, chi2(0.025, 9) = 2.7003894999803584.
  EXPECT_NEAR(s.stddev_lo, sd * std::sqrt(9.0 / 19.022767798641635), kQuantile);
  EXPECT_NEAR(s.stddev_hi, sd * std::sqrt(9.0 / 2.7003894999803584), kQuantile);
  // The median of 10 at 95 %: ranks 2 and 9 (F(1) = 11/1024 <= 2.5 %, F(2) = 56/1024 > 2.5 %).
  EXPECT_EQ(s.p50_lo, 2.0);
  EXPECT_EQ(s.p50_hi, 9.0);
}

TEST(ConfidenceTest, IntervalsNarrowWithConfidenceAndHoldTheEstimate) {
  SpreadAccumulator a;
  for (int i = 0; i < 2000; ++i) a.add(10.0 + counter_normal(5, i, 0));
  const Spread s90 = a.result(0.90), s99 = a.result(0.99);
  for (const Spread* s : {&s90, &s99}) {
    EXPECT_LT(s->mean_lo, s->mean);
    EXPECT_GT(s->mean_hi, s->mean);
    EXPECT_LT(s->stddev_lo, s->stddev);
    EXPECT_GT(s->stddev_hi, s->stddev);
    EXPECT_LE(s->p05_lo, s->p05);
    EXPECT_GE(s->p95_hi, s->p95);
  }
  EXPECT_LT(s90.mean_hi - s90.mean_lo, s99.mean_hi - s99.mean_lo);
  EXPECT_LT(s90.p50_hi - s90.p50_lo, s99.p50_hi - s99.p50_lo);
  // The figures themselves do not depend on the confidence.
  EXPECT_EQ(s90.p50, s99.p50);
  EXPECT_EQ(s90.stddev, s99.stddev);
}

TEST(ConfidenceTest, EllipseAxesTakeTheStddevInterval) {
  Ellipse e;
  e.major = 3.0;
  e.minor = 1.0;
  const EllipseIntervals i = ellipse_intervals(e, 50, 0.95);
  const Interval m = stddev_interval(3.0, 50, 0.95);
  EXPECT_EQ(i.major.lo, m.lo);
  EXPECT_EQ(i.major.hi, m.hi);
  EXPECT_NEAR(i.minor.lo * 3.0, m.lo, kClosedForm);
  EXPECT_TRUE(std::isnan(ellipse_intervals(e, 1, 0.95).major.lo));
}

}  // namespace
}  // namespace traj
