// montecarlo --sensitivity: Saltelli's design through the executable. On a near-linear vacuum
// shot the first-order indices of speed and angle are the linearised variance shares, within
// the reported intervals, and the total indices equal them; the runs are N (k + 2).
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
  static const ScratchDir dir("sensitivity");
  return dir;
}

constexpr double kPi = 3.14159265358979323846;

std::string vacuum_scenario() {
  return scratch().write("vacuum.json", R"({"name":"vacuum","launch":{"speed":50,"angle":30}})");
}

const json* find(const json& list, const std::string& output, const std::string& input) {
  for (const json& r : list)
    if (r["output"] == output && r["input"] == input) return &r;
  return nullptr;
}

TEST(SensitivityCliTest, NearLinearVacuumShotHasTheLinearisedShares) {
  // R = v^2 sin(2 theta) / g: dR/dv sd_v = 2 v sin(2 theta) / g * 0.5, dR/dtheta sd_theta
  // = 2 v^2 cos(2 theta) / g * (1 deg); the shares are their squares over the sum.
  const double v = 50.0, th = kPi / 6.0, g = 9.8;
  const double a = 2.0 * v * std::sin(2.0 * th) / g * 0.5, b = 2.0 * v * v * std::cos(2.0 * th) / g * (kPi / 180.0);
  const double share_speed = a * a / (a * a + b * b), share_angle = b * b / (a * a + b * b);
  // Four intervals checked at once: each at 99 %.
  const RunResult r = run_traj({"montecarlo", vacuum_scenario(), "--samples", "20000", "--seed", "1",
                                "--sensitivity", "--confidence", "0.99", "--vary-normal", "launch.speed=50,0.5",
                                "--vary-normal", "launch.angle=30,1"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["samples"], 20000u);
  EXPECT_EQ(j["runs"], 80000u);  // N (k + 2)
  for (const auto& [input, share] : {std::pair{"launch.speed", share_speed}, std::pair{"launch.angle", share_angle}}) {
    const json* s = find(j["sensitivity"], "range", input);
    ASSERT_NE(s, nullptr) << input;
    EXPECT_LE((*s)["first_lo"].get<double>(), share) << input;
    EXPECT_GE((*s)["first_hi"].get<double>(), share) << input;
    EXPECT_LE((*s)["total_lo"].get<double>(), share) << input;
    EXPECT_GE((*s)["total_hi"].get<double>(), share) << input;
    // No interaction to speak of: each index within the other's interval.
    EXPECT_LE((*s)["first_lo"].get<double>(), (*s)["total"].get<double>()) << input;
    EXPECT_GE((*s)["first_hi"].get<double>(), (*s)["total"].get<double>()) << input;
    EXPECT_LE((*s)["total_lo"].get<double>(), (*s)["first"].get<double>()) << input;
    EXPECT_GE((*s)["total_hi"].get<double>(), (*s)["first"].get<double>()) << input;
  }
  // A figure that does not vary (the shot stays in its plane) has null indices.
  const json* lateral = find(j["sensitivity"], "lateral", "launch.speed");
  ASSERT_NE(lateral, nullptr);
  EXPECT_TRUE((*lateral)["first"].is_null());
}

TEST(SensitivityCliTest, TheSameSeedTheSameIndicesWithAnyJobs) {
  const std::vector<std::string> a = {"montecarlo", vacuum_scenario(), "--samples", "500", "--seed", "2",
                                      "--sensitivity", "--vary-normal", "launch.speed=50,0.5", "--vary-uniform",
                                      "launch.angle=29,31"};
  std::vector<std::string> j1 = a, j2 = a;
  j1.push_back("-j1");
  j2.push_back("-j2");
  const RunResult r1 = run_traj(j1), r2 = run_traj(j2);
  ASSERT_EQ(r1.rc, 0) << r1.err;
  EXPECT_EQ(r1.out, r2.out);
}

TEST(SensitivityCliTest, RefusedWithoutInputsOrWithOtherModes) {
  const struct {
    std::vector<std::string> extra;
    std::string message;
  } cases[] = {
      {{}, "traj: --sensitivity: give the inputs to vary"},
      {{"--vary-normal", "launch.speed=50,0.5", "--shard", "0/2"}, "traj: --sensitivity does not take --shard"},
      {{"--vary-normal", "launch.speed=50,0.5", "--until", "range.mean=1"}, "traj: --sensitivity does not take --until"},
      {{"--vary-normal", "launch.speed=50,0.5", "--hit", "ground.circle=1"}, "traj: --sensitivity does not take --hit"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> a = {"montecarlo", vacuum_scenario(), "--samples", "10", "--sensitivity"};
    a.insert(a.end(), c.extra.begin(), c.extra.end());
    const RunResult r = run_traj(a);
    EXPECT_EQ(r.rc, 2) << c.message;
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << r.err;
  }
}

}  // namespace
}  // namespace traj::test
