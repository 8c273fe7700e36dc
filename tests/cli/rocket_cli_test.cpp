// Rockets and mass_rate through the executable: shipped scenarios, columns,
// summary fields, and bad rocket parameters and motor files (exit 2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <sstream>
#include <vector>

#include "run_traj.hpp"

namespace traj::test {
namespace {

TEST(RocketCliTest, ConstantBurnSummaryHasBurnout) {
  const RunResult r = run_traj({"summary", source_path("scenarios/rocket_constant_burn.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  // v_b = u ln(m0/m_b) - g t_b, h_b = u t_b - (u m_b / m') ln(m0/m_b) - g t_b^2 / 2 (vertical, no drag).
  const double u = 2000.0, m0 = 100.0, rate = 2.0, tb = 20.0, g = 9.8, mb = m0 - rate * tb;
  constexpr double kDefaultRel = 1e-9;  // docs/physics.md "Integrators": the default's documented accuracy
  const std::size_t b = r.out.find("\"burnout\":");
  EXPECT_EQ(field(r.out, "time", b), tb) << r.out;
  const double vb = u * std::log(m0 / mb) - g * tb, hb = u * tb - u * mb / rate * std::log(m0 / mb) - g * tb * tb / 2.0;
  EXPECT_NEAR(field(r.out, "speed", b), vb, vb * kDefaultRel) << r.out;
  EXPECT_NEAR(field(r.out, "altitude", b), hb, hb * kDefaultRel) << r.out;
  EXPECT_NE(r.out.find("\"total_impulse\":80000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"solver\":\"numeric\""), std::string::npos);
}

TEST(RocketCliTest, EnglishUnitsSameRocket) {
  // The SI rocket written with explicit units in an English scenario: burnout 825.65124753 m/s = 2708.8296 ft/s.
  const RunResult r = run_traj(
      {"summary", "-"},
      R"({"units":"english","gravity":"9.8 m/s^2","body":{"mass":"60 kg"},)"
      R"("rocket":{"propellant_mass":"40 kg","burn_rate":"2 kg/s","exhaust_velocity":"2000 m/s"}})");
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::string key = "\"burnout\":{\"time\":20,\"speed\":";
  const std::size_t at = r.out.find(key);
  ASSERT_NE(at, std::string::npos) << r.out;
  const double speed = std::stod(r.out.substr(at + key.size()));
  EXPECT_NEAR(speed, 825.6512475319814 / 0.3048, 1e-6) << r.out;  // ft/s
  EXPECT_NE(r.out.find("\"total_impulse\":17984.7"), std::string::npos) << r.out;  // 80000 N s in lb s
}

TEST(RocketCliTest, CsvHasMassAndThrustColumns) {
  const RunResult r = run_traj({"run", source_path("scenarios/rocket_constant_burn.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_GT(ls.size(), 3u);
  EXPECT_EQ(ls[0], "t,x,y,z,vx,vy,vz,speed,mass,thrust,event");
  EXPECT_EQ(ls[1], "0,0,0,0,0,0,0,0,100,4000,liftoff");
  // The rail exit gets its own row between the grid's samples.
  ASSERT_EQ(split_csv(ls[2]).size(), 11u) << ls[2];
  EXPECT_EQ(split_csv(ls[2]).back(), "rail_exit") << ls[2];
  // t = 0.5 s: 1 kg burned (mass from dense output, good to the integrator tolerance).
  constexpr double kMassTol = 1e-9;  // kg
  const auto half = std::find_if(ls.begin(), ls.end(), [](const std::string& l) { return l.rfind("0.5,", 0) == 0; });
  ASSERT_NE(half, ls.end());
  EXPECT_NEAR(csv_value(ls[0], *half, "mass"), 99.0, kMassTol) << *half;
  EXPECT_NEAR(csv_value(ls[0], *half, "thrust"), 4000.0, 0.0) << *half;
  EXPECT_EQ(split_csv(*half).back(), "") << *half;
}

TEST(RocketCliTest, ModelRocketOnDemoMotor) {
  const RunResult r = run_traj({"summary", source_path("scenarios/model_rocket.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"total_impulse\":15.77"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"rail_exit\":{"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"liftoff_time\":0.0099"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"status\":\"impact\""), std::string::npos) << r.out;
}

TEST(RocketCliTest, RealMotorFromSharedDir) {
  const std::string motor = std::string(TRAJ_SHARED_DIR) + "/motors/Estes_C6.eng";
  const RunResult r = run_traj({"summary", "-"}, R"({"body":{"mass":0.05},"rocket":{"motor":")" + motor + R"("}})");
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_NE(r.out.find("\"total_impulse\":8.81"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"burnout\":{\"time\":1.86,"), std::string::npos) << r.out;
}

TEST(RocketCliTest, NoLiftoffIsAStatus) {
  const RunResult r = run_traj(
      {"summary", "-"}, R"({"body":{"mass":90},"rocket":{"propellant_mass":10,"burn_rate":1,"exhaust_velocity":500}})");
  ASSERT_EQ(r.rc, 5) << r.err;  // incomplete: the question (how high, how far) has no answer
  EXPECT_NE(r.err.find("incomplete (no_liftoff): the rocket never lifts off"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\"status\":\"no_liftoff\""), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("liftoff_time"), std::string::npos) << r.out;
}

TEST(RocketCliTest, MassRateScenario) {
  const RunResult r = run_traj({"run", source_path("scenarios/mass_rate_hailstone.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_GT(ls.size(), 2u);
  EXPECT_EQ(ls[0], "t,x,y,z,vx,vy,vz,speed,mass");
  const double mass = std::stod(ls[2].substr(ls[2].rfind(',') + 1));
  EXPECT_NEAR(mass, 0.010 + 0.002 * 0.5, 1e-15) << ls[2];  // kg: 0.010 kg + 0.002 kg/s * 0.5 s
}

struct BadRocket {
  const char* name;
  std::string json;
  const char* message;
};

void PrintTo(const BadRocket& b, std::ostream* os) { *os << b.name; }

class BadRocketTest : public ::testing::TestWithParam<BadRocket> {};

TEST_P(BadRocketTest, ExitTwoNamingTheKey) {
  const BadRocket& b = GetParam();
  const RunResult r = run_traj({"summary", "-"}, b.json);
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
}

const BadRocket kBadRockets[] = {
    {"ZeroBurnRate", R"({"body":{"mass":1},"rocket":{"propellant_mass":1,"burn_rate":0,"exhaust_velocity":100}})",
     "rocket.burn_rate: must be > 0, got 0 kg/s"},
    {"NegativeBurnRate", R"({"body":{"mass":1},"rocket":{"propellant_mass":1,"burn_rate":-1,"exhaust_velocity":100}})",
     "rocket.burn_rate: must be > 0"},
    {"ThrustOverflows", R"({"body":{"mass":1},"rocket":{"propellant_mass":1,"burn_rate":1e300,"exhaust_velocity":1e300}})",
     "rocket.burn_rate: burn_rate * exhaust_velocity (the thrust) is not finite"},
    {"ZeroExhaust", R"({"body":{"mass":1},"rocket":{"propellant_mass":1,"burn_rate":1,"exhaust_velocity":0}})",
     "rocket.exhaust_velocity: must be > 0, got 0 m/s"},
    {"NegativeIsp", R"({"body":{"mass":1},"rocket":{"propellant_mass":1,"burn_rate":1,"isp":-200}})",
     "rocket.isp: must be > 0"},
    {"BothExhaustAndIsp", R"({"body":{"mass":1},"rocket":{"propellant_mass":1,"burn_rate":1,"isp":200,"exhaust_velocity":100}})",
     "rocket.exhaust_velocity: give exactly one of exhaust_velocity, isp"},
    {"PropellantOverMass", R"({"rocket":{"initial_mass":10,"propellant_mass":12,"burn_rate":1,"exhaust_velocity":100}})",
     "rocket.propellant_mass: must be less than initial_mass 10 kg, got 12 kg"},
    {"BurnsAllTheMass", R"({"rocket":{"initial_mass":10,"burn_time":10,"burn_rate":1,"exhaust_velocity":100}})",
     "rocket.burn_time: burns 10 kg, not less than the initial mass 10 kg"},
    {"BurnTimeOverPropellant", R"({"body":{"mass":5},"rocket":{"propellant_mass":2,"burn_time":3,"burn_rate":1,"exhaust_velocity":100}})",
     "rocket.burn_time: burns 3 kg at burn_rate 1 kg/s, more than propellant_mass 2 kg"},
    {"MassTwice", R"({"body":{"mass":5},"rocket":{"initial_mass":10,"burn_time":3,"burn_rate":1,"exhaust_velocity":100}})",
     "rocket.initial_mass: give rocket.initial_mass, or body.mass"},
    {"NoBurnEnd", R"({"rocket":{"initial_mass":10,"burn_rate":1,"exhaust_velocity":100}})",
     "rocket.burn_time: required with initial_mass"},
    {"NoBurnRate", R"({"body":{"mass":1},"rocket":{"propellant_mass":1,"exhaust_velocity":100}})",
     "rocket.burn_rate: required"},
    {"NoMass", R"({"rocket":{"propellant_mass":1,"burn_rate":1,"exhaust_velocity":100}})", "rocket.initial_mass: required"},
    {"UnknownKey", R"({"body":{"mass":1},"rocket":{"propelant_mass":1}})",
     "rocket.propelant_mass: unknown key (did you mean \"propellant_mass\"?)"},
    {"NegativeRail", R"({"body":{"mass":1},"rocket":{"propellant_mass":1,"burn_rate":1,"exhaust_velocity":100,"rail_length":-1}})",
     "rocket.rail_length: must be >= 0"},
    {"Downward", R"({"body":{"mass":1},"launch":{"angle":0},"rocket":{"propellant_mass":1,"burn_rate":1,"exhaust_velocity":100}})",
     "launch.angle: a rocket launched from the impact plane must point upwards"},
    {"MotorAndBurnRate", R"({"body":{"mass":1},"rocket":{"motor":"x.eng","burn_rate":1}})",
     "rocket.burn_rate: not used with motor"},
    {"MotorWithoutBody", R"({"rocket":{"motor":"x.eng"}})", "body.mass: required with rocket.motor"},
    {"MotorWrongType", R"({"body":{"mass":1},"rocket":{"motor":"/no/such/motor.txt"}})",
     "unknown motor file type \".txt\""},
    {"RocketAndMassRate", R"({"body":{"mass":1},"rocket":{"propellant_mass":1,"burn_rate":1,"exhaust_velocity":100},"mass_rate":{"rate":1}})",
     "mass_rate: not used with rocket"},
    {"MassRateZero", R"({"body":{"mass":1},"launch":{"speed":1},"mass_rate":{"rate":0}})", "mass_rate.rate: must not be 0"},
    {"MassRateShedsNoFloor", R"({"body":{"mass":1},"launch":{"speed":1},"mass_rate":{"rate":-0.1}})",
     "mass_rate.min_mass: required when rate < 0"},
    {"MassRateShedsAll", R"({"body":{"mass":1},"launch":{"speed":1},"mass_rate":{"rate":-0.1,"duration":10}})",
     "mass_rate.duration: sheds 1 kg, all of body.mass 1 kg"},
    {"MassRateFloorTooHigh", R"({"body":{"mass":1},"launch":{"speed":1},"mass_rate":{"rate":-0.1,"min_mass":2}})",
     "mass_rate.min_mass: must be > 0 and < body.mass 1 kg, got 2 kg"},
    {"MassRateNoBody", R"({"launch":{"speed":1},"mass_rate":{"rate":0.1}})", "body.mass: required with mass_rate"},
};

INSTANTIATE_TEST_SUITE_P(Cli, BadRocketTest, ::testing::ValuesIn(kBadRockets),
                         [](const auto& info) { return std::string(info.param.name); });

// Broken motor files: the error names the motor file and line; exit 2, nothing on stdout.
TEST(RocketCliTest, BadMotorFilesNameFileAndLine) {
  struct Case {
    const char* file;
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"nonincreasing.eng", "; x\nX 18 70 3 0.01 0.02 M\n0.1 5\n0.1 6\n0.2 0\n", "nonincreasing.eng:4: times must increase strictly"},
      {"negative.eng", "X 18 70 3 0.01 0.02 M\n0.1 -5\n", "negative.eng:2: thrust must be >= 0"},
      {"shortheader.eng", "X 18 70 3 0.01\n0.1 5\n", "shortheader.eng:1: header needs 7 fields"},
      {"text.eng", "X 18 70 3 0.01 0.02 M\n0.1 five\n", "text.eng:2: thrust \"five\" is not a number"},
      {"bad.rse", "<engine code=\"Z\" dia=\"18\" len=\"70\" propWt=\"3\" initWt=\"10\">\n<eng-data t=\"0.1\" f=\"-2\"/>\n</engine>",
       "bad.rse:2: thrust must be >= 0"},
  };
  const auto dir = std::filesystem::temp_directory_path() / "traj_rocket_cli_motors";
  std::filesystem::create_directories(dir);
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const auto path = dir / c.file;
    std::ofstream(path) << c.text;
    const RunResult r =
        run_traj({"run", "-"}, R"({"body":{"mass":0.05},"rocket":{"motor":")" + path.string() + R"("}})");
    EXPECT_EQ(r.rc, 2) << r.err;
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(path.string()), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace traj::test

namespace traj::test {
namespace {

// The summary CSV carries the rocket figures as named columns.
TEST(RocketCliTest, SummaryCsvHasBurnoutColumns) {
  const RunResult r = run_traj({"summary", "--format", "csv", source_path("scenarios/rocket_constant_burn.json")});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 2u);
  auto col = [&](const std::string& name) { return csv_value(ls[0], ls[1], name); };
  EXPECT_NEAR(col("burnout_time"), 20.0, 1e-12);
  EXPECT_NEAR(col("burnout_speed"), 825.6512475319814, 1e-9 * 825.65);  // u ln(m0/m1) - g t
  EXPECT_NEAR(col("burnout_mass"), 60.0, 1e-9);
  EXPECT_NEAR(col("total_impulse"), 80000.0, 1e-6);  // N s
}

}  // namespace
}  // namespace traj::test
