// Honest results: a run under the defaults reaches the ground, a run that
// cannot finish says so (exit 5, one warning line), what cannot be flown
// as asked is an input error that says why, and a summary says what
// happened: an impact only on the target plane, an apex only where the body
// turned down, always the final state; one verdict for a target plane that is
// never reached, whatever the solver (exit 6).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"

namespace traj::test {
namespace {

constexpr double kApexTol = 0.01;  // relative: the constant-burn rocket's apogee against the rocket estimate below

double number_after(const std::string& text, const std::string& key) {
  const std::string k = "\"" + key + "\":";
  const std::size_t p = text.find(k);
  if (p == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + p + k.size(), nullptr);
}

TEST(HonestResultsTest, NinetyKilometreRocketReachesTheGroundUnderDefaults) {
  // 100 kg -> 50 kg in 10 s at u = 2000 m/s, vertical, in vacuum: burnout at
  // u ln 2 - g tb = 1288.3 m/s and 6 750 m, apogee about 91 430 m (g = 9.8).
  const RunResult r = run_traj({"summary", "-"}, R"({"rocket":{"initial_mass":100,"burn_time":10,"burn_rate":5,"exhaust_velocity":2000}})");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("\"status\":\"impact\""), std::string::npos) << r.out;
  const double vb = 2000 * std::log(2.0) - 9.8 * 10;
  const double hb = 2000 * 10 - 2000 * 10 * std::log(2.0) - 0.5 * 9.8 * 100;  // u tb (1 - ln2) for m1 = m0/2
  const double apex = hb + vb * vb / (2 * 9.8);
  const std::size_t a = r.out.find("\"apex\":");
  EXPECT_NEAR(number_after(r.out.substr(a), "height"), apex, kApexTol * apex);
}

TEST(HonestResultsTest, FourKilometreFallUnderDragReachesTheGround) {
  const RunResult r = run_traj({"summary", "-"}, R"({"launch":{"speed":0,"height":4000},"body":{"mass":80,"area":0.7},"drag":{"cd":1.0}})");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"status\":\"impact\""), std::string::npos) << r.out;
  EXPECT_GT(number_after(r.out, "time_of_flight"), 60.0);  // s: longer than the old fixed limit
}

// Kutta lift far above the weight, no drag: the ball circles, drifts sideways and never lands.
const char* kLooping = R"({"launch":{"speed":5,"angle":10,"height":10},"body":{"mass":0.01,"diameter":0.1},"spin":{"rate":500,"model":"kutta_sphere"}})";

TEST(HonestResultsTest, DefaultLimitReachedExitsFiveWithOneWarning) {
  const RunResult r = run_traj({"summary", "-"}, kLooping);
  EXPECT_EQ(r.rc, 5) << r.err;
  EXPECT_NE(r.out.find("\"status\":\"max_time\""), std::string::npos) << r.out;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("traj: warning: -: scenario1: incomplete (max_time): stopped at the default solver.max_time"),
            std::string::npos)
      << r.err;
  const RunResult run = run_traj({"run", "-", "-o", "/dev/null"}, kLooping);
  EXPECT_EQ(run.rc, 5) << run.err;
}

TEST(HonestResultsTest, ExplicitLimitReachedIsAResult) {
  const RunResult r = run_traj({"summary", "-", "--set", "solver.max_time=2"}, kLooping);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("\"status\":\"max_time\""), std::string::npos) << r.out;
}

