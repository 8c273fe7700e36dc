// Cd(Re) tables: the monotone cubic passes through every row, never
// overshoots, is C1 at the rows, and the shipped smooth-sphere table
// reproduces the correlation it was sampled from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "traj/io/tables.hpp"

namespace traj {
namespace {

TableCd table(std::vector<double> re, std::vector<double> cd) {
  TableCd t;
  for (double r : re) t.x.push_back(std::log10(r));
  t.cd = std::move(cd);
  t.prepare();
  return t;
}

TEST(CdTableTest, PassesThroughRowsAndHoldsEnds) {
  const TableCd t = table({10, 100, 1000, 1e4}, {4.0, 1.0, 0.5, 0.4});
  EXPECT_NEAR(t.at(10, 0.0), 4.0, 1e-14);
  EXPECT_NEAR(t.at(100, 0.0), 1.0, 1e-14);
  EXPECT_NEAR(t.at(1000, 0.0), 0.5, 1e-14);
  EXPECT_NEAR(t.at(1, 0.0), 4.0, 0.0);    // held below the table
  EXPECT_NEAR(t.at(1e6, 0.0), 0.4, 0.0);  // held above the table
}

TEST(CdTableTest, MonotoneWithoutOvershoot) {
  // A drag-crisis-like step: flat, a sharp fall, flat.
  const TableCd t = table({1e4, 1e5, 2e5, 3e5, 4e5, 1e6}, {0.4, 0.42, 0.41, 0.17, 0.09, 0.13});
  double prev = t.at(2e5, 0.0);
  for (double lr = std::log10(2e5); lr <= std::log10(4e5); lr += 0.001) {
    const double c = t.at(std::pow(10.0, lr), 0.0);
    EXPECT_LE(c, prev + 1e-15) << lr;  // falls monotonically where the data fall
    EXPECT_GE(c, 0.09 - 1e-15);
    prev = c;
  }
}

TEST(CdTableTest, FlatIntervalStaysWithinItsRows) {
  // Found by fuzz_cd_table (its input kept in tests/bad_inputs/tables/): two equal rows,
  // 0.2487 at Re 2.9 and 3.0, whose cubic evaluated to 0.24870000000000003 between them.
  const TableCd t = io::load_cd_table(TRAJ_SOURCE_DIR "/tests/bad_inputs/tables/flat_interval.csv");
  ASSERT_GE(t.x.size(), 3u);
  const double lo = *std::min_element(t.cd.begin(), t.cd.end());
  const double hi = *std::max_element(t.cd.begin(), t.cd.end());
  for (std::size_t i = 0; i + 1 < t.x.size(); ++i) {
    for (int k = 0; k <= 64; ++k) {
      const double x = t.x[i] + (t.x[i + 1] - t.x[i]) * k / 64.0;
      const double c = t.at_x(x);
      EXPECT_GE(c, std::min(t.cd[i], t.cd[i + 1])) << "x=" << x;  // exactly: no tolerance
      EXPECT_LE(c, std::max(t.cd[i], t.cd[i + 1])) << "x=" << x;
      EXPECT_GE(c, lo);
      EXPECT_LE(c, hi);
    }
  }
  EXPECT_EQ(t.at_x(0.5 * (t.x[0] + t.x[1])), 0.2487);  // the flat interval is flat
}

TEST(CdTableTest, ContinuousSlopeAtRows) {
  constexpr double kSlopeTol = 1e-4;  // d Cd / d log10 Re, finite differences at h = 1e-7
  const TableCd t = table({10, 100, 1000, 1e4}, {4.0, 1.0, 0.5, 0.4});
  const double h = 1e-7;
  for (double lr : {2.0, 3.0}) {
    const double left = (t.at(std::pow(10.0, lr), 0.0) - t.at(std::pow(10.0, lr - h), 0.0)) / h;
    const double right = (t.at(std::pow(10.0, lr + h), 0.0) - t.at(std::pow(10.0, lr), 0.0)) / h;
    EXPECT_NEAR(left, right, kSlopeTol) << lr;
  }
}

TEST(CdTableTest, ShippedSmoothSphereTableMatchesCorrelation) {
  constexpr double kRel = 0.01;  // sampled at 10 (40 near the crisis) rows per decade
  const TableCd t = io::load_cd_table(std::string(TRAJ_SOURCE_DIR) + "/data/smooth_sphere_cd.csv");
  for (double lr = -0.95; lr < 5.99; lr += 0.0173) {
    const double re = std::pow(10.0, lr);
    EXPECT_NEAR(t.at(re, 0.0), SmoothSphereCd::at(re), kRel * SmoothSphereCd::at(re)) << "Re=" << re;
  }
}

}  // namespace
}  // namespace traj
