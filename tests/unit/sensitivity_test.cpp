// The Jansen estimators of Sobol' indices on Saltelli's design, against the Ishigami
// function's published indices and a linear model's closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "traj/random.hpp"
#include "traj/sensitivity.hpp"

namespace traj {
namespace {

constexpr double kIshigami = 0.02;  // the tolerance for N = 20 000 rows

// The design's evaluations of f over A, B and each AB_i, inputs uniform in [lo, hi].
template <class F>
std::vector<SensitivityIndex> indices_of(F f, std::size_t k, std::size_t n, double lo, double hi,
                                         double confidence = 0.95) {
  std::vector<double> fa(n), fb(n);
  std::vector<std::vector<double>> fab(k, std::vector<double>(n));
  std::vector<double> a(k), b(k), ab(k);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t p = 0; p < k; ++p) {
      a[p] = lo + (hi - lo) * counter_uniform(11, j, p);
      b[p] = lo + (hi - lo) * counter_uniform(11, j, k + p);
    }
    fa[j] = f(a);
    fb[j] = f(b);
    for (std::size_t i = 0; i < k; ++i) {
      ab = a;
      ab[i] = b[i];
      fab[i][j] = f(ab);
    }
  }
  return sobol_indices(fa, fb, fab, confidence, 1, 200);
}

TEST(SensitivityTest, IshigamiIndicesArePublished) {
  // f = sin x1 + 7 sin^2 x2 + 0.1 x3^4 sin x1, x uniform in [-pi, pi]^3 (Ishigami & Homma 1990):
  // S = (0.3139, 0.4424, 0), S_T = (0.5576, 0.4424, 0.2437) (Sobol' & Levitan 1999).
  const auto ishigami = [](const std::vector<double>& x) {
    return std::sin(x[0]) + 7.0 * std::sin(x[1]) * std::sin(x[1]) + 0.1 * std::pow(x[2], 4) * std::sin(x[0]);
  };
  const auto s = indices_of(ishigami, 3, 20000, -std::numbers::pi, std::numbers::pi);
  const double first[] = {0.3139, 0.4424, 0.0}, total[] = {0.5576, 0.4424, 0.2437};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[i].first, first[i], kIshigami) << i;
    EXPECT_NEAR(s[i].total, total[i], kIshigami) << i;
    EXPECT_LE(s[i].first_ci.lo, s[i].first);
    EXPECT_GE(s[i].first_ci.hi, s[i].first);
    EXPECT_LE(s[i].total_ci.lo, s[i].total);
    EXPECT_GE(s[i].total_ci.hi, s[i].total);
  }
}

TEST(SensitivityTest, LinearModelIndicesAreTheSquaredStandardizedCoefficients) {
  // f = 1 x1 + 2 x2 + 3 x3, equal variances: S_i = S_Ti = c_i^2 / sum c^2 = 1/14, 4/14, 9/14.
  const auto linear = [](const std::vector<double>& x) { return x[0] + 2.0 * x[1] + 3.0 * x[2]; };
  // Six intervals checked at once: each at 99.5 %, so that a correct estimator passes all six
  // with >= 97 % probability (Bonferroni).
  const auto s = indices_of(linear, 3, 5000, 0.0, 1.0, 0.995);
  const double share[] = {1.0 / 14.0, 4.0 / 14.0, 9.0 / 14.0};
  for (std::size_t i = 0; i < 3; ++i) {
    std::printf("S_%zu = %.4f (%.4f-%.4f), S_T%zu = %.4f (%.4f-%.4f), share %.4f\n", i + 1, s[i].first,
                s[i].first_ci.lo, s[i].first_ci.hi, i + 1, s[i].total, s[i].total_ci.lo, s[i].total_ci.hi, share[i]);
    EXPECT_LE(s[i].first_ci.lo, share[i]) << i;
    EXPECT_GE(s[i].first_ci.hi, share[i]) << i;
    EXPECT_LE(s[i].total_ci.lo, share[i]) << i;
    EXPECT_GE(s[i].total_ci.hi, share[i]) << i;
  }
}

TEST(SensitivityTest, TheSameSeedTheSameIntervals) {
  const std::vector<double> fa = {1, 2, 3, 4}, fb = {2, 1, 4, 3};
  const std::vector<std::vector<double>> fab = {{1.5, 2, 3.5, 4}};
  const auto a = sobol_indices(fa, fb, fab, 0.95, 7, 100), b = sobol_indices(fa, fb, fab, 0.95, 7, 100);
  EXPECT_EQ(a[0].first_ci.lo, b[0].first_ci.lo);
  EXPECT_EQ(a[0].total_ci.hi, b[0].total_ci.hi);
  EXPECT_TRUE(std::isnan(sobol_indices(std::vector<double>{1}, std::vector<double>{2},
                                       {{1.0}}, 0.95, 7, 10)[0].first));
}

}  // namespace
}  // namespace traj
