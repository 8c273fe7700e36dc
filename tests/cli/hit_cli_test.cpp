// montecarlo --hit: the fraction of the samples in a zone on the target plane or the ground,
// with its Wilson interval, against a closed-form probability, the samples' own points, and
// the merge of shards.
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
  static const ScratchDir dir("hit");
  return dir;
}

constexpr double kV0 = 50.0, kSd = 0.5, kGravity = 9.8;  // the book's default gravity
constexpr double kPi = 3.14159265358979323846;

std::string vacuum_scenario() {
  return scratch().write("vacuum.json", R"({"name":"vacuum","launch":{"speed":50,"angle":30}})");
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(HitCliTest, OneDimensionalProbabilityWithinTheWilsonInterval) {
  // Vacuum range R = k v^2, k = sin(60 deg) / g; every impact has z = 0, so the ground circle of
  // radius a around (R0, 0) holds the samples with |R - R0| <= a, i.e. v between
  // sqrt((R0 - a) / k) and sqrt((R0 + a) / k): a normal probability in closed form.
  const double k = std::sin(kPi / 3.0) / kGravity, r0 = k * kV0 * kV0, a = 2.0;
  const double p = normal_cdf((std::sqrt((r0 + a) / k) - kV0) / kSd) - normal_cdf((std::sqrt((r0 - a) / k) - kV0) / kSd);
  const std::string zone = "ground.circle=2@" + std::to_string(r0) + ",0";
  const RunResult r = run_traj({"montecarlo", vacuum_scenario(), "--samples", "4000", "--seed", "1",
                                "--vary-normal", "launch.speed=50,0.5", "--hit", zone});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json h = json::parse(r.out)["hits"][0];
  EXPECT_EQ(h["zone"], zone);
  EXPECT_EQ(h["samples"], 4000u);
  EXPECT_DOUBLE_EQ(h["fraction"].get<double>(), h["hits"].get<double>() / 4000.0);
  EXPECT_LE(h["fraction_lo"].get<double>(), p);
  EXPECT_GE(h["fraction_hi"].get<double>(), p);
  // The Wilson interval's half-width at 4000 samples: about 1.96 sqrt(p (1 - p) / n).
  const double half = 0.5 * (h["fraction_hi"].get<double>() - h["fraction_lo"].get<double>());
  EXPECT_NEAR(half, 1.959964 * std::sqrt(p * (1.0 - p) / 4000.0), 0.001);
}

TEST(HitCliTest, APolygonAroundTheSameStripHitsTheSame) {
  const double r0 = std::sin(kPi / 3.0) / kGravity * kV0 * kV0;
  const std::string lo = std::to_string(r0 - 2.0), hi = std::to_string(r0 + 2.0);
  const std::string polygon = "ground.polygon=" + lo + ",-1;" + hi + ",-1;" + hi + ",1;" + lo + ",1";
  const RunResult r = run_traj({"montecarlo", vacuum_scenario(), "--samples", "2000", "--seed", "3",
                                "--vary-normal", "launch.speed=50,0.5", "--hit",
                                "ground.circle=2@" + std::to_string(r0) + ",0", "--hit", polygon});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json h = json::parse(r.out)["hits"];
  ASSERT_EQ(h.size(), 2u);
  EXPECT_GT(h[0]["hits"].get<int>(), 0);
  EXPECT_EQ(h[0]["hits"], h[1]["hits"]);
}

TEST(HitCliTest, ATargetPlateCountsTheSamplesInsideIt) {
  const std::string f = scratch().file("rifle.jsonl");
  const RunResult r = run_traj({"montecarlo", source_path("scenarios/rifle_308_g1.json"), "--samples", "1000",
                                "--seed", "2", "--set", "target.distance=800 yd", "--set", "launch.zero=800 yd",
                                "--set", "wind=[0,0,0]", "--vary-normal", "launch.speed=2650,15",
                                "--vary-normal", "wind.2=0 mph,1 mph", "--hit", "target.circle=5 in", "--hit",
                                "target.rect=6 in,12 in", "--samples-out", f});
  ASSERT_EQ(r.rc, 0) << r.err;
  int circle = 0, rect = 0;
  std::ifstream in(f);
  for (std::string line; std::getline(in, line);) {
    const json s = json::parse(line);
    const double w = s["target_windage"], d = s["target_drop"];  // in
    circle += w * w + d * d <= 25.0;
    rect += std::fabs(w) <= 3.0 && std::fabs(d) <= 6.0;
  }
  const json h = json::parse(r.out)["hits"];
  EXPECT_GT(circle, 0);
  EXPECT_EQ(h[0]["hits"], circle);
  EXPECT_EQ(h[1]["hits"], rect);
}

TEST(HitCliTest, ShardsMergeToTheSingleRunsFractions) {
  const std::vector<std::string> run = {"montecarlo", vacuum_scenario(), "--samples", "900", "--seed", "5",
                                        "--vary-normal", "launch.speed=50,0.5", "--hit", "ground.circle=3@221,0"};
  const RunResult single = run_traj(run);
  ASSERT_EQ(single.rc, 0);
  const RunResult m =
      run_shards_and_merge(run, {"montecarlo", "--hit", "ground.circle=3@221,0", "--merge"}, 2, scratch(), "shard");
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_EQ(json::parse(m.out)["hits"], json::parse(single.out)["hits"]);
}

TEST(HitCliTest, BadZonesAreUsage) {
  const struct {
    std::string zone, message;
  } cases[] = {
      {"plate=5", "traj: --hit plate=5: expected target.circle=R"},
      {"ground.circle=0", "traj: --hit ground.circle=0: the radius must be > 0"},
      {"ground.polygon=0,0;1,1", "traj: --hit ground.polygon=0,0;1,1: a polygon needs at least 3 vertices"},
      {"ground.circle=5 s", "traj: --hit ground.circle=5 s: unit \"s\" is a time"},
      {"target.circle=5 in", "traj: --hit target.circle=5 in: the scenario has no target plane"},
  };
  for (const auto& c : cases) {
    const RunResult r = run_traj({"montecarlo", vacuum_scenario(), "--samples", "10", "--vary-normal",
                                  "launch.speed=50,0.5", "--hit", c.zone});
    EXPECT_EQ(r.rc, 2) << c.zone;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << r.err;
  }
}

}  // namespace
}  // namespace traj::test
