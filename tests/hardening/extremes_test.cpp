// Numerical extremes: each run must end with a status, in bounded time, and
// print only finite numbers (nulls only when the status is non_finite).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "output_check.hpp"
#include "run_traj.hpp"

namespace traj::test {
namespace {

// Far above the Release times (< 1 s each); ASan builds are ~5x slower.
constexpr double kWallSeconds = 60.0;

struct Extreme {
  const char* name;
  const char* scenario;
  std::vector<std::string> statuses;  // any of these
};

void PrintTo(const Extreme& e, std::ostream* os) { *os << e.name; }

// Runs summary (JSON, CSV) and run (CSV, JSON); returns the summary object.
nlohmann::json run_all(const Extreme& e) {
  nlohmann::json summary;
  const auto start = std::chrono::steady_clock::now();
  const RunResult s = run_traj({"summary", "-"}, e.scenario);
  const auto js = json_lines(s.out);
  if (js.size() != 1) {
    ADD_FAILURE() << s.out;
    return summary;
  }
  summary = js[0];
  const std::string status = summary.value("status", "");
  // A run that could not finish says so: exit 5 and one warning line (docs/scenario-format.md "Exit codes and warnings").
  const bool incomplete = status == "non_finite" || status == "step_underflow" || status == "no_liftoff" ||
                          (status == "max_steps" && std::string(e.scenario).find("max_steps") == std::string::npos) ||
                          (status == "max_time" && std::string(e.scenario).find("max_time") == std::string::npos);
  const int want = incomplete ? 5 : 0;
  EXPECT_EQ(s.rc, want) << s.err;
  // Besides: a warning line for each value outside its plausible range, and for a flight that ends at launch.
  std::size_t said_incomplete = 0;
  for (const std::string& l : lines(s.err)) {
    EXPECT_EQ(l.rfind("traj: warning: -: ", 0), 0u) << l;
    if (l.find(": incomplete (") != std::string::npos) {
      ++said_incomplete;
    } else {
      EXPECT_TRUE(l.find(" is outside the plausible ") != std::string::npos ||
                  l.find(": the flight ends at launch: ") != std::string::npos)
          << l;
    }
  }
  EXPECT_EQ(said_incomplete, incomplete ? 1u : 0u) << s.err;
  EXPECT_NE(std::find(e.statuses.begin(), e.statuses.end(), status), e.statuses.end()) << "status " << status;
  const bool degraded = status == "non_finite";
  expect_finite_summary(summary, "summary");

  const RunResult csv = run_traj({"summary", "--format", "csv", "-"}, e.scenario);
  EXPECT_EQ(csv.rc, want) << csv.err;
  EXPECT_EQ(lines(csv.out).size(), 2u);
  EXPECT_EQ(csv.out.find("nan"), std::string::npos) << csv.out;
  EXPECT_EQ(csv.out.find("inf"), std::string::npos) << csv.out;

  const RunResult rc = run_traj({"run", "-"}, e.scenario);
  EXPECT_EQ(rc.rc, want) << rc.err;
  EXPECT_GE(expect_finite_csv(rc.out, degraded), 1u);

  const RunResult rj = run_traj({"run", "--format", "json", "-"}, e.scenario);
  EXPECT_EQ(rj.rc, want) << rj.err;
  for (const auto& j : json_lines(rj.out)) {
    expect_finite_summary(j["summary"], "run.summary");
    expect_finite_json(j["trajectory"], degraded, "run.trajectory");
  }

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(wall, kWallSeconds);
  return summary;
}

class ExtremeTest : public ::testing::TestWithParam<Extreme> {};

TEST_P(ExtremeTest, EndsWithStatusAndFiniteNumbers) { run_all(GetParam()); }

#define BALL R"("body":{"mass":0.145,"diameter":0.074})"
const Extreme kExtremes[] = {
    {"SpeedZeroVacuum", R"({"launch":{"speed":0}})", {"impact"}},
    {"SpeedZeroDrag", R"({"launch":{"speed":0},)" BALL R"(,"drag":{"cd":0.5}})", {"impact"}},
    {"SpeedZeroFromHeightDrag", R"({"launch":{"speed":0,"height":20},)" BALL R"(,"drag":{"cd":0.5}})", {"impact"}},
    {"AnglePlus90Vacuum", R"({"launch":{"speed":50,"angle":90}})", {"impact"}},
    {"AnglePlus90Drag", R"({"launch":{"speed":50,"angle":90},)" BALL R"(,"drag":{"cd":0.5}})", {"impact"}},
    {"AngleMinus90FromHeight", R"({"launch":{"speed":50,"angle":-90,"height":100},)" BALL R"(,"drag":{"cd":0.5}})",
     {"impact"}},
    {"AngleMinus90AtTarget", R"({"launch":{"speed":50,"angle":-90},)" BALL R"(,"drag":{"cd":0.5}})", {"impact"}},
    {"EnormousDrag", R"({"launch":{"speed":50,"angle":45,"height":10},"body":{"mass":1e-3,"diameter":0.1},"drag":{"cd":1e6},"solver":{"max_time":60}})",
     {"max_time"}},
    {"TinyMassDefaultMinStep", R"({"launch":{"speed":50,"angle":45,"height":10},"body":{"mass":1e-12,"diameter":0.1},"drag":{"cd":0.5}})",
     {"step_underflow"}},
    {"TinyMassSmallMinStep", R"({"launch":{"speed":50,"angle":45,"height":10},"body":{"mass":1e-12,"diameter":0.1},"drag":{"cd":0.5},"solver":{"min_step":1e-20,"max_time":1e-3}})",
     {"max_time"}},
    {"MillionSecondFlight", R"({"launch":{"speed":0,"height":30000},"gravity":1e-6,)" BALL R"(,"drag":{"cd":0.5},"solver":{"max_time":1e6}})",
     {"max_time"}},
    {"NearMillionSecondImpact", R"({"launch":{"speed":0,"height":10000},"gravity":1e-6,)" BALL R"(,"drag":{"cd":0.5},"solver":{"max_time":1e6}})",
     {"impact"}},
    {"StiffLongFlightMaxSteps", R"({"launch":{"speed":0,"height":10},"body":{"mass":1},"drag":{"linear":1e4},"solver":{"max_time":1e6,"max_steps":100000}})",
     {"max_steps"}},
    {"TolerancesAtEpsilon", R"({"launch":{"speed":50,"angle":45},)" BALL R"(,"drag":{"cd":0.5},"solver":{"rtol":1e-15,"atol":1e-15}})",
     {"impact", "step_underflow"}},
    {"TolerancesAtEpsilonLongFlight", R"({"launch":{"speed":0,"height":1e5},"gravity":1e-6,)" BALL R"(,"drag":{"cd":0.5},"solver":{"max_time":1e6,"rtol":1e-15,"atol":1e-15}})",
     {"max_time", "step_underflow"}},
    {"Rk4TinyStep", R"({"launch":{"speed":50,"angle":45},)" BALL R"(,"drag":{"cd":0.5},"solver":{"method":"rk4","dt":1e-9,"max_steps":200000}})",
     {"max_steps"}},
    {"TinyGravityVacuum", R"({"launch":{"speed":50,"angle":45},"gravity":1e-300})", {"impact"}},
    {"HugeSpeedDrag", R"({"launch":{"speed":1e300,"angle":45},)" BALL R"(,"drag":{"cd":0.5}})", {"non_finite"}},
    {"NoAirFarAbove", R"({"launch":{"speed":0,"height":1e8},)" BALL R"(,"drag":{"cd":"smooth_sphere"},"atmosphere":{"model":"isa"}})",
     {"impact"}},  // the default max_time covers the vacuum fall
    {"IntervalLongerThanFlight", R"({"launch":{"speed":50,"angle":45},"output":{"interval":1000}})", {"impact"}},
    // Standard drag functions and the air behind the Mach number at their extremes.
    {"TinyBallisticCoefficient", R"({"launch":{"speed":800,"angle":2},"drag":{"model":"G7","bc":"1e-300 lb/in^2"}})",
     {"step_underflow", "non_finite"}},
    {"HugeBallisticCoefficient", R"({"launch":{"speed":800,"angle":2},"drag":{"model":"G1","bc":1e300}})", {"impact"}},
    {"AirNearAbsoluteZero", R"({"launch":{"speed":800,"angle":2},"drag":{"model":"G7","bc":0.3},"atmosphere":{"temperature":"1e-300 K"}})",
     {"impact"}},  // Mach 1e152: held at the table's end
    {"AirHotterThanAnyStar", R"({"launch":{"speed":800,"angle":2},)" BALL R"(,"drag":{"model":"G7","bc":0.3},"atmosphere":{"temperature":"1e300 K"}})",
     {"impact"}},  // Sutherland's viscosity overflows: Re is 0, never nan
    {"CrushingPressure", R"({"launch":{"speed":800,"angle":2},"drag":{"model":"G7","bc":0.3},"atmosphere":{"pressure":1e300}})",
     {"step_underflow", "non_finite"}},
    {"MachTableFlight", R"({"launch":{"speed":800,"angle":2},)" BALL R"(,"drag":{"cd_table":")" TRAJ_SOURCE_DIR R"(/data/g7.csv"}})",
     {"impact"}},
    // The Earth's rotation and the twist at their extremes.
    {"EarthSpinningWildly", R"({"launch":{"speed":800,"angle":45},"earth":{"latitude":45,"azimuth":90,"rotation":1e300}})",
     {"step_underflow", "non_finite"}},
    {"EarthBarelyTurning", R"({"launch":{"speed":800,"angle":45},"earth":{"latitude":-90,"azimuth":1e300,"rotation":1e-300}})",
     {"impact"}},
    {"TwistOfAnAtom", R"({"launch":{"speed":800,"angle":2},"body":{"mass":0.01,"diameter":0.0078,"length":0.03,"twist":1e-300},"drag":{"model":"G7","bc":0.3}})",
     {"non_finite"}},  // Sg overflows: said so, and no inf printed
    {"WindSegmentsFarApart", R"({"launch":{"speed":800,"angle":2},"drag":{"model":"G7","bc":0.3},"wind":{"segments":[{"until":1e-300,"speed":1e300,"from":90},{"until":1e300,"speed":3,"from":1e300}]}})",
     {"non_finite", "step_underflow"}},  // the 1e300 wind blows at the muzzle (x = 0 < 1e-300)
    // The uncertainty scales at their extremes.
    {"CdScaledToNothing", R"({"launch":{"speed":800,"angle":2},)" BALL R"(,"drag":{"model":"G7","bc":0.3,"cd_scale":1e-300}})",
     {"impact"}},
    {"CdScaledEnormous", R"({"launch":{"speed":800,"angle":2},)" BALL R"(,"drag":{"cd":0.3,"cd_scale":1e300}})",
     {"step_underflow", "non_finite"}},
    {"ThrustScaledToNothing", R"({"body":{"mass":0.08,"diameter":0.034},"drag":{"cd":0.5},"rocket":{"motor":")" TRAJ_SOURCE_DIR R"(/data/motors/traj_demo_D10.eng","thrust_scale":1e-300}})",
     {"no_liftoff"}},
};
#undef BALL

INSTANTIATE_TEST_SUITE_P(Hardening, ExtremeTest, ::testing::ValuesIn(kExtremes),
                         [](const auto& info) { return std::string(info.param.name); });

const Extreme& extreme(const std::string& name) {
  for (const Extreme& e : kExtremes)
    if (name == e.name) return e;
  throw std::runtime_error("no extreme " + name);
}

// Values, not only statuses: what the physics says at these extremes.
constexpr double kRel = 1e-6;  // relative agreement with the closed form / terminal speed

TEST(ExtremeValuesTest, VerticalShotHasZeroRangeAndVacuumApex) {
  const auto s = run_all(extreme("AnglePlus90Vacuum"));
  EXPECT_EQ(s["range"].get<double>(), 0.0);
  EXPECT_NEAR(s["apex"]["height"].get<double>(), 50.0 * 50.0 / (2 * 9.8), 1e-9);
  EXPECT_NEAR(s["impact"]["angle_deg"].get<double>(), 90.0, 1e-12);
}

TEST(ExtremeValuesTest, EnormousDragFallsAtTerminalSpeed) {
  const auto s = run_all(extreme("EnormousDrag"));
  const double vt = s["terminal_velocity"].get<double>();
  EXPECT_LT(vt, 2e-3);  // m/s: sqrt(m g / (rho A cd / 2)) = 1.43e-3
  EXPECT_TRUE(s["impact"].is_null());  // stopped by max_time, still falling
  EXPECT_NEAR(s["final"]["speed"].get<double>(), vt, kRel * vt);
}

TEST(ExtremeValuesTest, MillionSecondFlightReachesTerminalSpeed) {
  const auto s = run_all(extreme("MillionSecondFlight"));
  EXPECT_TRUE(s["time_of_flight"].is_null());  // stopped by max_time: no impact
  EXPECT_EQ(s["final"]["time"].get<double>(), 1e6);
  const double vt = s["terminal_velocity"].get<double>();
  EXPECT_NEAR(s["final"]["speed"].get<double>(), vt, kRel * vt);
}

TEST(ExtremeValuesTest, NearMillionSecondImpactIsOnTheGround) {
  const auto s = run_all(extreme("NearMillionSecondImpact"));
  EXPECT_EQ(s["impact"]["y"].get<double>(), 0.0);
  // Falling from rest against constant-Cd quadratic drag: h = (vt^2/g) ln cosh(g t / vt),
  // so t = (vt/g) acosh(exp(h g / vt^2)); h = 1e4 m, g = 1e-6 m/s^2.
  const double vt = s["terminal_velocity"].get<double>(), g = 1e-6, h = 1e4;
  const double t = vt / g * std::acosh(std::exp(h * g / (vt * vt)));
  EXPECT_NEAR(s["time_of_flight"].get<double>(), t, kRel * t);
}

TEST(ExtremeValuesTest, OverflowingVacuumFlightIsNonFiniteAndNotSampled) {
  const char* scenario = R"({"launch":{"speed":1e300,"angle":45}})";
  const RunResult s = run_traj({"summary", "-"}, scenario);
  ASSERT_EQ(s.rc, 5) << s.err;  // incomplete: the warning names the reason
  EXPECT_NE(s.err.find("incomplete (non_finite)"), std::string::npos) << s.err;
  const auto j = json_lines(s.out).at(0);
  EXPECT_EQ(j["status"], "non_finite");  // says why time_of_flight and range are null
  EXPECT_TRUE(j["time_of_flight"].is_null());
  expect_finite_json(j, true, "summary");
  const RunResult r = run_traj({"run", "-"}, scenario);
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("cannot sample the flight: its duration overflows"), std::string::npos) << r.err;
}

TEST(ExtremeValuesTest, DefaultIntervalStaysUnderTheRowLimit) {
  // A drag run allowed 1e6 s: the default interval grows so max_time / interval <= 1e7.
  const RunResult r = run_traj({"run", "-"}, extreme("StiffLongFlightMaxSteps").scenario);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_GE(ls.size(), 3u);
  EXPECT_EQ(ls[2].rfind("0.2,", 0), 0u) << ls[2];  // 1e6 s / 1e7 rows = 0.1 s, up to the next 1-2-5 step
}

TEST(ExtremeValuesTest, EpsilonTolerancesAgreeWithDefault) {
  const auto tight = run_all(extreme("TolerancesAtEpsilon"));
  const RunResult r = run_traj(
      {"summary", "-"}, R"({"launch":{"speed":50,"angle":45},"body":{"mass":0.145,"diameter":0.074},"drag":{"cd":0.5}})");
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto normal = json_lines(r.out).at(0);
  if (tight["status"] == "impact") {
    EXPECT_NEAR(tight["range"].get<double>(), normal["range"].get<double>(), 1e-8 * normal["range"].get<double>());
  }
}

TEST(ExtremeValuesTest, NoAirHasNoTerminalSpeed) {
  const auto s = run_all(extreme("NoAirFarAbove"));
  EXPECT_FALSE(s.contains("terminal_velocity")) << s.dump();  // density 0: no speed balances gravity
}

TEST(ExtremeValuesTest, IntervalLongerThanFlightGivesLaunchAndImpactRows) {
  const RunResult r = run_traj({"run", "-"}, extreme("IntervalLongerThanFlight").scenario);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 3u) << r.out;  // header, t = 0, impact
  EXPECT_EQ(ls[1].rfind("0,", 0), 0u);
  EXPECT_EQ(ls[2].rfind("7.2153753182", 0), 0u);
}

TEST(ExtremeValuesTest, TinyIntervalIsRefusedNotRun) {
  const auto start = std::chrono::steady_clock::now();
  const RunResult r = run_traj({"run", "--interval", "1e-9", "--set", "launch.speed=50", "--set", "launch.angle=45"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("--interval: 1e-09 s gives about 7.22e+09 rows"), std::string::npos) << r.err;
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
}

}  // namespace
}  // namespace traj::test
