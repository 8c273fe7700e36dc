// Recovery devices through the CLI: the shipped parachute scenarios, the
// summary's events, the trajectory's event rows, plot's event markers,
// --set/--vary reaching the devices, and a device that never deployed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "run_traj.hpp"

namespace traj::test {
namespace {

// The names of the summary's events, in the order printed.
std::vector<std::string> event_names(const std::string& json) {
  std::vector<std::string> out;
  const std::string key = "{\"name\":\"";
  for (auto p = json.find("\"events\":"); p != std::string::npos;) {
    p = json.find(key, p);
    if (p == std::string::npos) break;
    p += key.size();
    out.push_back(json.substr(p, json.find('"', p) - p));
  }
  return out;
}

// A field of the event named `name` in the summary's events.
double event_field(const std::string& json, const std::string& name, const std::string& key) {
  const auto p = json.find("{\"name\":\"" + name + "\"", json.find("\"events\":"));
  return p == std::string::npos ? NAN : field(json, key, p);
}

TEST(RecoveryCliTest, ModelRocketEventsInTimeOrder) {
  const RunResult r = run_traj({"summary", source_path("scenarios/model_rocket_parachute.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::vector<std::string> expected{"liftoff", "rail_exit", "burnout", "ejection", "deploy:main", "apogee",
                                          "impact"};
  EXPECT_EQ(event_names(r.out), expected) << r.out;
  double last = -1.0;
  for (const std::string& e : expected) {
    const double t = event_field(r.out, e, "time");
    EXPECT_GE(t, last) << e;
    last = t;
  }
  // A C6-5: the ejection charge 5 s after burnout; the parachute opens on it.
  constexpr double kEventTol = 1e-9;  // s
  EXPECT_NEAR(event_field(r.out, "ejection", "time"), event_field(r.out, "burnout", "time") + 5.0, kEventTol);
  EXPECT_EQ(event_field(r.out, "deploy:main", "time"), event_field(r.out, "ejection", "time"));
  // The last event is the landing, the impact block's time.
  EXPECT_EQ(event_field(r.out, "impact", "time"), field(r.out, "time", r.out.find("\"impact\":")));
}

TEST(RecoveryCliTest, TrajectoryHasARowAtEachEvent) {
  const std::string scenario = source_path("scenarios/model_rocket_parachute.json");
  const RunResult s = run_traj({"summary", scenario});
  const RunResult r = run_traj({"run", scenario});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_GT(ls.size(), 3u);
  EXPECT_EQ(split_csv(ls[0]).back(), "event") << ls[0];
  // Every event of the summary names the row at its time (ejection and deploy:main share an
  // instant: one row each, in order); the grid's rows have an empty event cell.
  std::size_t named = 0;
  for (std::size_t i = 1; i < ls.size(); ++i) {
    const std::string name = split_csv(ls[i]).back();
    if (name.empty()) continue;
    ++named;
    EXPECT_EQ(csv_value(ls[0], ls[i], "t"), event_field(s.out, name, "time")) << ls[i];
  }
  EXPECT_EQ(named, event_names(s.out).size());
}

TEST(RecoveryCliTest, SkydiverFallsAt125MphAndLandsAt25Mph) {
  // The book's Table 6-5: a skydiver falls at about 125 mph, 25 mph under the canopy.
  const RunResult r = run_traj({"summary", source_path("scenarios/table6_5_skydiver_jump.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  constexpr double kMph = 5280.0 / 3600.0;   // ft/s per mph (the scenario is in English units)
  constexpr double kTableTol = 0.01;         // relative: the table's three digits
  EXPECT_NEAR(field(r.out, "max_speed") / kMph, 125.0, 125.0 * kTableTol) << r.out;
  const double landing = field(r.out, "speed", r.out.find("\"impact\":"));
  EXPECT_NEAR(landing / kMph, 25.0, 25.0 * kTableTol) << r.out;
  // The canopy opens at 2500 ft on the way down.
  constexpr double kAltitudeTol = 1e-6 * 3.28084;  // ft (1e-6 m)
  EXPECT_NEAR(event_field(r.out, "deploy:canopy", "altitude"), 2500.0, kAltitudeTol) << r.out;
}

TEST(RecoveryCliTest, PlotMarksTheEvents) {
  const RunResult r = run_traj({"plot", source_path("scenarios/model_rocket_parachute.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  // Events at one instant share a marker: liftoff and rail_exit, ejection and deploy:main.
  EXPECT_NE(r.out.find(">burnout</text>"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(">ejection, deploy:main</text>"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("class=\"apex\""), std::string::npos);
  EXPECT_NE(r.out.find("class=\"impact\""), std::string::npos);
  // plot --csv of traj run's output draws the same markers from the event column.
  const RunResult run = run_traj({"run", source_path("scenarios/model_rocket_parachute.json")});
  ASSERT_EQ(run.rc, 0) << run.err;
  const RunResult c = run_traj({"plot", "--csv", "-"}, run.out);
  ASSERT_EQ(c.rc, 0) << c.err;
  EXPECT_NE(c.out.find(">ejection, deploy:main</text>"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("class=\"apex\""), std::string::npos);
  EXPECT_NE(c.out.find("class=\"impact\""), std::string::npos);
}

TEST(RecoveryCliTest, SweepOfTheCanopyDiameterSlowsTheLanding) {
  const RunResult r = run_traj({"sweep", source_path("scenarios/model_rocket_parachute.json"), "--vary",
                                "recovery.0.diameter=8 in:16 in:4 in"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 4u) << r.out;
  // Under the canopy the descent speed is sqrt(2 m g / (rho sum C_D A)): the parachute's
  // C_D 1.5 on pi d^2/4 beside the body's C_D 0.5 on its 25 mm diameter (the 3 m/s wind is horizontal).
  constexpr double kTerminalTol = 1e-4;  // relative: the canopy's terminal speed is reached
  const auto cda = [](double d_in) {
    const double d = d_in * 0.0254;
    return 1.5 * M_PI * d * d / 4.0 + 0.5 * M_PI * 0.025 * 0.025 / 4.0;
  };
  const double v8 = csv_value(ls[0], ls[1], "impact_vy"), v16 = csv_value(ls[0], ls[3], "impact_vy");
  EXPECT_LT(v8, csv_value(ls[0], ls[2], "impact_vy"));
  const double expected = std::sqrt(cda(16.0) / cda(8.0));
  EXPECT_NEAR(v8 / v16, expected, expected * kTerminalTol) << r.out;
}

TEST(RecoveryCliTest, ADeviceThatNeverDeployedWarnsAndSaysSoInEvents) {
  const std::string scenario = R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd":0.5},"launch":{"speed":30,"angle":80},
    "recovery":[{"name":"main","cd":1.5,"diameter":1,"deploy":{"altitude":"500 m"}}]})";
  const RunResult r = run_traj({"summary", "-"}, scenario);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("warning: -: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("deploy:main never happened (the device did not deploy)"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.out.find("{\"name\":\"deploy:main\",\"time\":null"), std::string::npos) << r.out;
}

TEST(RecoveryCliTest, BadDeviceIsOneLineNamingThePath) {
  const RunResult r = run_traj(
      {"summary", "-"},
      R"({"body":{"mass":1},"launch":{"speed":30},"recovery":[{"name":"main","cd":1.5,"area":-1,"deploy":"apogee"}]})");
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("recovery[0].area"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace traj::test
