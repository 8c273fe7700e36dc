// Compressible drag: C_D(Mach) tables and the standard drag functions with a
// ballistic coefficient, against each other and against the textbook form
// of the standard retardation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <filesystem>
#include <fstream>
#include <string>

#include "force_model.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/tables.hpp"
#include "traj/solve.hpp"
#include "traj/terminal.hpp"

namespace traj {
namespace {

io::Scenario scenario(const std::string& json, const std::string& dir = "") {
  return io::parse_scenarios(json, io::SourceInfo{"test.json", dir}, {}).at(0);
}

Summary fly(const io::Scenario& s) { return solve(s.problem, SolveOptions{}, nullptr); }

// The two flights agree in every summary figure to `rel` (relative to the
// figure's scale).
void expect_same_flight(const Summary& a, const Summary& b, double rel) {
  EXPECT_EQ(a.status, b.status);
  ASSERT_TRUE(a.impact && b.impact && a.apex && b.apex);
  EXPECT_NEAR(*a.time_of_flight, *b.time_of_flight, rel * *a.time_of_flight);
  EXPECT_NEAR(*a.range, *b.range, rel * *a.range);
  EXPECT_NEAR(a.apex->x[1], b.apex->x[1], rel * std::fabs(a.apex->x[1]) + 1e-300);
  for (int i = 0; i < 6; ++i) {
    const double scale = i < 3 ? *a.range : velocity(a.impact->x).norm();
    EXPECT_NEAR(a.impact->x[i], b.impact->x[i], rel * scale) << "component " << i;
  }
}


// A rifle-like shot through Mach 2.5 .. 0.8: 850 m/s, 1 deg, from 30 m.
const std::string kLaunch = R"("launch":{"speed":850,"angle":1,"height":30})";

TEST(MachTableTest, ConstantTableEqualsConstantCd) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "mach_table_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir / "flat.csv");
    f << "mach,cd\n";
    for (int i = 0; i <= 50; ++i) f << 0.1 * i << ",0.31\n";
  }
  const TableCd t = io::load_cd_table((dir / "flat.csv").string());
  ASSERT_EQ(t.variable, CdVariable::mach);
  constexpr double kRel = 1e-12;  // the issue's bound, in the table's range
  for (double m = 0.0; m <= 5.0; m += 0.00731) EXPECT_NEAR(t.at_x(m), 0.31, kRel * 0.31) << m;

  const std::string body = R"("body":{"mass":0.0097,"diameter":0.00782})";
  const Summary table = fly(scenario("{" + kLaunch + "," + body + R"(,"drag":{"cd_table":"flat.csv"}})", dir.string()));
  const Summary constant = fly(scenario("{" + kLaunch + "," + body + R"(,"drag":{"cd":0.31}})"));
  ASSERT_EQ(constant.status, Status::impact);
  // The table goes through the general pass, the constant C_D through the fast
  // path: the same forces in another order, rounding apart.
  expect_same_flight(table, constant, kRel);
}

// BC = m / (i d^2): doubling the BC is halving C_D A / m, so G7 with BC 2b
// flies exactly as the G7 table on a body whose m / d^2 is 2b (i = 1), and as
// G7 with form factor 1/2 on a body with m / d^2 = b.
TEST(StandardDragTest, DoublingTheBcIsHalvingCdAOverM) {
  // The same physics by three routes (BC, table on the body, form factor) that
  // round differently; at rtol = atol = 1e-13 the integrator's error is below that.
  constexpr double kRel = 1e-10;
  const std::string tight = R"("solver":{"rtol":1e-13,"atol":1e-13})";
  const double m = 0.0097, d = 0.00782;  // kg, m
  const double b = m / (d * d);          // kg/m^2 (0.226 lb/in^2: a 150 gr .30 bullet of i = 1)
  const std::string g7_table = std::filesystem::path(TRAJ_SOURCE_DIR).append("data/g7.csv").string();
  char buf[512];
  std::snprintf(buf, sizeof buf, R"({%s,%s,"drag":{"model":"G7","bc":"%.17g kg/m^2"}})", kLaunch.c_str(), tight.c_str(), 2 * b);
  const Summary by_bc = fly(scenario(buf));
  std::snprintf(buf, sizeof buf, R"({%s,%s,"body":{"mass":%.17g,"diameter":%.17g},"drag":{"cd_table":"%s"}})",
                kLaunch.c_str(), tight.c_str(), 2 * m, d, g7_table.c_str());
  const Summary by_table = fly(scenario(buf));
  std::snprintf(buf, sizeof buf, R"({%s,%s,"body":{"mass":%.17g,"diameter":%.17g},"drag":{"model":"G7","form_factor":0.5}})",
                kLaunch.c_str(), tight.c_str(), m, d);
  const Summary by_form_factor = fly(scenario(buf));
  ASSERT_EQ(by_bc.status, Status::impact);
  expect_same_flight(by_bc, by_table, kRel);
  expect_same_flight(by_bc, by_form_factor, kRel);
  // And the BC matters: half of it falls measurably shorter.
  std::snprintf(buf, sizeof buf, R"({%s,"drag":{"model":"G7","bc":"%.17g kg/m^2"}})", kLaunch.c_str(), b);
  EXPECT_LT(fly(scenario(buf)).range.value(), 0.9 * by_bc.range.value());
}

