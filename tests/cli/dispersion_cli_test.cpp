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
std::string parachute() { return source_path("scenarios/model_rocket_parachute.json"); }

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

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

// The difference of two directions in degrees, in (-180, 180]; of two axes (period 180), in (-90, 90].
double angle_diff(double a, double b, double period = 360.0) {
  double d = std::fmod(a - b, period);
  if (d > period / 2) d -= period;
  if (d <= -period / 2) d += period;
  return d;
}

TEST(LandingEllipseTest, FollowsTheWind) {
  // The parachute rocket in a 5 +- 2 m/s wind from four directions: the ellipse's centre lies
  // downwind of the pad and its major axis along the wind (the speed spreads the drift along it).
  constexpr double kDriftDirectionTolDeg = 4.0;  // the launch tilt puts the apogee 33 m downrange of a ~660 m drift
  constexpr double kAxisTolDeg = 0.5;            // the drift along the wind dominates: ~0.003 deg seen
  for (const double from : {180.0, 90.0, 135.0, 30.0}) {
    SCOPED_TRACE(from);
    const RunResult r = run_traj({"montecarlo", parachute(), "--samples", "200", "--seed", "1", "--set",
                                  "wind.from=" + std::to_string(from), "--vary-normal", "wind.speed=5,2"});
    const json j = json::parse(r.out);
    const std::size_t failed = j["failed"];  // a negative draw of the speed is an invalid sample
    EXPECT_EQ(r.rc, failed > 0 ? 4 : 0) << r.err;
    EXPECT_EQ(count_lines(r.err, "traj: warning: sample "), std::min(failed, kShown)) << r.err;
    if (failed > 0) {
      EXPECT_NE(r.err.find("wind.speed: must be >= 0"), std::string::npos) << r.err;
    }
    const json& d = j["dispersion"];
    EXPECT_EQ(d["count"], j["impacts"]);
    const double to = from + 180.0;  // the wind blows toward from + 180 deg (x toward z)
    const double centre = std::atan2(d["mean_z"].get<double>(), d["mean_x"].get<double>()) * 180 / std::numbers::pi;
    EXPECT_NEAR(angle_diff(centre, to), 0.0, kDriftDirectionTolDeg) << d.dump();
    EXPECT_NEAR(angle_diff(d["angle_deg"].get<double>(), to, 180.0), 0.0, kAxisTolDeg) << d.dump();
    EXPECT_GT(d["major"].get<double>(), 100.0 * d["minor"].get<double>());  // a line along the wind
    EXPECT_NEAR(d["major_95"].get<double>(), 2.4477468306808161 * d["major"].get<double>(), 1e-9 * d["major"].get<double>());
    EXPECT_GT(std::hypot(d["mean_x"].get<double>(), d["mean_z"].get<double>()), 300.0);  // m downwind
  }
}

