// The Monte Carlo statistics' confidence intervals through the executable: they cover the
// true value as often as they say (200 repetitions of a vacuum run whose range distribution
// is known in closed form), they are the same for a seed however the run is split
// (--shard, --merge), and --confidence is checked.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"
#include "scratch_dir.hpp"

namespace traj::test {
namespace {

using json = nlohmann::json;

// This binary's files (one directory a process: ctest runs each test in its own).
const ScratchDir& scratch() {
  static const ScratchDir dir("confidence");
  return dir;
}

// A vacuum shot at 30 deg (the book's default gravity 9.8 m/s^2, no drag: the closed form).
// Its range R = v^2 sin(2 theta) / g, with v ~ normal(v0, sd): E[R] = R0 (1 + sd^2 / v0^2)
// exactly, and R increases with v, so its median is R0 = R(v0) exactly.
constexpr double kV0 = 50.0, kSd = 0.5, kGravity = 9.8;
constexpr double kDegree = 3.14159265358979323846 / 180.0;

std::string vacuum_scenario() {
  return scratch().write("vacuum.json", R"({"name":"vacuum","launch":{"speed":50,"angle":30}})");
}

// P(K <= k) for K ~ Binomial(n, p), summed directly (not the code under test).
double binomial_cdf_sum(int k, int n, double p) {
  double sum = 0.0;
  for (int i = 0; i <= k; ++i) {
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + i * std::log(p) +
                    (n - i) * std::log1p(-p));
  }
  return sum;
}

// The counts of hits K in n repetitions of an interval of coverage p that a correct interval
// gives with probability >= 99 % (0.5 % left out on each side): the test's tolerance.
std::pair<int, int> binomial_band(int n, double p) {
  int lo = 0, hi = n;
  while (binomial_cdf_sum(lo, n, p) <= 0.005) ++lo;  // P(K < lo) <= 0.5 %
  while (hi > 0 && 1.0 - binomial_cdf_sum(hi - 1, n, p) <= 0.005) --hi;  // P(K > hi) <= 0.5 %
  return {lo, hi};
}

TEST(ConfidenceCliTest, IntervalsCoverTheTrueValueAsOftenAsTheySay) {
  const std::string file = vacuum_scenario();
  const double r0 = kV0 * kV0 * std::sin(60.0 * kDegree) / kGravity;
  const double true_mean = r0 * (1.0 + kSd * kSd / (kV0 * kV0));
  const double true_median = r0;
  constexpr int kRepetitions = 200;
  int mean_in = 0, median_in = 0;
  for (int seed = 1; seed <= kRepetitions; ++seed) {
    const RunResult r = run_traj({"montecarlo", file, "--samples", "500", "--seed", std::to_string(seed),
                                  "--vary-normal", "launch.speed=50,0.5"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const json range = json::parse(r.out)["range"];
    mean_in += range["mean_lo"].get<double>() <= true_mean && true_mean <= range["mean_hi"].get<double>();
    median_in += range["p50_lo"].get<double>() <= true_median && true_median <= range["p50_hi"].get<double>();
  }
  // The t interval's coverage is 0.95 for normal values (the range is near normal: sd/v0 = 1 %);
  // the order-statistic interval's is exactly F(272) - F(227) = 0.95594 for 500 values
  // (Binomial(500, 0.5)), whatever the distribution.
  const auto [mean_lo, mean_hi] = binomial_band(kRepetitions, 0.95);
  const auto [median_lo, median_hi] = binomial_band(kRepetitions, 0.95594);
  EXPECT_GE(mean_in, mean_lo);
  EXPECT_LE(mean_in, mean_hi);
  EXPECT_GE(median_in, median_lo);
  EXPECT_LE(median_in, median_hi);
  // Printed for the record (the issue's 93-97 % band is 186 to 194 of 200).
  std::printf("coverage of 200: mean %d (band %d-%d), p50 %d (band %d-%d)\n", mean_in, mean_lo, mean_hi, median_in,
              median_lo, median_hi);
}

TEST(ConfidenceCliTest, ShardsMergeToTheSingleRunsIntervals) {
  const std::string file = vacuum_scenario();
  const std::vector<std::string> run = {"montecarlo", file, "--samples", "999", "--seed", "4", "--vary-normal",
                                        "launch.speed=50,0.5", "--vary-uniform", "launch.angle=29,31",
                                        "--confidence", "0.9"};
  const RunResult single = run_traj(run);
  ASSERT_EQ(single.rc, 0) << single.err;
  std::vector<std::string> merge = {"montecarlo", "--confidence", "0.9", "--merge"};
  for (int k = 0; k < 3; ++k) {
    std::vector<std::string> a = run;
    const std::string out = scratch().file(std::to_string(k) + ".jsonl");
    a.insert(a.end(), {"--shard", std::to_string(k) + "/3", "--samples-out", out});
    ASSERT_EQ(run_traj(a).rc, 0);
    merge.push_back(out);
  }
  const RunResult merged = run_traj(merge);
  ASSERT_EQ(merged.rc, 0) << merged.err;
  const json s = json::parse(single.out), m = json::parse(merged.out);
  EXPECT_EQ(m["confidence"], 0.9);
  for (const char* stat : {"range", "apex", "time_of_flight", "dispersion"}) {
    EXPECT_EQ(m[stat], s[stat]) << stat;  // every figure and interval, exactly
  }
}

TEST(ConfidenceCliTest, ASeedGivesTheSameIntervalsWithAnyJobs) {
  const std::string file = vacuum_scenario();
  const RunResult a = run_traj({"montecarlo", file, "--samples", "3000", "--seed", "9", "-j1", "--vary-normal",
                                "launch.speed=50,0.5"});
  const RunResult b = run_traj({"montecarlo", file, "--samples", "3000", "--seed", "9", "-j2", "--vary-normal",
                                "launch.speed=50,0.5"});
  ASSERT_EQ(a.rc, 0);
  EXPECT_EQ(a.out, b.out);
}

TEST(ConfidenceCliTest, HigherConfidenceIsWider) {
  const std::string file = vacuum_scenario();
  const auto width = [&](const char* c, const char* lo, const char* hi) {
    const RunResult r = run_traj({"montecarlo", file, "--samples", "400", "--vary-normal", "launch.speed=50,0.5",
                                  "--confidence", c});
    EXPECT_EQ(r.rc, 0) << r.err;
    const json range = json::parse(r.out)["range"];
    return range[hi].get<double>() - range[lo].get<double>();
  };
  EXPECT_LT(width("0.8", "mean_lo", "mean_hi"), width("0.99", "mean_lo", "mean_hi"));
  EXPECT_LT(width("0.8", "stddev_lo", "stddev_hi"), width("0.99", "stddev_lo", "stddev_hi"));
  EXPECT_LT(width("0.8", "p95_lo", "p95_hi"), width("0.99", "p95_lo", "p95_hi"));
}

TEST(ConfidenceCliTest, TooFewSamplesLeaveAnEndNull) {
  // 20 samples cannot bound p05 from below at 95 % (P(no value below it) = 0.36): null, not a number.
  const RunResult r = run_traj({"montecarlo", vacuum_scenario(), "--samples", "20", "--vary-normal",
                                "launch.speed=50,0.5"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json range = json::parse(r.out)["range"];
  EXPECT_TRUE(range["p05_lo"].is_null());
  EXPECT_TRUE(range["p05_hi"].is_number());
  EXPECT_TRUE(range["p95_hi"].is_null());
}

TEST(ConfidenceCliTest, ConfidenceOutsideZeroToOneIsUsage) {
  for (const char* c : {"0", "1", "95", "-0.5", "nan"}) {
    const RunResult r = run_traj({"montecarlo", vacuum_scenario(), "--samples", "10", "--vary-normal",
                                  "launch.speed=50,0.5", "--confidence", c});
    EXPECT_EQ(r.rc, 2) << c;
    EXPECT_TRUE(r.out.empty()) << c;
    EXPECT_NE(r.err.find("--confidence"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  }
}

}  // namespace
}  // namespace traj::test