// The retardation as ballistics texts write it, a = (rho / rho0) K C_D(M) v^2 / BC
// with v in ft/s, BC in lb/in^2, rho0 = 0.0764742 lb/ft^3 (the ICAO sea level,
// 1.2250 kg/m^3) and K = rho0 pi / (8 * 144) = 2.08551e-4 (1/ft, per lb/in^2):
// the same deceleration as traj's rho v^2 C_D pi / (8 BC) in SI.
TEST(StandardDragTest, RetardationMatchesTheBallisticsForm) {
  constexpr double kRel = 1e-5;  // K is published to 6 digits
  const io::Scenario s = scenario(
      R"({"units":"english","launch":{"speed":2650},"drag":{"model":"G1","bc":0.462},)"
      R"("atmosphere":{"temperature":59,"pressure":"29.9213 inHg"}})");
  EXPECT_NEAR(s.problem.atmosphere.constant.density, 1.2250, 1e-4);
  const System sys(s.problem);
  const StateVec x0 = make_state(s.problem.launch.position, s.problem.launch.velocity, s.problem.body.mass);
  const double a_si = -sys(0.0, x0, sys.launch_mode())[3];  // m/s^2, drag alone along x
  const double v_ft = 2650.0, mach = 2650.0 * 0.3048 / s.problem.atmosphere.constant.speed_of_sound;
  const double cd = io::standard_drag_function("G1")->at_x(mach);
  const double rho_ratio = s.problem.atmosphere.constant.density / 1.2250;
  const double a_ft = rho_ratio * 2.08551e-4 * cd * v_ft * v_ft / 0.462;
  EXPECT_NEAR(a_si / 0.3048, a_ft, kRel * a_ft);
  // With air at twice the density the deceleration doubles (no fixed reference density).
  io::Scenario dense = s;
  dense.problem.atmosphere.constant.density *= 2.0;
  const System dense_sys(dense.problem);
  EXPECT_NEAR(-dense_sys(0.0, x0, dense_sys.launch_mode())[3], 2.0 * a_si, 1e-12 * a_si);
}

TEST(StandardDragTest, TerminalVelocityBalancesGravity) {
  // A G7 body falling: rho v^2 C_D(M) pi / (8 BC) = g at the terminal speed.
  const io::Scenario s = scenario(R"({"launch":{"speed":0,"height":20000},"drag":{"model":"G7","bc":0.305}})");
  const Summary sum = fly(s);
  ASSERT_TRUE(sum.terminal_velocity.has_value());
  const double v = *sum.terminal_velocity;
  const AirState& air = s.problem.atmosphere.constant;
  const double bc = 0.305 * 703.0695796391593;  // kg/m^2
  const double a = air.density * v * v * io::standard_drag_function("G7")->at_x(v / air.speed_of_sound) *
                   std::numbers::pi / (8.0 * bc);
  EXPECT_NEAR(a, s.problem.gravity, 1e-9 * s.problem.gravity);
  EXPECT_NEAR(velocity(sum.impact.value().x).norm(), v, 1e-3 * v);  // 20 km is enough to reach it
}

}  // namespace
}  // namespace traj