TEST(LandingEllipseTest, WindDirectionSpreadsAcrossTheWind) {
  const RunResult r = run_traj({"montecarlo", parachute(), "--samples", "100", "--seed", "1", "--set", "wind.speed=5",
                                "--vary-normal", "wind.from=180,20"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json d = json::parse(r.out)["dispersion"];
  EXPECT_GT(d["minor"].get<double>(), 10.0);  // m: the direction moves the landing sideways
  EXPECT_NEAR(angle_diff(d["angle_deg"].get<double>(), 90.0, 180.0), 0.0, 10.0) << d.dump();  // across +x
}

TEST(CdScaleTest, ScalesTheCdOfEveryModel) {
  // Relative: the same drag written two ways. Rounding differs in the last bit, so the
  // adaptive steps (rtol 1e-10) and the rifle's zero (solved to 1e-6 m) differ: ~2e-8 seen.
  constexpr double kSameFlight = 1e-7;
  // A constant C_D: 0.5 x 1.1 is C_D 0.55 (the terminal speed falls as 1/sqrt(1.1)).
  const json a = summary({rocket(), "--set", "drag.cd_scale=1.1"});
  const json b = summary({rocket(), "--set", "drag.cd=0.55"});
  EXPECT_LE(rel(a["apex"]["height"], b["apex"]["height"]), kSameFlight);
  EXPECT_LE(rel(a["terminal_velocity"], b["terminal_velocity"]), kSameFlight);
  const json nominal = summary({rocket()});
  EXPECT_LE(rel(a["terminal_velocity"], nominal["terminal_velocity"].get<double>() / std::sqrt(1.1)), kSameFlight);
  // A standard drag function: C_D x 1.25 is the ballistic coefficient / 1.25 (the zero solved again).
  const std::string rifle = source_path("scenarios/rifle_308_g1.json");
  const json g = summary({rifle, "--set", "drag.cd_scale=1.25"});
  const json h = summary({rifle, "--set", "drag.bc=0.3696"});
  EXPECT_LE(rel(g["target"]["drop"], h["target"]["drop"]), kSameFlight);  // on the target plane at 1000 yd
  EXPECT_LE(rel(g["target"]["speed"], h["target"]["speed"]), kSameFlight);
  // A C_D(Mach) table: x 1.2 is the table with every C_D x 1.2 (the monotone cubic scales with it).
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "traj_cd_scale";
  std::filesystem::create_directories(dir);
  std::ifstream in(source_path("data/hpr_98mm_mach_cd.csv"));
  std::ofstream out(dir / "scaled.csv");
  for (std::string line; std::getline(in, line);) {
    const std::size_t comma = line.find(',');
    if (line.empty() || line[0] == '#' || line.rfind("mach", 0) == 0) {
      out << line << '\n';
    } else {
      out << line.substr(0, comma) << ',' << 1.2 * std::stod(line.substr(comma + 1)) << '\n';
    }
  }
  out.close();
  const std::string hpr = source_path("scenarios/dual_deploy_m1670.json");
  const json m = summary({hpr, "--set", "drag.cd_scale=1.2"});
  const json n = summary({hpr, "--set", "drag.cd_table=" + (dir / "scaled.csv").string()});
  EXPECT_LE(rel(m["apex"]["height"], n["apex"]["height"]), kSameFlight);
  EXPECT_LT(m["apex"]["height"].get<double>(), summary({hpr})["apex"]["height"].get<double>() - 100.0);  // m
  std::filesystem::remove_all(dir);
}

TEST(CdScaleTest, MonteCarloSpreadsTheApogee) {
  const RunResult r = run_traj({"montecarlo", rocket(), "--samples", "50", "--vary-normal", "drag.cd_scale=1,0.1"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_GT(json::parse(r.out)["apex"]["stddev"].get<double>(), 1.0);  // m: 10 % on C_D moves the apogee
}

TEST(ThrustScaleTest, ScalesTheImpulseOnTheSameBurnAndLoad) {
  constexpr double kImpulseRel = 1e-12;  // the curve's points times the scale, integrated again
  const json nominal = summary({rocket()});
  const json more = summary({rocket(), "--set", "rocket.thrust_scale=1.1"});
  EXPECT_LE(rel(more["total_impulse"], 1.1 * nominal["total_impulse"].get<double>()), kImpulseRel);
  EXPECT_EQ(more["burnout"]["time"], nominal["burnout"]["time"]);          // the same burn time
  EXPECT_EQ(more["propellant_mass"], nominal["propellant_mass"]);          // the same load
  EXPECT_LE(rel(more["burnout"]["mass"], nominal["burnout"]["mass"]), 1e-14);  // so the same dry mass
  EXPECT_GT(more["apex"]["height"].get<double>(), nominal["apex"]["height"].get<double>() + 10.0);  // m
  EXPECT_EQ(summary({rocket(), "--set", "rocket.thrust_scale=1"}).dump(), nominal.dump());
  // A constant burn: the exhaust speed times the scale (burn rate and propellant as given).
  constexpr double kSameFlight = 1e-9;  // relative: 2000 x 1.1 and 2200 differ in the last bit
  const std::string burn = source_path("scenarios/rocket_constant_burn.json");
  const json a = summary({burn, "--set", "rocket.thrust_scale=1.1"});
  const json b = summary({burn, "--set", "rocket.exhaust_velocity=2200"});
  EXPECT_LE(rel(a["apex"]["height"], b["apex"]["height"]), kSameFlight);
  EXPECT_LE(rel(a["total_impulse"], b["total_impulse"]), kImpulseRel);
}

TEST(ThrustScaleTest, MonteCarloSpreadsTheApogeeAroundTheNominal) {
  // 5 % on the impulse: the apogee spreads (by about 5 % of it) and its mean stays at the
  // nominal apogee within the sampling error (the response's curvature shifts it ~0.3 m).
  constexpr std::size_t kSamples = 400;
  constexpr double kMeanSigmas = 4.0;  // |mean - nominal| < 4 standard errors
  const RunResult r = run_traj({"montecarlo", rocket(), "--samples", std::to_string(kSamples), "--seed", "7", "-j2",
                                "--vary-normal", "rocket.thrust_scale=1,0.05"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["impacts"], kSamples);
  const double nominal = summary({rocket()})["apex"]["height"];
  const double sd = j["apex"]["stddev"], mean = j["apex"]["mean"];
  EXPECT_GT(sd, 0.0);
  EXPECT_GT(sd, 0.02 * nominal);  // m: about 5 % of it (d ln h / d ln I ~ 1 here)
  EXPECT_LT(sd, 0.10 * nominal);
  EXPECT_LE(std::fabs(mean - nominal), kMeanSigmas * sd / std::sqrt(static_cast<double>(kSamples)))
      << mean << " vs " << nominal;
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