TEST(HonestResultsTest, RailessRocketOffTheVerticalIsAnInputError) {
  const RunResult r = run_traj({"summary", source_path("scenarios/model_rocket.json"), "--set", "rocket.rail_length=0"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("rocket.rail_length: 0 (no launch guide) needs a vertical launch, got angle 85 deg"),
            std::string::npos)
      << r.err;
  // The default rail guides it: a 45 degree constant burn flies instead of "impacting" at once.
  const RunResult f = run_traj({"summary", source_path("scenarios/rocket_constant_burn.json"), "--set", "launch.angle=45"});
  ASSERT_EQ(f.rc, 0) << f.err;
  EXPECT_GT(number_after(f.out, "time_of_flight"), 1.0);  // s
}

TEST(HonestResultsTest, SpinModelIsRequired) {
  const RunResult r = run_traj({"summary", "-"}, R"({"launch":{"speed":40},"body":{"mass":0.05,"diameter":0.04},"spin":{"rate":100}})");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.err.find("spin.model: required: kutta_sphere or kutta_cylinder"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ferguson (golf fit)"), std::string::npos) << r.err;
}

TEST(HonestResultsTest, WindWithoutAirForcesWarns) {
  const RunResult r = run_traj({"summary", "-"}, R"({"launch":{"speed":10,"angle":30},"wind":[5,0,0]})");
  EXPECT_EQ(r.rc, 0);
  EXPECT_NE(r.err.find("traj: warning: -: wind: has no effect without drag or spin"), std::string::npos) << r.err;
}

using nlohmann::json;

constexpr double kSameState = 1e-9;  // relative: the closed form's and the integrator's ground state
constexpr double kExactTime = 1e-12;  // s, closed-form times against hand formulas

json summary_of(const RunResult& r) {
  const auto ls = lines(r.out);
  EXPECT_EQ(ls.size(), 1u) << r.out;
  return ls.empty() ? json() : json::parse(ls[0]);
}

TEST(SayWhatHappenedTest, StoppedByMaxTimeHasNoImpactButAFinalState) {
  // 50 m/s at 45 deg stopped at t = 2 s (an explicit limit: a result, exit 0), still climbing.
  const std::vector<std::string> args{"summary", "--set", "launch.speed=50", "--set", "launch.angle=45",
                                      "--set", "solver.max_time=2", "--solver", "numeric"};
  const RunResult r = run_traj(args);
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = summary_of(r);
  EXPECT_EQ(j["status"], "max_time");
  EXPECT_TRUE(j["impact"].is_null());
  EXPECT_TRUE(j["time_of_flight"].is_null());
  EXPECT_TRUE(j["range"].is_null());
  EXPECT_TRUE(j["apex"].is_null());  // stopped while still rising
  const double v = 50 / std::sqrt(2.0);
  EXPECT_EQ(j["final"]["time"].get<double>(), 2.0);
  EXPECT_NEAR(j["final"]["x"].get<double>(), v * 2, 1e-9 * v);
  EXPECT_NEAR(j["final"]["y"].get<double>(), v * 2 - 0.5 * 9.8 * 4, 1e-9 * v);
  EXPECT_NEAR(j["final"]["vy"].get<double>(), v - 9.8 * 2, 1e-9 * v);
  // CSV: the impact and apex cells are empty, the final_* columns (last) filled.
  std::vector<std::string> cargs = args;
  cargs.insert(cargs.end(), {"--format", "csv"});
  const RunResult c = run_traj(cargs);
  ASSERT_EQ(c.rc, 0) << c.err;
  const auto ls = lines(c.out);
  ASSERT_EQ(ls.size(), 2u);
  for (const char* col : {"time_of_flight", "range", "apex_height", "impact_time", "impact_x", "impact_speed"}) {
    EXPECT_TRUE(std::isnan(csv_value(ls[0], ls[1], col))) << col << ": " << ls[1];
  }
  EXPECT_EQ(csv_value(ls[0], ls[1], "final_time"), 2.0);
  EXPECT_NEAR(csv_value(ls[0], ls[1], "final_y"), v * 2 - 0.5 * 9.8 * 4, 1e-9 * v);
  // The final state follows the impact's (and the target's) columns, as the JSON's "final" follows "target".
  EXPECT_NE(ls[0].find(",target_spin_drift,final_time,final_x,final_y,final_z,final_vx,final_vy,final_vz,final_speed,"
                       "max_speed,"),
            std::string::npos)
      << ls[0];
}

TEST(SayWhatHappenedTest, DownwardOrLevelLaunchHasNoApex) {
  for (const char* solver : {"auto", "numeric"}) {
    for (const char* angle : {"launch.angle=-30", "launch.angle=0"}) {
      const RunResult r = run_traj({"summary", "--set", "launch.speed=10", "--set", angle, "--set", "launch.height=5",
                                    "--solver", solver});
      ASSERT_EQ(r.rc, 0) << r.err;
      const json j = summary_of(r);
      EXPECT_EQ(j["status"], "impact") << solver << " " << angle;
      EXPECT_TRUE(j["apex"].is_null()) << solver << " " << angle;
      EXPECT_EQ(j["impact"]["y"].get<double>(), 0.0);
      EXPECT_EQ(j["final"]["time"].get<double>(), j["time_of_flight"].get<double>());
    }
  }
  // Launched upward it has one, where vy = 0: t = v0 sin(30 deg) / g.
  const json up = summary_of(run_traj({"summary", "--set", "launch.speed=10", "--set", "launch.angle=30"}));
  EXPECT_NEAR(up["apex"]["time"].get<double>(), 5 / 9.8, kExactTime);
}

// A plane 60 m up, a 10 m/s vertical shot (apex 5.10 m): the same verdict from the closed form,
// the integrator on the same vacuum problem, and a drag run.
TEST(UnreachableTargetTest, OneVerdictWhateverTheSolver) {
  const std::vector<std::string> base{"summary", "--set", "launch.speed=10", "--set", "launch.angle=90",
                                      "--set", "target.height=60"};
  json ground[2];
  int k = 0;
  for (const char* solver : {"auto", "numeric"}) {
    std::vector<std::string> args = base;
    args.insert(args.end(), {"--solver", solver});
    const RunResult r = run_traj(args);
    EXPECT_EQ(r.rc, 6) << solver << ": " << r.err;
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("traj: warning: --set: scenario1: target plane y=60 m is never reached (apex 5.10204 m)"),
              std::string::npos)
        << r.err;
    const json j = summary_of(r);
    EXPECT_EQ(j["status"], "ground") << solver;
    EXPECT_TRUE(j["impact"].is_null());
    EXPECT_TRUE(j["time_of_flight"].is_null());
    EXPECT_EQ(j["final"]["y"].get<double>(), 0.0);
    ground[k++] = j["final"];
  }
  EXPECT_NEAR(ground[0]["time"].get<double>(), 20 / 9.8, kExactTime);  // back on the ground at 2 v0 / g
  EXPECT_NEAR(ground[1]["time"].get<double>(), ground[0]["time"].get<double>(), kSameState * 20 / 9.8);
  EXPECT_NEAR(ground[1]["vy"].get<double>(), ground[0]["vy"].get<double>(), kSameState * 10);
  // With drag: the same status, exit and message shape.
  std::vector<std::string> drag = base;
  drag.insert(drag.end(), {"--set", "body.mass=0.145", "--set", "body.diameter=0.074", "--set", "drag.cd=0.35"});
  const RunResult d = run_traj(drag);
  EXPECT_EQ(d.rc, 6) << d.err;
  EXPECT_NE(d.err.find("target plane y=60 m is never reached (apex "), std::string::npos) << d.err;
  const json dj = summary_of(d);
  EXPECT_EQ(dj["status"], "ground");
  EXPECT_TRUE(dj["impact"].is_null());
  EXPECT_EQ(dj["final"]["y"].get<double>(), 0.0);
  // run and plot give the same verdict; run still writes the trajectory down to the ground.
  std::vector<std::string> run = base;
  run[0] = "run";
  const RunResult rr = run_traj(run);
  EXPECT_EQ(rr.rc, 6);
  EXPECT_EQ(lines(rr.out).back().rfind("2.0408163265306", 0), 0u) << lines(rr.out).back();
  run[0] = "plot";
  EXPECT_EQ(run_traj(run).rc, 6);
}

TEST(UnreachableTargetTest, EnglishUnitsAndDownwardLaunch) {
  const RunResult e = run_traj({"summary", "-"}, R"({"units":"english","launch":{"speed":"100 ft/s","angle":30},"target":{"height":"1 mi"}})");
  EXPECT_EQ(e.rc, 6) << e.err;
  EXPECT_NE(e.err.find("target plane y=5280 ft is never reached (apex 38.8199 ft)"), std::string::npos) << e.err;
  for (const char* solver : {"auto", "numeric"}) {
    const RunResult d = run_traj({"summary", "-", "--solver", solver}, R"({"launch":{"speed":10,"angle":-30,"height":1},"target":{"height":2}})");
    EXPECT_EQ(d.rc, 6) << d.err;
    EXPECT_NE(d.err.find("target plane y=2 m is never reached (no apex: launched level or downward from y=1 m)"),
              std::string::npos)
        << d.err;
    const json j = summary_of(d);
    EXPECT_TRUE(j["apex"].is_null());
    // y = 1 - 5 t - 4.9 t^2 = 0
    EXPECT_NEAR(j["final"]["time"].get<double>(), (-5 + std::sqrt(25 + 4 * 4.9)) / 9.8, 1e-9);
  }
}

TEST(UnreachableTargetTest, SweepRowsAndBatchExitSix) {
  // The low angles never reach a 20 m plane at 30 m/s (apex 20 m at 41.8 deg): ground rows, not error rows.
  const RunResult r = run_traj({"sweep", "--set", "launch.speed=30", "--set", "target.height=20", "--vary",
                                "launch.angle=30,60"});
  EXPECT_EQ(r.rc, 6) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 3u);
  EXPECT_NE(ls[1].find(",ground,"), std::string::npos) << ls[1];
  EXPECT_TRUE(std::isnan(csv_value(ls[0], ls[1], "range")));
  EXPECT_EQ(csv_value(ls[0], ls[1], "final_y"), 0.0);
  EXPECT_NE(ls[2].find(",impact,"), std::string::npos) << ls[2];
  EXPECT_EQ(csv_value(ls[0], ls[2], "impact_y"), 20.0);
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  // A batch with an incomplete run as well: 5 wins over 6 (docs/scenario-format.md "Exit codes and warnings").
  const RunResult b = run_traj({"summary", "-"}, std::string(R"({"launch":{"speed":10,"angle":90},"target":{"height":60}})") +
                                                  "\n" + kLooping + "\n");
  EXPECT_EQ(b.rc, 5) << b.err;
  EXPECT_EQ(lines(b.err).size(), 2u) << b.err;
}

