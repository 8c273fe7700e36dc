// Staged rockets through the executable: the two-stage scenario's events in
// the summary and the trajectory, a one-stage list that is the rocket itself
// (byte for byte), sweeps and Monte Carlo over a stage's values, English
// units, and the warnings of a stage that never lit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"

namespace traj::test {
namespace {

using nlohmann::json;

constexpr double kMassTol = 1e-12;  // kg, a separation's mass drop (rounding only)
constexpr double kTimeTol = 1e-9;   // s, event times
// SI against the same flight written in English units: the same SI problem up
// to the rounding of the unit conversions, integrated to rtol 1e-10.
constexpr double kUnitsRel = 1e-9;
constexpr double kD10Case = 0.042 - 0.020;  // kg, the demo D10's loaded mass less its propellant

const std::string kScenario = "scenarios/two_stage_rocket.json";

json summary_of(const RunResult& r) { return json::parse(lines(r.out).at(0)); }

// The scenario with its motor paths absolute, to be read from stdin.
json scenario_for_stdin(const std::string& rel) {
  std::ifstream f(source_path(rel));
  json d = json::parse(f);
  const auto fix = [](json& o) {  // "../data/motors/NAME" beside scenarios/
    if (o.contains("motor")) o["motor"] = source_path("scenarios/" + o["motor"].get<std::string>());
  };
  fix(d["rocket"]);
  if (d["rocket"].contains("stages"))
    for (json& s : d["rocket"]["stages"]) fix(s);
  return d;
}

TEST(StagingCliTest, SummaryListsTheStagingEventsInTimeOrder) {
  const RunResult r = run_traj({"summary", source_path(kScenario)});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const json s = summary_of(r);
  std::vector<std::string> names;
  double last = 0.0;
  for (const json& e : s["events"]) {
    names.push_back(e["name"]);
    ASSERT_TRUE(e["time"].is_number()) << e;
    EXPECT_GE(e["time"].get<double>(), last) << e;
    last = e["time"];
  }
  const std::vector<std::string> want = {"liftoff",   "rail_exit", "burnout:1",   "separation:1", "ignition:2",
                                         "burnout:2", "ejection",  "deploy:main", "apogee",       "impact"};
  EXPECT_EQ(names, want);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size()) << "event names are unique";
  // Burnouts at the demo motors' ends (1.75 s, then 1.85 s more); burnout is the last stage's.
  const json& st = s["stages"];
  ASSERT_EQ(st.size(), 2u);
  EXPECT_NEAR(st[0]["burnout"]["time"].get<double>(), 1.75, kTimeTol);
  EXPECT_NEAR(st[1]["burnout"]["time"].get<double>(), 1.75 + 1.85, kTimeTol);
  EXPECT_EQ(s["burnout"], st[1]["burnout"]);
  EXPECT_EQ(st[0]["motor"], "TRJ-D10");
  EXPECT_FALSE(st[1].contains("separation")) << "the last stage stays on";
  // At the separation the booster's 30 g airframe and its empty motor case leave.
  EXPECT_NEAR(st[0]["burnout"]["mass"].get<double>() - st[0]["separation"]["mass"].get<double>(), 0.030 + kD10Case,
              kMassTol);
  EXPECT_EQ(st[1]["ignition"], st[0]["separation"]);
  // The ejection 5 s after the last burnout.
  for (const json& e : s["events"]) {
    if (e["name"] == "ejection") {
      EXPECT_NEAR(e["time"].get<double>(), 3.6 + 5.0, kTimeTol);
    }
  }
  // The spent booster lands on the ground, after it separated, before the rocket under its parachute.
  ASSERT_EQ(s["spent_stages"].size(), 1u);
  const json& sp = s["spent_stages"][0];
  EXPECT_EQ(sp["stage"], 1);
  EXPECT_EQ(sp["status"], "impact");
  EXPECT_NEAR(sp["mass"].get<double>(), 0.030 + kD10Case, kMassTol);
  ASSERT_TRUE(sp["landing"].is_object());
  EXPECT_EQ(sp["landing"]["y"], 0);
  EXPECT_GT(sp["landing"]["time"].get<double>(), st[0]["separation"]["time"].get<double>());
  EXPECT_LT(sp["landing"]["time"].get<double>(), s["impact"]["time"].get<double>());
  EXPECT_NEAR(sp["landing"]["distance"].get<double>(),
              std::hypot(sp["landing"]["x"].get<double>(), sp["landing"]["z"].get<double>()), 1e-9);
}

TEST(StagingCliTest, RunHasARowAtEachStagingEvent) {
  const RunResult r = run_traj({"run", source_path(kScenario)});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_GT(ls.size(), 10u);
  EXPECT_EQ(split_csv(ls[0]).back(), "event");
  std::vector<std::string> events;
  double burnout_mass = NAN, separation_mass = NAN;
  for (std::size_t i = 1; i < ls.size(); ++i) {
    const std::string ev = split_csv(ls[i]).back();
    if (ev.empty()) continue;
    events.push_back(ev);
    if (ev == "burnout:1") burnout_mass = csv_value(ls[0], ls[i], "mass");
    if (ev == "separation:1") separation_mass = csv_value(ls[0], ls[i], "mass");
  }
  const std::vector<std::string> want = {"liftoff",   "rail_exit", "burnout:1",   "separation:1", "ignition:2",
                                         "burnout:2", "ejection",  "deploy:main", "apogee",       "impact"};
  EXPECT_EQ(events, want);
  EXPECT_NEAR(burnout_mass - separation_mass, 0.030 + kD10Case, kMassTol);
}

// A one-stage list is the rocket itself: the same summary, CSV and trajectory, byte for byte.
TEST(StagingCliTest, OneStageListIsTheRocketWithoutStages) {
  for (const char* file : {"scenarios/rocket_constant_burn_drag.json", "scenarios/model_rocket_parachute.json"}) {
    SCOPED_TRACE(file);
    const json plain = scenario_for_stdin(file);
    json staged = plain;
    json stage = json::object();
    for (const char* key : {"motor", "propellant_mass", "burn_rate", "exhaust_velocity", "isp", "burn_time"}) {
      if (staged["rocket"].contains(key)) {
        stage[key] = staged["rocket"][key];
        staged["rocket"].erase(key);
      }
    }
    staged["rocket"]["stages"] = json::array({stage});
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"summary", "-"}, {"summary", "--format", "csv", "-"}, {"run", "-"}}) {
      const RunResult a = run_traj(args, plain.dump());
      const RunResult b = run_traj(args, staged.dump());
      ASSERT_EQ(a.rc, 0) << a.err;
      ASSERT_EQ(b.rc, 0) << b.err;
      EXPECT_EQ(a.out, b.out) << args[0];
    }
  }
}

