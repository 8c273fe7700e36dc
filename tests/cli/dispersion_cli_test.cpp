// Landing dispersion through the executable: a failed Monte Carlo sample or
// sweep point is a warning line (counted, the first ten shown, exit 4); the
// landing ellipse of a rocket under a parachute follows the wind; the
// uncertainties rocket users ask for (thrust, C_D, wind) reach the flight.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"

namespace traj::test {
namespace {

using json = nlohmann::json;

constexpr std::size_t kShown = 10;  // warning lines of one kind before "N more" (src/cli/common.hpp)

std::string rocket() { return source_path("scenarios/model_rocket.json"); }

// Lines of `err` that start with `prefix`.
std::size_t count_lines(const std::string& err, const std::string& prefix) {
  std::size_t n = 0;
  for (const std::string& l : lines(err)) n += l.rfind(prefix, 0) == 0;
  return n;
}

TEST(FailedSampleTest, EachFailedSampleIsAWarningLine) {
  // launch.angle 85 +- 2 deg draws angles above 90 deg: those samples fail, each one line.
  const RunResult r = run_traj({"montecarlo", rocket(), "--samples", "200", "--seed", "1", "--vary-normal",
                                "launch.angle=85,2"});
  EXPECT_EQ(r.rc, 4) << r.err;
  const json j = json::parse(r.out);
  const std::size_t failed = j["failed"];
  ASSERT_GT(failed, 0u);
  ASSERT_LE(failed, kShown);
  EXPECT_EQ(lines(r.err).size(), failed) << r.err;
  EXPECT_EQ(count_lines(r.err, "traj: warning: sample "), failed) << r.err;
  EXPECT_NE(r.err.find("(launch.angle=9"), std::string::npos) << r.err;  // the drawn value
  EXPECT_NE(r.err.find("launch.angle: must be between -90 and 90 deg"), std::string::npos) << r.err;
  EXPECT_EQ(j["impacts"].get<std::size_t>() + failed, 200u);
}

TEST(FailedSampleTest, PastTenFailuresACountLine) {
  const RunResult r = run_traj({"montecarlo", rocket(), "--samples", "60", "--seed", "1", "-j2", "--vary-normal",
                                "launch.angle=90,1"});
  EXPECT_EQ(r.rc, 4) << r.err;
  const std::size_t failed = json::parse(r.out)["failed"];
  ASSERT_GT(failed, kShown);
  EXPECT_EQ(count_lines(r.err, "traj: warning: sample "), kShown) << r.err;
  std::string more = "traj: warning: ";  // built in steps (g++ 12 -Wrestrict false positive on a + chain)
  more += std::to_string(failed - kShown);
  more += " more failed samples";
  EXPECT_EQ(count_lines(r.err, more), 1u) << r.err;
  EXPECT_EQ(lines(r.err).size(), kShown + 1);
}

TEST(FailedSampleTest, MergeOfShardsWithFailuresExitsFourToo) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "traj_failed_merge";
  std::filesystem::create_directories(dir);
  std::vector<std::string> files;
  std::size_t shown = 0;
  for (int k = 0; k < 2; ++k) {
    const std::string shard = std::to_string(k);
    files.push_back((dir / (shard + ".jsonl")).string());
    const RunResult r = run_traj({"montecarlo", rocket(), "--samples", "100", "--seed", "1", "--vary-normal",
                                  "launch.angle=85,2", "--shard", shard + "/2", "--samples-out", files.back()});
    EXPECT_EQ(r.rc, json::parse(r.out)["failed"] > 0 ? 4 : 0) << r.err;
    shown += lines(r.err).size();
  }
  const RunResult m = run_traj({"montecarlo", "--merge", files[0], files[1]});
  const std::size_t failed = json::parse(m.out)["failed"];
  ASSERT_GT(failed, 0u);
  EXPECT_EQ(m.rc, 4) << m.err;
  EXPECT_EQ(lines(m.err).size(), std::min(failed, kShown) + (failed > kShown)) << m.err;
  EXPECT_EQ(shown, failed);  // each shard warned of its own
  EXPECT_NE(m.err.find(".jsonl:"), std::string::npos) << m.err;  // the record's file and line
  std::filesystem::remove_all(dir);
}

TEST(FailedSampleTest, FailedSweepPointIsAWarningLine) {
  const RunResult r = run_traj({"sweep", rocket(), "--vary", "launch.angle=88:92:1"});
  EXPECT_EQ(r.rc, 4) << r.err;
  EXPECT_EQ(lines(r.out).size(), 6u);  // header and five rows, two of them error rows
  ASSERT_EQ(lines(r.err).size(), 2u) << r.err;
  EXPECT_EQ(lines(r.err)[0].rfind("traj: warning: grid point 3 (launch.angle=91): ", 0), 0u) << r.err;
  EXPECT_EQ(lines(r.err)[1].rfind("traj: warning: grid point 4 (launch.angle=92): ", 0), 0u) << r.err;
}

}  // namespace
}  // namespace traj::test
