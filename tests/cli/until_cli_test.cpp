// montecarlo --until: blocks of 1000 samples until every named interval is narrower than
// asked, or --samples (the maximum) is reached (a warning line, exit 5); the stop is the same
// for a seed with any -j, and the statistics are those of a plain run of that many samples.
#include <gtest/gtest.h>

#include <filesystem>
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
  static const ScratchDir dir("until");
  return dir;
}

constexpr std::uint64_t kBlock = 1000;  // kUntilBlock (src/cli/cmd_montecarlo.cpp)

std::vector<std::string> golf(const std::string& samples, std::vector<std::string> more) {
  std::vector<std::string> a = {"montecarlo", source_path("scenarios/golf_dop853.json"), "--samples", samples,
                                "--seed", "1", "--vary-normal", "launch.speed=70,1.5", "--vary-normal",
                                "launch.angle=12,0.5"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

TEST(UntilCliTest, StopsWithTheIntervalsNarrowerThanAsked) {
  const RunResult r = run_traj(golf("100000", {"--until", "range.p50=0.2 m", "--until", "range.stddev=0.1"}));
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const json j = json::parse(r.out);
  const std::uint64_t n = j["samples"];
  EXPECT_LT(n, 100000u);          // fewer than the maximum
  EXPECT_EQ(n % kBlock, 0u);      // at a block's end
  EXPECT_EQ(j["run_samples"], n);
  EXPECT_EQ(j["max_samples"], 100000u);
  const json& range = j["range"];
  EXPECT_LE(0.5 * (range["p50_hi"].get<double>() - range["p50_lo"].get<double>()), 0.2);
  EXPECT_LE(0.5 * (range["stddev_hi"].get<double>() - range["stddev_lo"].get<double>()), 0.1);
}

TEST(UntilCliTest, TheStopIsTheSameForASeedAndIsAPlainRunOfThatCount) {
  const RunResult a = run_traj(golf("100000", {"--until", "range.mean=0.15", "-j1"}));
  const RunResult b = run_traj(golf("100000", {"--until", "range.mean=0.15", "-j2"}));
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const std::uint64_t n = json::parse(a.out)["samples"];
  const RunResult plain = run_traj(golf(std::to_string(n), {}));
  ASSERT_EQ(plain.rc, 0);
  std::string expected = plain.out;  // the plain run's line but for max_samples
  expected.insert(expected.find("\"samples\""), "\"max_samples\":100000,");
  EXPECT_EQ(a.out, expected);
}

TEST(UntilCliTest, ItsSamplesFileMergesAsARunOfThatCount) {
  const std::string f = scratch().file("samples.jsonl");
  const RunResult r = run_traj(golf("100000", {"--until", "range.mean=0.2", "--samples-out", f}));
  ASSERT_EQ(r.rc, 0) << r.err;
  const RunResult m = run_traj({"montecarlo", "--merge", f});
  ASSERT_EQ(m.rc, 0) << m.err;
  const json a = json::parse(r.out), b = json::parse(m.out);
  EXPECT_EQ(b["run_samples"], a["samples"]);
  EXPECT_EQ(b["range"], a["range"]);
}

TEST(UntilCliTest, MaximumReachedIsAWarningAndExitFive) {
  const RunResult r = run_traj(golf("3000", {"--until", "range.mean=0.01 m"}));
  EXPECT_EQ(r.rc, 5);
  EXPECT_EQ(json::parse(r.out)["samples"], 3000u);  // the statistics of the maximum, printed
  ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("traj: warning: --until range.mean=0.01 m: the half-width is 0.", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("after the maximum 3000 samples (--samples), not <= 0.01 m"), std::string::npos) << r.err;
}

TEST(UntilCliTest, UnitsOfTheFigure) {
  // A quantity in any length unit: 1 ft is 0.3048 m (a bare number is in the scenario's m).
  const RunResult m = run_traj(golf("100000", {"--until", "range.mean=0.3048 m"}));
  const RunResult ft = run_traj(golf("100000", {"--until", "range.mean=1 ft"}));
  ASSERT_EQ(m.rc, 0) << m.err;
  EXPECT_EQ(m.out, ft.out);
}

TEST(UntilCliTest, RefusedWithAShardAMergeOrABadRule) {
  const struct {
    std::vector<std::string> extra;
    std::string message;
  } cases[] = {
      {{"--until", "range.p50=1", "--shard", "0/2"}, "traj: --until with --shard: a shard cannot tell"},
      {{"--until", "range.foo=1"}, "traj: --until range.foo=1: unknown statistic \"foo\""},
      {{"--until", "drift.p50=1"}, "traj: --until drift.p50=1: unknown figure \"drift\""},
      {{"--until", "range.p50=1 s"}, "traj: --until range.p50=1 s: unit \"s\" is a time"},
      {{"--until", "range.p50=-1"}, "traj: --until range.p50=-1: the half-width must be a number > 0"},
      {{"--until", "range.p50"}, "traj: --until range.p50: expected FIGURE.STAT=HALFWIDTH"},
  };
  for (const auto& c : cases) {
    const RunResult r = run_traj(golf("3000", c.extra));
    EXPECT_EQ(r.rc, 2) << c.message;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << r.err;
  }
  const RunResult m = run_traj({"montecarlo", "--until", "range.p50=1", "--merge", "x.jsonl"});
  EXPECT_EQ(m.rc, 2);
  EXPECT_EQ(m.err.rfind("traj: --until stops a run: it does not apply to --merge", 0), 0u) << m.err;
}

}  // namespace
}  // namespace traj::test