TEST(MonteCarloHonestTest, NoImpactGivesNullStatistics) {
  // Every sample stopped by an explicit max_time: complete (exit 0), and no statistic is 0.
  const RunResult r = run_traj({"montecarlo", "--set", "launch.speed=50", "--set", "launch.angle=45", "--solver",
                                "numeric", "--set", "solver.max_time=0.5", "--samples", "20", "--vary-normal",
                                "launch.speed=50,1"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["impacts"], 0);
  EXPECT_EQ(j["not_impact"], 20);
  for (const char* f : {"range", "lateral", "apex", "time_of_flight", "impact_speed"}) {
    EXPECT_EQ(j[f]["count"], 0) << f;
    for (const char* s : {"mean", "stddev", "min", "p05", "p50", "p95", "max"}) EXPECT_TRUE(j[f][s].is_null()) << f << "." << s;
  }
  EXPECT_TRUE(j["dispersion"]["major"].is_null());
  // A plane above every apex: every sample ends on the ground, exit 6, per-sample impact figures null.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "traj_mc_ground";
  std::filesystem::create_directories(dir);
  const std::string samples = (dir / "s.jsonl").string();
  const RunResult g = run_traj({"montecarlo", "--set", "launch.speed=50", "--set", "target.height=500", "--samples",
                                "3", "--vary-normal", "launch.speed=50,1", "--samples-out", samples});
  EXPECT_EQ(g.rc, 6) << g.err;
  EXPECT_TRUE(json::parse(g.out)["range"]["mean"].is_null());
  const RunResult m = run_traj({"montecarlo", "--merge", samples});
  ASSERT_EQ(m.rc, 0) << m.err;  // null fields read back
  EXPECT_EQ(json::parse(m.out)["not_impact"], 3);
  std::filesystem::remove_all(dir);
}

TEST(MonteCarloHonestTest, HugeSampleCountRefusedAtOnce) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "traj_mc_huge";
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "stats.json").string(), samples = (dir / "s.jsonl").string();
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = run_traj({"montecarlo", "--set", "launch.speed=50", "--samples", "1000000000", "--vary-normal",
                                "launch.speed=50,1", "-o", out, "--samples-out", samples});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--samples 1000000000: 1000000000 samples in this run, more than the 10000000"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // neither output was started
  EXPECT_LT(wall, 30.0);  // refused before the first sample (a run would take hours), not a timing test
  // The cap is on what one process keeps: a shard's share (shard 0 of 99: samples 0 to floor(10^9 / 99) - 1,
  // still above it).
  const RunResult s = run_traj({"montecarlo", "--set", "launch.speed=50", "--samples", "1000000000", "--shard",
                                "0/99", "--vary-normal", "launch.speed=50,1"});
  EXPECT_EQ(s.rc, 2);
  EXPECT_NE(s.err.find("--samples 1000000000: 10101010 samples in this run"), std::string::npos) << s.err;
  std::filesystem::remove_all(dir);
}

