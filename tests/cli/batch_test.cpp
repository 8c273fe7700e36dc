// Many trajectories through the executable: batches and JSON Lines streams,
// sweeps, firing solutions and Monte Carlo runs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "run_traj.hpp"

namespace traj::test {
namespace {

constexpr double kRangeTol = 1e-9;  // m, the same scenario by another route
constexpr double kAngleTolDeg = 1e-5;

// The number after "key": in a JSON line (NaN when absent).
// Concatenation without "literal" + std::string (g++ 12 -Wrestrict false positive).
std::string cat(std::string a, const std::string& b, const std::string& c = "") {
  a += b;
  a += c;
  return a;
}

std::string shot(double speed, double angle, const std::string& name) {
  return "{\"name\":\"" + name + "\",\"launch\":{\"speed\":" + std::to_string(speed) +
         ",\"angle\":" + std::to_string(angle) + "}}\n";
}

const std::string kGolf =
    R"({"name":"golf","body":{"mass":0.0459,"diameter":0.0427},"drag":{"cd":0.25},"launch":{"speed":70,"angle":12},"wind":[0,0,3]})";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

TEST(BatchTest, OrderAndErrorIsolationInJsonLines) {
  std::string in;
  for (int i = 0; i < 7; ++i) in += i == 3 ? "{\"launch\":{\"speed\":-1}}\n" : shot(10 + i, 45, cat("s", std::to_string(i)));
  const RunResult r = run_traj({"summary", "-j2", "-"}, in);
  EXPECT_EQ(r.rc, 4) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    if (i == 3) {
      EXPECT_EQ(ls[i].rfind("{\"index\":3,\"source\":\"-\",\"line\":4,\"status\":\"error\"", 0), 0u) << ls[i];
      EXPECT_NE(ls[i].find("-:4: launch.speed: must be >= 0, got -1 m/s"), std::string::npos) << ls[i];
    } else {
      EXPECT_EQ(ls[i].rfind(cat("{\"name\":\"s", std::to_string(i), "\""), 0), 0u) << ls[i];
      const double v = 10 + i;
      EXPECT_NEAR(field(ls[i], "range"), v * v / 9.8, kRangeTol);
    }
  }
}

TEST(BatchTest, JsonLinesInSameCountOutAndSameOnAnyJobs) {
  std::string in;
  for (int i = 0; i < 300; ++i) in += i % 2 ? shot(20 + 0.1 * i, 30, "v") : kGolf + "\n";
  const RunResult one = run_traj({"summary", "-j1", "-"}, in);
  const RunResult two = run_traj({"summary", "-j2", "-"}, in);
  ASSERT_EQ(one.rc, 0) << one.err;
  ASSERT_EQ(two.rc, 0) << two.err;
  EXPECT_EQ(lines(one.out).size(), 300u);
  EXPECT_EQ(one.out, two.out);  // same records, same order, whatever the thread count
}

TEST(BatchTest, CsvOneRowPerScenarioAndErrorRows) {
  const std::string in = shot(10, 45, "a") + "{\"launch\":{\"speed\":\"fast\"}}\n" + shot(20, 45, "c");
  const RunResult r = run_traj({"summary", "--format", "csv", "-"}, in);
  EXPECT_EQ(r.rc, 4);
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 4u);
  EXPECT_EQ(ls[0].rfind("name,status,", 0), 0u);
  EXPECT_EQ(ls[1].rfind("a,impact,", 0), 0u);
  EXPECT_NE(ls[2].find("launch.speed"), std::string::npos);
  EXPECT_NE(ls[2].find(",error,"), std::string::npos);
  EXPECT_EQ(ls[3].rfind("c,impact,", 0), 0u);
  // The error row has the header's column count (the quoted message is the first field).
  const auto commas = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  EXPECT_EQ(ls[2].front(), '"');
  EXPECT_EQ(commas(ls[2].substr(ls[2].rfind("\",error,"))), commas(ls[0]));
}

TEST(BatchTest, ArrayFileErrorsNameTheElement) {
  const RunResult r =
      run_traj({"summary", "-"}, R"([{"launch":{"speed":10}},{"launch":{"speed":[1]}},{"launch":{"speed":20}}])");
  EXPECT_EQ(r.rc, 4);
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 3u);
  EXPECT_NE(ls[1].find("[1].launch.speed: expected a number"), std::string::npos) << ls[1];
  EXPECT_NE(ls[2].find("\"name\":\"scenario3\""), std::string::npos);
}