TEST(StagingCliTest, SweepOverTheBoosterDryMass) {
  const RunResult r = run_traj({"sweep", source_path(kScenario), "--vary", "rocket.stages.0.dry_mass=0.01,0.03,0.05",
                                "--format", "json"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 3u);
  double apex = INFINITY;
  for (const std::string& l : ls) {
    const json s = json::parse(l);
    const double dry = s["rocket.stages.0.dry_mass"];
    // A heavier booster leaves the sustainer slower: every apex lower than the one before.
    EXPECT_LT(s["apex"]["height"].get<double>(), apex) << dry;
    apex = s["apex"]["height"];
    EXPECT_NEAR(s["spent_stages"][0]["mass"].get<double>(), dry + kD10Case, kMassTol);
  }
}

TEST(StagingCliTest, MonteCarloOverAStageValue) {
  const RunResult r = run_traj({"montecarlo", source_path(kScenario), "--samples", "20", "--seed", "3",
                                "--vary-normal", "rocket.stages.0.dry_mass=0.03,0.003", "--vary-normal",
                                "rocket.stages.1.ignition_delay=0.5,0.1"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(field(r.out, "impacts"), 20.0) << r.out;
  EXPECT_EQ(field(r.out, "failed"), 0.0) << r.out;
}

TEST(StagingCliTest, EnglishUnitsSameFlight) {
  json si = scenario_for_stdin(kScenario);
  si["gravity"] = "9.8 m/s^2";  // the two systems' defaults differ slightly (32.2 ft/s^2, 0.00237 slug/ft^3)
  si["atmosphere"] = {{"density", "1.225 kg/m^3"}};
  json en = si;
  en["units"] = "english";
  en["body"]["mass"] = "45 g";
  en["body"]["diameter"] = "25 mm";
  en["rocket"]["stages"][0]["dry_mass"] = "30 g";
  en["rocket"]["rail_length"] = "1 m";
  const RunResult a = run_traj({"summary", "-"}, si.dump());
  const RunResult b = run_traj({"summary", "-"}, en.dump());
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(b.rc, 0) << b.err;
  const json x = summary_of(a), y = summary_of(b);
  EXPECT_EQ(y["units"], "english");
  constexpr double kFt = 0.3048, kSlug = 14.593902937206364;
  const auto near = [](double a, double b) { return std::fabs(a - b) <= kUnitsRel * std::fabs(b); };
  EXPECT_TRUE(near(y["apex"]["height"].get<double>() * kFt, x["apex"]["height"].get<double>()));
  EXPECT_TRUE(near(y["stages"][0]["separation"]["mass"].get<double>() * kSlug,
                   x["stages"][0]["separation"]["mass"].get<double>()));
  EXPECT_TRUE(near(y["spent_stages"][0]["landing"]["distance"].get<double>() * kFt,
                   x["spent_stages"][0]["landing"]["distance"].get<double>()));
  EXPECT_NEAR(y["stages"][1]["burnout"]["time"].get<double>(), x["stages"][1]["burnout"]["time"].get<double>(),
              kTimeTol);
}

TEST(StagingCliTest, AStageLitAfterTheLandingIsAWarning) {
  const RunResult r = run_traj({"summary", "-"},
                               R"({"body":{"mass":2},"rocket":{"stages":[)"
                               R"({"propellant_mass":2,"burn_rate":0.5,"exhaust_velocity":1500,"dry_mass":1},)"
                               R"({"propellant_mass":1,"burn_rate":0.25,"exhaust_velocity":1500,"ignition_delay":500}]}})");
  EXPECT_EQ(r.rc, 0) << r.err;  // the flight is still the answer
  EXPECT_NE(r.err.find("ignition:2 never happened (the flight ended first)"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find(R"({"name":"ignition:2","time":null)"), std::string::npos) << r.out;
}

TEST(StagingCliTest, TrackingOneStageHasNoEffect) {
  const RunResult r = run_traj({"summary", "-"},
                               R"({"body":{"mass":60},"rocket":{"track_spent_stages":true,"stages":[)"
                               R"({"propellant_mass":40,"burn_rate":2,"exhaust_velocity":2000}]}})");
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.err.find("rocket.track_spent_stages: has no effect: a rocket of one stage drops nothing"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out.find("spent_stages"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace traj::test
