// The Sobol' points of --sampler sobol: the unscrambled sequence against its known first
// points (and against SciPy's, when /usr/bin/python3 has it), the scrambled one uniform and
// balanced, each dimension's 2^m first points one in each interval of width 2^-m.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "traj/designs.hpp"
#include "traj/io/sobol.hpp"

namespace traj {
namespace {

constexpr double kExact = 0.0;  // dyadic rationals: the digits are the value

TEST(SobolTest, TableIsTheFirst64Dimensions) {
  const std::vector<SobolDimension>& t = io::sobol_direction_numbers();
  ASSERT_EQ(t.size(), 63u);
  // Joe & Kuo's rows for d = 2, 7 and 64: "2 1 0 1", "7 4 4 1 3 5 13", "64 9 62 1 1 3 13 25 47 39 87 257".
  EXPECT_EQ(t[0].degree, 1u);
  EXPECT_EQ(t[0].m, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(t[5].coefficients, 4u);
  EXPECT_EQ(t[5].m, (std::vector<std::uint32_t>{1, 3, 5, 13}));
  EXPECT_EQ(t[62].degree, 9u);
  EXPECT_EQ(t[62].coefficients, 62u);
  EXPECT_EQ(t[62].m, (std::vector<std::uint32_t>{1, 1, 3, 13, 25, 47, 39, 87, 257}));
}

TEST(SobolTest, UnscrambledFirstPointsAreTheKnownOnes) {
  const ScrambledSobol s(io::sobol_direction_numbers(), 3, std::nullopt);
  // The classic sequence in Gray-code order (Bratley & Fox 1988; SciPy's qmc.Sobol, scramble=False).
  const std::array<std::array<double, 3>, 8> known = {{{0, 0, 0},
                                                       {0.5, 0.5, 0.5},
                                                       {0.75, 0.25, 0.25},
                                                       {0.25, 0.75, 0.75},
                                                       {0.375, 0.375, 0.625},
                                                       {0.875, 0.875, 0.125},
                                                       {0.625, 0.125, 0.875},
                                                       {0.125, 0.625, 0.375}}};
  for (std::uint64_t i = 0; i < known.size(); ++i) {
    for (std::size_t p = 0; p < 3; ++p) {
      EXPECT_NEAR(static_cast<double>(s.digits(i, p)) * 0x1.0p-64, known[i][p], kExact) << i << " " << p;
    }
  }
}

TEST(SobolTest, UnscrambledAgreesWithScipyInAll64Dimensions) {
  const char* cmd =
      "/usr/bin/python3 -c \"from scipy.stats import qmc\nfor r in qmc.Sobol(64, scramble=False, bits=32)"
      ".random_base2(10).tolist(): print(' '.join(repr(x) for x in r))\" 2>/dev/null";
  FILE* pipe = popen(cmd, "r");
  if (!pipe) GTEST_SKIP() << "no /usr/bin/python3";
  const ScrambledSobol s(io::sobol_direction_numbers(), 64, std::nullopt);
  std::uint64_t i = 0;
  int mismatches = 0;
  double x = 0.0;
  for (; i < 1024; ++i) {
    std::size_t p = 0;
    for (; p < 64 && std::fscanf(pipe, "%lf", &x) == 1; ++p) {
      mismatches += static_cast<double>(s.digits(i, p)) * 0x1.0p-64 != x;
    }
    if (p < 64) break;
  }
  pclose(pipe);
  if (i == 0) GTEST_SKIP() << "no scipy for /usr/bin/python3";
  EXPECT_EQ(i, 1024u);
  EXPECT_EQ(mismatches, 0);
}

TEST(SobolTest, ScrambledPointsKeepTheBalance) {
  // A (t, s)-sequence in base 2: in each dimension the first 2^m points fall one in each
  // interval [k 2^-m, (k + 1) 2^-m), scrambled or not; and the seed moves them.
  const ScrambledSobol a(io::sobol_direction_numbers(), 64, 7), b(io::sobol_direction_numbers(), 64, 8);
  for (std::size_t p = 0; p < 64; ++p) {
    std::set<std::uint64_t> cells;
    double sum = 0.0;
    for (std::uint64_t i = 0; i < 1024; ++i) {
      const double u = a.uniform(i, p);
      ASSERT_GT(u, 0.0);
      ASSERT_LT(u, 1.0);
      cells.insert(a.digits(i, p) >> 54);
      sum += u;
    }
    EXPECT_EQ(cells.size(), 1024u) << p;
    EXPECT_NEAR(sum / 1024.0, 0.5, 1.0 / 1024.0) << p;  // one point a cell: within a cell width
    EXPECT_NE(a.digits(1, p), b.digits(1, p)) << p;
  }
}

TEST(SobolTest, MoreDimensionsThanTheTableAreRefused) {
  EXPECT_THROW(ScrambledSobol(io::sobol_direction_numbers(), 65, 1), std::invalid_argument);
}

}  // namespace
}  // namespace traj
