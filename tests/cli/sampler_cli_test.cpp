// montecarlo --sampler lhs: a Latin hypercube over the whole --samples. Its mean agrees with
// the independent draws' within their interval and is closer to the closed-form mean; its
// shards merge to the single run; it refuses what would break its strata. --sampler sobol:
// scrambled Sobol' points, the same checks against the hypercube and the independent draws.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"
#include "scratch_dir.hpp"
#include "shards.hpp"

namespace traj::test {
namespace {

using json = nlohmann::json;

// This binary's files (one directory a process: ctest runs each test in its own).
const ScratchDir& scratch() {
  static const ScratchDir dir("sampler");
  return dir;
}

std::string vacuum_scenario() {
  return scratch().write("vacuum.json", R"({"name":"vacuum","launch":{"speed":50,"angle":30}})");
}

json range_of(const std::string& sampler, int seed, const std::string& samples) {
  const RunResult r = run_traj({"montecarlo", vacuum_scenario(), "--samples", samples, "--seed", std::to_string(seed),
                                "--sampler", sampler, "--vary-normal", "launch.speed=50,0.5"});
  EXPECT_EQ(r.rc, 0) << r.err;
  return json::parse(r.out)["range"];
}

TEST(SamplerCliTest, LatinHypercubeMeanIsCloserToTheClosedForm) {
  // E[R] = R0 (1 + sd^2 / v0^2), R0 = v0^2 sin(60 deg) / g (g = 9.8, the book's).
  const double truth = 2500.0 * std::sin(3.14159265358979323846 / 3.0) / 9.8 * (1.0 + 0.25 / 2500.0);
  double random2 = 0.0, lhs2 = 0.0;
  int inside = 0;
  constexpr int kSeeds = 20;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const json a = range_of("random", seed, "200"), b = range_of("lhs", seed, "200");
    random2 += std::pow(a["mean"].get<double>() - truth, 2);
    lhs2 += std::pow(b["mean"].get<double>() - truth, 2);
    // The same mean: within the independent draws' 95 % interval (counted below).
    inside += a["mean_lo"].get<double>() <= b["mean"].get<double>() && b["mean"].get<double>() <= a["mean_hi"].get<double>();
  }
  const double random_rms = std::sqrt(random2 / kSeeds), lhs_rms = std::sqrt(lhs2 / kSeeds);
  std::printf("rms error of the mean over %d seeds, 200 samples: random %.4g m, lhs %.4g m\n", kSeeds, random_rms,
              lhs_rms);
  EXPECT_LT(lhs_rms, random_rms / 10.0);  // measured: 0.36 m and 0.008 m
  // The hypercube's mean is near the truth, so a correct 95 % interval holds it about 19 times in
  // 20; fewer than 16 has probability 0.26 % (Binomial(20, 0.95)).
  EXPECT_GE(inside, 16);
  std::printf("the lhs mean in the random run's interval: %d of %d\n", inside, kSeeds);
}

TEST(SamplerCliTest, EachStratumOnce) {
  // 100 samples of a uniform speed in [49, 51]: one in each 0.02 m/s stratum.
  const std::string f = scratch().file("strata.jsonl");
  const RunResult r = run_traj({"montecarlo", vacuum_scenario(), "--samples", "100", "--sampler", "lhs",
                                "--vary-uniform", "launch.speed=49,51", "--samples-out", f});
  ASSERT_EQ(r.rc, 0) << r.err;
  std::vector<int> hits(100, 0);
  std::ifstream in(f);
  for (std::string line; std::getline(in, line);) {
    const double v = json::parse(line)["launch.speed"];
    ++hits[static_cast<std::size_t>(std::floor((v - 49.0) / 0.02))];
  }
  for (int h : hits) EXPECT_EQ(h, 1);
}

TEST(SamplerCliTest, ShardsMergeToTheSingleRun) {
  const std::vector<std::string> run = {"montecarlo", vacuum_scenario(), "--samples", "300", "--sampler", "lhs",
                                        "--vary-normal", "launch.speed=50,0.5"};
  const RunResult single = run_traj(run);
  ASSERT_EQ(single.rc, 0);
  EXPECT_EQ(json::parse(single.out)["vary"], "lhs:launch.speed~normal(50 0.5)");
  const RunResult m = run_shards_and_merge(run, {"montecarlo", "--merge"}, 2, scratch(), "lhs_shard");
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_EQ(json::parse(m.out)["range"], json::parse(single.out)["range"]);
}

TEST(SamplerCliTest, RefusedWhereTheStrataWouldBreak) {
  for (const char* other : {"--until", "--sensitivity"}) {
    std::vector<std::string> a = {"montecarlo", vacuum_scenario(), "--samples", "100", "--sampler", "lhs",
                                  "--vary-normal", "launch.speed=50,0.5", other};
    if (std::string(other) == "--until") a.push_back("range.mean=1");
    const RunResult r = run_traj(a);
    EXPECT_EQ(r.rc, 2) << other;
    EXPECT_EQ(r.err.rfind(std::string("traj: --sampler lhs does not take ") + other, 0), 0u) << r.err;
  }
  const RunResult r = run_traj({"montecarlo", vacuum_scenario(), "--samples", "10", "--sampler", "halton"});
  EXPECT_EQ(r.rc, 2);
}

json two_inputs(const std::string& sampler, int seed) {
  const RunResult r =
      run_traj({"montecarlo", vacuum_scenario(), "--samples", "256", "--seed", std::to_string(seed), "--sampler",
                sampler, "--vary-normal", "launch.speed=50,0.5", "--vary-normal", "launch.angle=30,1"});
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");  // 256 = 2^8: no warning
  return json::parse(r.out)["range"];
}

TEST(SamplerCliTest, SobolMeanAgreesWithTheHypercubeAndBeatsRandom) {
  // v ~ N(50, 0.5), theta ~ N(30 deg, 1 deg): E[R] = (v0^2 + sd_v^2) sin(2 theta0) exp(-2 sd_theta^2) / g.
  const double sd_theta = 3.14159265358979323846 / 180.0;
  const double truth =
      (2500.0 + 0.25) * std::sin(3.14159265358979323846 / 3.0) * std::exp(-2.0 * sd_theta * sd_theta) / 9.8;
  double random2 = 0.0, lhs2 = 0.0, sobol2 = 0.0;
  constexpr int kSeeds = 20;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const json a = two_inputs("random", seed), b = two_inputs("lhs", seed), c = two_inputs("sobol", seed);
    random2 += std::pow(a["mean"].get<double>() - truth, 2);
    lhs2 += std::pow(b["mean"].get<double>() - truth, 2);
    sobol2 += std::pow(c["mean"].get<double>() - truth, 2);
    // The same mean: each inside the other's 95 % interval. Both are far nearer the truth than
    // the (independent-draw) intervals' half-width, about 0.7 m: no seed may miss.
    EXPECT_LE(b["mean_lo"].get<double>(), c["mean"].get<double>()) << seed;
    EXPECT_LE(c["mean"].get<double>(), b["mean_hi"].get<double>()) << seed;
    EXPECT_LE(c["mean_lo"].get<double>(), b["mean"].get<double>()) << seed;
    EXPECT_LE(b["mean"].get<double>(), c["mean_hi"].get<double>()) << seed;
  }
  const double random_rms = std::sqrt(random2 / kSeeds), lhs_rms = std::sqrt(lhs2 / kSeeds),
               sobol_rms = std::sqrt(sobol2 / kSeeds);
  std::printf("rms error of the mean over %d seeds, 256 samples, two inputs: random %.4g m, lhs %.4g m, "
              "sobol %.4g m\n",
              kSeeds, random_rms, lhs_rms, sobol_rms);
  EXPECT_LT(sobol_rms, random_rms / 10.0);  // measured: random 0.37 m, lhs 0.015 m, sobol 0.0095 m
}

