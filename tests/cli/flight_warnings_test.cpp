// Flights nobody meant: a rocket that never lifts off (exit 5), a flight that
// ends at launch, values far outside their field's plausible range (a
// warning line each; the answer is still printed). Each with its exact
// command, its exit code and its line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "run_traj.hpp"

namespace traj::test {
namespace {

const std::string kMotorDir = std::string(TRAJ_SHARED_DIR) + "/motors";

// The one warning line of a run (stderr has exactly one line).
std::string only_line(const RunResult& r) {
  const std::vector<std::string> ls = lines(r.err);
  EXPECT_EQ(ls.size(), 1u) << r.err;
  return ls.empty() ? std::string() : ls.front();
}

TEST(FlightWarningsTest, NoLiftoffExitsFiveWithALine) {
  const std::string json = R"({"body":{"mass":"10 kg","diameter":"41.6 mm"},"drag":{"cd":0.55},)"
                           R"("rocket":{"motor":")" + kMotorDir + R"(/AeroTech_F40.eng","rail_length":1}})";
  const RunResult r = run_traj({"summary", "-"}, json);
  EXPECT_EQ(r.rc, 5);
  EXPECT_NE(r.out.find(R"("status":"no_liftoff")"), std::string::npos) << r.out;
  EXPECT_EQ(only_line(r),
            "traj: warning: -: scenario1: incomplete (no_liftoff): the rocket never lifts off: its first stage burns "
            "out at t = 2.06 s without its thrust ever exceeding its weight along the launch direction (lighten it, or "
            "give it a stronger motor)");
}

TEST(FlightWarningsTest, ALaunchDownwardFromTheGroundIsAnImpactAtOnceWithALine) {
  const RunResult r = run_traj({"summary", "-"}, R"({"launch":{"speed":50,"angle":-30}})");
  EXPECT_EQ(r.rc, 0);
  EXPECT_EQ(field(r.out, "range"), 0.0) << r.out;
  EXPECT_EQ(field(r.out, "time_of_flight"), 0.0) << r.out;
  EXPECT_EQ(only_line(r),
            "traj: warning: -: scenario1: the flight ends at launch: launched downward from the target plane y=0 m "
            "(give launch.angle above 0, or launch.height above target.height)");
}

TEST(FlightWarningsTest, AForgottenAngleIsALevelLaunchFromTheGround) {
  const RunResult r = run_traj({"summary", "-"}, R"({"units":"english","launch":{"speed":2650}})");
  EXPECT_EQ(r.rc, 0);
  EXPECT_EQ(only_line(r),
            "traj: warning: -: scenario1: the flight ends at launch: launched level from the target plane y=0 ft "
            "(give launch.angle above 0, or launch.height above target.height)");
}

// Found by fuzz_pipeline: a target plate beyond what the default max_time flies
// (an 8000 yd plate) is incomplete, and the line says so, not "give target.distance".
TEST(FlightWarningsTest, ATargetPlateBeyondTheDefaultMaxTimeIsIncomplete) {
  const RunResult r = run_traj(
      {"summary", "-"},
      R"({"units":"english","body":{"mass":"168 gr","diameter":"0.308 in"},"drag":{"model":"G1","bc":0.924},)"
      R"("launch":{"speed":2650,"sight_height":"1.5 in","zero":"1009 yd"},"target":{"distance":"8000 yd"}})");
  EXPECT_EQ(r.rc, 5);
  EXPECT_NE(r.out.find(R"("status":"max_time")"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("target":null)"), std::string::npos) << r.out;
  const std::string line = only_line(r);
  EXPECT_EQ(line.rfind("traj: warning: -: scenario1: incomplete (max_time): stopped at the default solver.max_time ", 0),
            0u)
      << line;
  EXPECT_NE(line.find(" s before reaching the target plane at 24000 ft (a shooter's scenario has no ground; set "
                      "solver.max_time to fly longer, or give target.height for a ground)"),
            std::string::npos)
      << line;
}

// Found by fuzz_pipeline: a speed whose figures overflow is non_finite, and then
// has no target point either (only status target has one).
TEST(FlightWarningsTest, AnOverflowingShotAtAPlateIsNonFiniteWithoutATargetPoint) {
  const RunResult r = run_traj(
      {"summary", "-"},
      R"({"units":"english","body":{"mass":"168 gr","diameter":"0.308 in"},"drag":{"model":"G1","bc":0.462},)"
      R"("launch":{"speed":2.65e93,"sight_height":"1.5 in","zero":"2018 yd"},"target":{"distance":"1998 yd"}})");
  EXPECT_EQ(r.rc, 5) << r.err;
  EXPECT_NE(r.out.find(R"("status":"non_finite")"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"("target":null)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
}

struct Implausible {
  const char* name;
  std::string json;
  std::string line;
};
void PrintTo(const Implausible& c, std::ostream* os) { *os << c.name; }

class ImplausibleTest : public ::testing::TestWithParam<Implausible> {};

TEST_P(ImplausibleTest, WarnsAndStillAnswers) {
  const Implausible& c = GetParam();
  const RunResult r = run_traj({"summary", "-"}, c.json);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find(R"("status":"impact")"), std::string::npos) << r.out;
  EXPECT_EQ(only_line(r), "traj: warning: -: " + c.line);
}

const std::string kRifle = R"("body":{"mass":"168 gr","diameter":"0.308 in"},"drag":{"model":"G1","bc":0.462},)";

INSTANTIATE_TEST_SUITE_P(
    Ranges, ImplausibleTest,
    ::testing::Values(
        Implausible{"SightHeight",
                    R"({"units":"english",)" + kRifle +
                        R"("launch":{"speed":2650,"angle":1,"height":"8 in","sight_height":"8 in"},"target":{"height":0}})",
                    "launch.sight_height: 0.666667 ft is outside the plausible 0 ft to 0.5 ft (a scope sits 1.5 to 3 in "
                    "above the bore); computed as given"},
        Implausible{"PressureInHpaAsInHg",
                    R"({"units":"english",)" + kRifle +
                        R"("atmosphere":{"pressure":1013},"launch":{"speed":2650,"angle":1}})",
                    "atmosphere.pressure: 1013 inHg is outside the plausible 8.85899 inHg to 32.483 inHg (the air at "
                    "the surface is 300 to 1100 hPa: an inHg value given as hPa, or the reverse?); computed as given"},
        Implausible{"TemperatureFahrenheitAsCelsius",
                    R"({"body":{"mass":0.0459,"diameter":0.0427},"drag":{"cd":0.25},)"
                    R"("atmosphere":{"temperature":95},"launch":{"speed":70,"angle":12}})",
                    "atmosphere.temperature: 95 degC is outside the plausible -70 degC to 60 degC (outside the air "
                    "temperatures of the Earth's surface (degF given as degC?)); computed as given"},
        Implausible{"BallisticCoefficientTooLarge",
                    R"({"drag":{"model":"G7","bc":20},"launch":{"speed":800,"angle":1}})",
                    "drag.bc: 20 lb/in^2 is outside the plausible 0.05 lb/in^2 to 4 lb/in^2 (bullets have 0.1 to 1 "
                    "lb/in^2, artillery shells up to about 3); computed as given"},
        Implausible{"DragCoefficient",
                    R"({"body":{"mass":1,"diameter":0.1},"drag":{"cd":4},"launch":{"speed":50,"angle":30}})",
                    "drag.cd: 4 is outside the plausible 0 to 3 (a sphere has 0.1 to 0.5, a flat plate about 1.2, a "
                    "parachute up to 2.5); computed as given"},
        Implausible{"Gravity", R"({"gravity":200,"launch":{"speed":50,"angle":30}})",
                    "gravity: 200 m/s^2 is outside the plausible 1 m/s^2 to 30 m/s^2 (the Moon has 1.6 m/s^2, the "
                    "Earth 9.8, Jupiter 24.8); computed as given"}),
    [](const ::testing::TestParamInfo<Implausible>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace traj::test