TEST(CsvOutputTest, ControlCharactersInNamesAreEscaped) {
  const std::string shot = R"("launch":{"speed":10,"angle":30})";
  const RunResult r = run_traj({"summary", "-", "--format", "csv"},
                               "{\"name\":\"a\\u0000b\\nc\\td,e\"," + shot + "}\n{\"name\":\"q\\u0001\"," + shot + "}\n");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.out.find('\0'), std::string::npos);
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 3u) << r.out;  // the newline in the name does not break the record
  EXPECT_EQ(ls[1].rfind("\"a\\x00b\\nc\\td,e\",impact,", 0), 0u) << ls[1];
  EXPECT_EQ(ls[2].rfind("q\\x01,impact,", 0), 0u) << ls[2];
  // The trajectory CSV's scenario column and the sweep's name column, the same way.
  const RunResult t = run_traj({"run", "-"}, "[{\"name\":\"x\\u0000\"," + shot + "},{\"name\":\"y\"," + shot + "}]");
  ASSERT_EQ(t.rc, 0) << t.err;
  EXPECT_EQ(t.out.find('\0'), std::string::npos);
  EXPECT_NE(t.out.find(",x\\x00\n"), std::string::npos);
  const RunResult s = run_traj({"sweep", "-", "--vary", "launch.speed=10,20"}, "{\"name\":\"n\\u001f\"," + shot + "}");
  ASSERT_EQ(s.rc, 0) << s.err;
  EXPECT_NE(s.out.find("\n10,n\\x1f,impact,"), std::string::npos) << s.out;
}

}  // namespace
}  // namespace traj::test