TEST(SamplerCliTest, SobolShardsMergeToTheSingleRun) {
  const std::vector<std::string> run = {"montecarlo",    vacuum_scenario(),    "--samples",
                                        "300",           "--sampler",          "sobol",
                                        "--vary-normal", "launch.speed=50,0.5", "--vary-uniform",
                                        "launch.angle=29,31"};
  const RunResult single = run_traj(run);
  ASSERT_EQ(single.rc, 0) << single.err;
  EXPECT_EQ(single.err, "traj: warning: --sampler sobol --samples 300: not a power of 2, so the points lose part of "
                        "their balance (the mean converges faster at 2^m samples, e.g. 512)\n");
  EXPECT_EQ(json::parse(single.out)["vary"], "sobol:launch.speed~normal(50 0.5);launch.angle~uniform(29 31)");
  const RunResult m = run_shards_and_merge(run, {"montecarlo", "--merge"}, 3, scratch(), "sobol_shard");
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_EQ(json::parse(m.out)["range"], json::parse(single.out)["range"]);
}

TEST(SamplerCliTest, SobolRefusesWhatLhsRefusesAndMoreThan64Inputs) {
  for (const char* other : {"--until", "--sensitivity"}) {
    std::vector<std::string> a = {"montecarlo", vacuum_scenario(), "--samples", "100", "--sampler", "sobol",
                                  "--vary-normal", "launch.speed=50,0.5", other};
    if (std::string(other) == "--until") a.push_back("range.mean=1");
    const RunResult r = run_traj(a);
    EXPECT_EQ(r.rc, 2) << other;
    EXPECT_EQ(r.err.rfind(std::string("traj: --sampler sobol does not take ") + other, 0), 0u) << r.err;
  }
  std::vector<std::string> a = {"montecarlo", vacuum_scenario(), "--samples", "100", "--sampler", "sobol"};
  for (int k = 0; k < 65; ++k) a.insert(a.end(), {"--vary-normal", "launch.speed=50,0.5"});
  const RunResult r = run_traj(a);
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.err.rfind("traj: --sampler sobol: 65 varied inputs, more than the 64 dimensions", 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace traj::test
