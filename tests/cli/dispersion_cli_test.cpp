// Landing dispersion through the executable: a failed Monte Carlo sample or
// sweep point is a warning line (counted, the first ten shown, exit 4); the
// landing ellipse of a rocket under a parachute follows the wind; the
// uncertainties rocket users ask for (thrust, C_D, wind) reach the flight.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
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

// The summary of `args`, parsed.
json summary(std::vector<std::string> args) {
  args.insert(args.begin(), "summary");
  const RunResult r = run_traj(args);
  EXPECT_EQ(r.rc, 0) << r.err;
  return r.rc == 0 ? json::parse(r.out) : json::object();
}

// The dual-deploy flight: the drogue opens at the apogee, the main at 150 m on the way
// down, and the rocket lands at the terminal speed under both canopies (the drogue stays on
// its shock cord; it replaced the tumbling body's drag when it opened).
void expect_dual_deploy(const std::vector<std::string>& extra) {
  constexpr double kDeployAltTol = 1e-6;  // m, the main's deployment altitude (issue promise)
  constexpr double kEventTimeTol = 1e-9;  // s, the drogue at the apogee
  // Relative, landing speed against sqrt(2 m g / (rho C_D A)) (issue promise). The air
  // thickens as it sinks, so the descent lags its terminal speed by v^2 |d ln rho/dy| / (4 g),
  // 7.6e-5 at 5.6 m/s in the standard atmosphere: the landing is that much faster.
  constexpr double kLandingRel = 1e-4;
  constexpr double kWindTol = 1e-9;  // m/s, the horizontal speed at touchdown is the wind's
  const double kIn = 0.0254, kPi = std::numbers::pi;
  const double drogue_cd = 1.5, drogue_d = 24 * kIn, main_cd = 2.2, main_d = 72 * kIn, wind = 5.0;
  std::vector<std::string> args{source_path("scenarios/dual_deploy_m1670.json"), "--set",
                                "recovery.0.cd=" + std::to_string(drogue_cd), "--set", "recovery.0.diameter=24 in",
                                "--set", "recovery.1.cd=" + std::to_string(main_cd), "--set",
                                "recovery.1.diameter=72 in", "--set", "wind.speed=5 m/s"};
  args.insert(args.end(), extra.begin(), extra.end());
  const json j = summary(args);
  ASSERT_EQ(j["status"], "impact") << j.dump();
  std::map<std::string, json> ev;
  for (const json& e : j["events"]) ev[e["name"]] = e;
  ASSERT_TRUE(ev.count("apogee") && ev.count("deploy:drogue") && ev.count("deploy:main")) << j.dump();
  EXPECT_NEAR(ev["deploy:drogue"]["time"].get<double>(), ev["apogee"]["time"].get<double>(), kEventTimeTol);
  EXPECT_NEAR(ev["deploy:drogue"]["altitude"].get<double>(), j["apex"]["height"].get<double>(), kDeployAltTol);
  EXPECT_NEAR(ev["deploy:main"]["altitude"].get<double>(), 150.0, kDeployAltTol);
  EXPECT_GT(ev["deploy:main"]["time"].get<double>(), ev["apogee"]["time"].get<double>());
  const double m = j["burnout"]["mass"];  // the dry mass, motor casing included
  const double cd_area = drogue_cd * kPi / 4 * drogue_d * drogue_d + main_cd * kPi / 4 * main_d * main_d;
  const double rho = 1.225, g = 9.8;  // the standard atmosphere at the ground; the scenario's gravity
  const double vt = std::sqrt(2 * m * g / (rho * cd_area));
  EXPECT_LE(std::fabs(-j["impact"]["vy"].get<double>() / vt - 1.0), kLandingRel) << j["impact"]["vy"] << " vs " << vt;
  EXPECT_NEAR(j["impact"]["vx"].get<double>(), -wind, kWindTol);  // from 0 deg: blowing toward -x
}

TEST(DualDeployTest, DemoMotor) { expect_dual_deploy({}); }

TEST(DualDeployTest, RealCesaroniM1670) {
  const std::filesystem::path motor = std::filesystem::path(TRAJ_SHARED_DIR) / "motors" / "Cesaroni_M1670.eng";
  if (!std::filesystem::is_regular_file(motor)) GTEST_SKIP() << "no " << motor << " (configure with -DTRAJ_SHARED_DIR=...)";
  expect_dual_deploy({"--set", "rocket.motor=" + motor.string()});
  const json j = summary({source_path("scenarios/dual_deploy_m1670.json"), "--set", "rocket.motor=" + motor.string()});
  EXPECT_NEAR(j["total_impulse"].get<double>(), 6026.35, 0.005);  // N s, the published curve's trapezoid sum
}

}  // namespace
}  // namespace traj::test
