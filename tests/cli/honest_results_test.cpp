// Honest results: a run under the defaults reaches the ground, a run that
// cannot finish says so (exit 5, one warning line), and what cannot be flown
// as asked is an input error that says why.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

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

}  // namespace
}  // namespace traj::test