TEST(BatchTest, SeveralFilesWithABadOneIsABatch) {
  const std::string bad = write_temp("traj_batch_bad.json", "{\"launch\":{\"speed\":-2}}\n");
  const RunResult r = run_traj({"summary", source_path("scenarios/same_level_si.json"), bad});
  EXPECT_EQ(r.rc, 4);
  ASSERT_EQ(lines(r.out).size(), 2u);
  EXPECT_NE(lines(r.out)[1].find("\"source\":\"" + bad + "\""), std::string::npos);
  std::filesystem::remove(bad);
}

TEST(BatchTest, SingleBadScenarioKeepsExit2AndNoOutput) {
  const RunResult r = run_traj({"summary", "-"}, "{\"launch\":{\"speed\":-1}}\n");
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(lines(r.err).size(), 1u);
  EXPECT_NE(r.err.find("launch.speed: must be >= 0"), std::string::npos) << r.err;
}

TEST(SweepTest, GridShapeAndLeadingColumns) {
  const RunResult r = run_traj({"sweep", "--set", "launch.speed=20", "--vary", "launch.angle=10:30:10", "--vary",
                                "launch.speed=10,20"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 1u + 3u * 2u);
  EXPECT_EQ(ls[0].rfind("launch.angle,launch.speed,name,status,", 0), 0u);
  EXPECT_EQ(ls[1].rfind("10,10,", 0), 0u);  // the last --vary changes fastest
  EXPECT_EQ(ls[2].rfind("10,20,", 0), 0u);
  EXPECT_EQ(ls[6].rfind("30,20,", 0), 0u);
}

TEST(SweepTest, DecimalStepsGiveDecimalValues) {
  const RunResult r = run_traj({"sweep", "--set", "launch.speed=10", "--vary", "launch.angle=0:1:0.1"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 12u);  // header + 0, 0.1, ..., 1 (inclusive)
  EXPECT_EQ(ls[4].rfind("0.3,", 0), 0u) << ls[4];
  EXPECT_EQ(ls[11].rfind("1,", 0), 0u) << ls[11];
}

TEST(SweepTest, AngleSweepPeaksAt45InVacuum) {
  const RunResult r = run_traj({"sweep", "--set", "launch.speed=50", "--vary", "launch.angle=5:85:1", "--format", "json"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 81u);
  double best = 0, best_angle = 0;
  for (const std::string& l : ls) {
    const double range = field(l, "range");
    if (range > best) {
      best = range;
      best_angle = field(l, "launch.angle");
    }
  }
  EXPECT_EQ(best_angle, 45.0);
  EXPECT_NEAR(best, 50.0 * 50.0 / 9.8, kRangeTol);
}

TEST(SweepTest, DirectSettersAgreeWithReparsing) {
  // launch.angle and wind.2 are set on the problem; atmosphere.density re-parses.
  const std::string sc = write_temp("traj_sweep_golf.json", kGolf);
  const RunResult fast = run_traj({"sweep", sc, "--vary", "launch.angle=20", "--vary", "wind.2=-4", "--format", "json"});
  const RunResult slow = run_traj({"summary", sc, "--set", "launch.angle=20", "--set", "wind.2=-4"});
  const RunResult other = run_traj({"sweep", sc, "--vary", "atmosphere.density=1.0,1.225", "--format", "json"});
  ASSERT_EQ(fast.rc, 0) << fast.err;
  ASSERT_EQ(slow.rc, 0) << slow.err;
  ASSERT_EQ(other.rc, 0) << other.err;
  EXPECT_NEAR(field(fast.out, "range"), field(slow.out, "range"), kRangeTol);
  EXPECT_NEAR(field(fast.out, "z", fast.out.find("\"impact\"")), field(slow.out, "z", slow.out.find("\"impact\"")),
              kRangeTol);
  const auto ls = lines(other.out);
  ASSERT_EQ(ls.size(), 2u);
  EXPECT_GT(field(ls[0], "range"), field(ls[1], "range"));  // thinner air, longer carry
  std::filesystem::remove(sc);
}

TEST(SweepTest, BadPointIsAnErrorRow) {
  const RunResult r = run_traj({"sweep", "--set", "launch.speed=10", "--vary", "launch.speed=-5,5"});
  EXPECT_EQ(r.rc, 4);
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 3u);
  EXPECT_EQ(ls[1].rfind("-5,", 0), 0u);
  EXPECT_NE(ls[1].find("launch.speed: must be >= 0, got -5 m/s"), std::string::npos) << ls[1];
  EXPECT_NE(ls[2].find(",impact,"), std::string::npos);
}

TEST(SweepTest, BadSpecIsExit2) {
  const RunResult r = run_traj({"sweep", "--set", "launch.speed=10", "--vary", "launch.angle=5:1:1"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("--vary launch.angle=5:1:1"), std::string::npos) << r.err;
}

TEST(AimCliTest, LowAndHighArcHitTheTarget) {
  const RunResult r = run_traj({"aim", "--set", "launch.speed=50", "--target", "200"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"status\":\"hit\""), std::string::npos);
  const std::size_t low = r.out.find("\"arc\":\"low\""), high = r.out.find("\"arc\":\"high\"");
  ASSERT_NE(low, std::string::npos);
  ASSERT_NE(high, std::string::npos);
  // tan(theta) = (v^2 -+ sqrt(v^4 - g^2 x^2)) / (g x)
  const double v = 50, g = 9.8, x = 200, d = std::sqrt(v * v * v * v - g * g * x * x);
  EXPECT_NEAR(field(r.out, "angle_deg", low), std::atan((v * v - d) / (g * x)) * 180 / M_PI, kAngleTolDeg);
  EXPECT_NEAR(field(r.out, "angle_deg", high), std::atan((v * v + d) / (g * x)) * 180 / M_PI, kAngleTolDeg);
  EXPECT_LE(field(r.out, "miss", low), 1e-6);
  EXPECT_LE(field(r.out, "miss", high), 1e-6);
}

TEST(AimCliTest, TargetBehindTheLauncherIsHitFacingIt) {
  const RunResult r = run_traj({"aim", "--set", "launch.speed=50", "--target", "-100"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NEAR(std::fabs(field(r.out, "azimuth_deg")), 180.0, kAngleTolDeg);
  EXPECT_NEAR(field(r.out, "x", r.out.find("\"impact\"")), -100.0, 1e-6);
}

TEST(AimCliTest, TargetTakesUnits) {
  const RunResult a = run_traj({"aim", "--set", "launch.speed=50", "--target", "200 m"});
  const RunResult b = run_traj({"aim", "--set", "launch.speed=50", "--target", "200"});
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const RunResult ft = run_traj({"aim", "--set", "launch.speed=50", "--target", "656.168 ft"});
  ASSERT_EQ(ft.rc, 0) << ft.err;
  EXPECT_NEAR(field(ft.out, "angle_deg"), field(a.out, "angle_deg"), 1e-3);
}

TEST(AimCliTest, UnreachableSaysTheMaximumRange) {
  const RunResult r = run_traj({"aim", "--set", "launch.speed=50", "--target", "300"});
  EXPECT_EQ(r.rc, 6);  // no solution: `traj aim ... && fire` is safe
  const std::string why = "unreachable: the target at 300.0 m is beyond the maximum range at this speed, 255.1 m at 45.0°";
  EXPECT_EQ(r.err, "traj: aim: " + why + "\n");
  EXPECT_NE(r.out.find("\"status\":\"unreachable\""), std::string::npos);
  EXPECT_NE(r.out.find(why), std::string::npos) << r.out;
}

TEST(AimCliTest, EnglishUnitsAndMaxRange) {
  const RunResult r = run_traj({"aim", "--set", "units=english", "--set", "launch.speed=100", "--max-range"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NEAR(field(r.out, "angle_deg"), 45.0, kAngleTolDeg);
  EXPECT_NEAR(field(r.out, "range"), 100.0 * 100.0 / 32.2, 1e-6);  // ft
}

TEST(AimCliTest, BadTargetIsExit2) {
  const RunResult r = run_traj({"aim", "--set", "launch.speed=50", "--target", "20,x"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("--target 20,x"), std::string::npos);
}

std::vector<std::string> mc_args(const std::string& extra_seed = "7") {
  return {"montecarlo", "--set", "launch.speed=50", "--set", "launch.angle=40", "--set", "wind=[0,0,0]",
          "--set", "drag.cd=0.3", "--set", "body.mass=0.1", "--set", "body.diameter=0.04",
          "--samples", "200", "--seed", extra_seed, "--vary-normal", "launch.speed=50,1.5",
          "--vary-uniform", "wind.2=-3,3"};
}

std::string stats_part(const std::string& out) { return out.substr(out.find("\"samples\":")); }

TEST(MonteCarloTest, ReproducibleForASeed) {
  const RunResult a = run_traj(mc_args());
  const RunResult b = run_traj(mc_args());
  const RunResult c = run_traj(mc_args("8"));
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(stats_part(a.out), stats_part(c.out));
  EXPECT_EQ(field(a.out, "impacts"), 200.0);
  EXPECT_GT(field(a.out, "stddev", a.out.find("\"lateral\"")), 0.0);  // crosswind spreads the drift
  EXPECT_GT(field(a.out, "major", a.out.find("\"dispersion\"")), 0.0);
}

TEST(MonteCarloTest, ShardsMergeToTheSingleRunExactly) {
  const RunResult whole = run_traj(mc_args());
  ASSERT_EQ(whole.rc, 0) << whole.err;
  std::vector<std::string> files;
  for (int k = 0; k < 3; ++k) {
    files.push_back((std::filesystem::temp_directory_path() / cat("traj_mc_shard", std::to_string(k), ".jsonl")).string());
    auto args = mc_args();
    for (const std::string& s : {std::string("--shard"), cat(std::to_string(k), "/3"), std::string("--samples-out"), files.back()})
      args.push_back(s);
    const RunResult r = run_traj(args);
    ASSERT_EQ(r.rc, 0) << r.err;
  }
  std::vector<std::string> margs{"montecarlo", "--merge"};
  for (const std::string& f : files) margs.push_back(f);
  const RunResult merged = run_traj(margs);
  ASSERT_EQ(merged.rc, 0) << merged.err;
  EXPECT_EQ(stats_part(merged.out), stats_part(whole.out));
  for (const std::string& f : files) std::filesystem::remove(f);
}

TEST(MonteCarloTest, ZeroSpreadGivesZeroRangeSpread) {
  const RunResult r = run_traj({"montecarlo", "--set", "launch.speed=30", "--set", "launch.angle=30", "--samples", "50",
                                "--vary-normal", "launch.speed=30,0"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_LE(field(r.out, "stddev", r.out.find("\"range\"")), 1e-12);
  EXPECT_NEAR(field(r.out, "mean", r.out.find("\"range\"")), 30.0 * 30.0 * std::sin(60 * M_PI / 180) / 9.8, 1e-9);
}

TEST(MonteCarloTest, SamplesOutHasOneRecordPerSample) {
  const std::string path = (std::filesystem::temp_directory_path() / "traj_mc_samples.csv").string();
  auto args = mc_args();
  for (const char* s : {"--samples-out", "--samples-format"}) args.push_back(s);
  args.insert(args.end() - 1, path);
  args.push_back("csv");
  const RunResult r = run_traj(args);
  ASSERT_EQ(r.rc, 0) << r.err;
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto ls = lines(text);
  ASSERT_EQ(ls.size(), 201u);
  EXPECT_EQ(ls[0].rfind("sample,units,name,digest,seed,vary,run_samples,shard,launch.speed,wind.2,status,range,lateral,", 0),
            0u);
  std::filesystem::remove(path);
}

// Repeatable options take one value each: a file or '-' after them stays positional.
TEST(BatchTest, RepeatableOptionsTakeOneValue) {
  const RunResult s = run_traj({"summary", "--set", "launch.angle=30", "-"}, shot(10, 45, "x"));
  ASSERT_EQ(s.rc, 0) << s.err;
  EXPECT_NEAR(field(s.out, "range"), 100 * std::sin(60 * M_PI / 180) / 9.8, kRangeTol);
  const std::string sc = write_temp("traj_sweep_positional.json", shot(10, 45, "x"));
  const RunResult w = run_traj({"sweep", "--vary", "launch.angle=10,20", sc});
  EXPECT_EQ(w.rc, 0) << w.err;
  EXPECT_EQ(lines(w.out).size(), 3u);
  std::filesystem::remove(sc);
}

}  // namespace
}  // namespace traj::test
