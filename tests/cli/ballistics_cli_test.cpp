// Compressible drag through the CLI: the mach column and max_mach, standard
// drag functions with a bare BC or a form factor, temperatures and pressures
// in both unit systems, and the keys --set and sweeps reach.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run_traj.hpp"

namespace traj::test {
namespace {

constexpr double kC15 = 340.293988026089;  // m/s, sqrt(1.4 * 287.05287 * 288.15): dry air at 15 degC

const std::string kBareBc = R"({"launch":{"speed":800,"angle":2},"drag":{"model":"G7","bc":0.305}})";

TEST(BallisticsCliTest, MachColumnAndMaxMach) {
  const RunResult r = run_traj({"run", "-"}, kBareBc);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_GT(ls.size(), 3u);
  // A bare BC knows no body: no re, no body C_D; the Mach number always.
  EXPECT_EQ(ls[0], "t,x,y,z,vx,vy,vz,speed,mach");
  EXPECT_NEAR(csv_value(ls[0], ls[1], "mach"), 800.0 / kC15, 1e-12);
  const RunResult s = run_traj({"summary", "-"}, kBareBc);
  ASSERT_EQ(s.rc, 0) << s.err;
  EXPECT_NEAR(field(s.out, "max_mach"), 800.0 / kC15, 1e-12) << s.out;  // at the muzzle
  // The CSV summary appends max_mach after total_impulse (then the final state's columns).
  const RunResult c = run_traj({"summary", "--format", "csv", "-"}, kBareBc);
  ASSERT_EQ(c.rc, 0) << c.err;
  const auto cl = lines(c.out);
  ASSERT_EQ(cl.size(), 2u);
  EXPECT_NE(cl[0].find(",terminal_velocity,max_mach,stability_factor,"), std::string::npos) << cl[0];
  EXPECT_NEAR(csv_value(cl[0], cl[1], "max_mach"), 800.0 / kC15, 1e-12);
  // Without drag there is no Mach column and no max_mach.
  const RunResult v = run_traj({"summary", "--format", "csv", "--set", "launch.speed=10"});
  ASSERT_EQ(v.rc, 0) << v.err;
  const auto vl = lines(v.out);
  ASSERT_EQ(vl.size(), 2u);
  EXPECT_TRUE(std::isnan(csv_value(vl[0], vl[1], "max_mach"))) << v.out;  // an empty field
}

TEST(BallisticsCliTest, BodyGivesReAndItsOwnCd) {
  // 140 gr, 0.264 in, G7 BC 0.305 lb/in^2: form factor i = m / (BC d^2) = 0.02 / (0.305 * 0.264^2).
  const std::string s =
      R"({"units":"english","launch":{"speed":2710},"body":{"mass":"140 gr","diameter":"0.264 in"},)"
      R"("drag":{"model":"G7","bc":0.305}})";
  const RunResult r = run_traj({"run", "-"}, s);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  EXPECT_EQ(ls[0], "t,x,y,z,vx,vy,vz,speed,re,cd,mach");
  const double i = 0.02 / (0.305 * 0.264 * 0.264);
  const double mach = 2710 * 0.3048 / kC15;
  EXPECT_NEAR(csv_value(ls[0], ls[1], "mach"), mach, 1e-12);
  // G7 between its rows 2.40 (0.2752) and 2.45 (0.2725): the monotone cubic stays between them.
  const double cd = csv_value(ls[0], ls[1], "cd") / i;
  EXPECT_LT(cd, 0.2752);
  EXPECT_GT(cd, 0.2725);
  // The same flight given by form factor instead of BC.
  const std::string by_ff =
      R"({"units":"english","launch":{"speed":2710},"body":{"mass":"140 gr","diameter":"0.264 in"},)"
      R"("drag":{"model":"G7","form_factor":)" + std::to_string(i) + "}}";
  const RunResult a = run_traj({"summary", "-"}, s), b = run_traj({"summary", "-"}, by_ff);
  ASSERT_EQ(a.rc, 0) << a.err;
  ASSERT_EQ(b.rc, 0) << b.err;
  EXPECT_NEAR(field(a.out, "range"), field(b.out, "range"), 1e-5 * field(a.out, "range"));  // i printed to 6 digits
}

TEST(BallisticsCliTest, TemperatureUnitsInBothSystems) {
  // Bare temperatures are degC (SI) and degF (English); strings take degC, degF, K.
  const auto mach_of = [](const std::vector<std::string>& args, const std::string& s) {
    const RunResult r = run_traj(args, s);
    EXPECT_EQ(r.rc, 0) << r.err;
    return field(r.out, "max_mach");
  };
  const std::string si = R"({"launch":{"speed":300},"drag":{"model":"G1","bc":0.3},"atmosphere":{"temperature":30}})";
  const std::string en =
      R"({"units":"english","launch":{"speed":"300 m/s"},"drag":{"model":"G1","bc":0.3},"atmosphere":{"temperature":86}})";
  const double c30 = std::sqrt(1.4 * 287.05287 * 303.15);
  EXPECT_NEAR(mach_of({"summary", "-"}, si), 300.0 / c30, 1e-12);
  EXPECT_NEAR(mach_of({"summary", "-"}, en), 300.0 / c30, 1e-12);  // 86 degF = 30 degC
  for (const char* t : {"atmosphere.temperature=\"303.15 K\"", "atmosphere.temperature=\"86 degF\""}) {
    EXPECT_NEAR(mach_of({"summary", "-", "--set", t}, si), 300.0 / c30, 1e-12) << t;
  }
  // Default: 15 degC in both systems.
  EXPECT_NEAR(mach_of({"summary", "-"}, kBareBc), 800.0 / kC15, 1e-12);
}

TEST(BallisticsCliTest, PressureAndHumidityGiveTheDensity) {
  // 29.92 inHg (English bare), 1013.25 hPa, 101325 (SI bare): the same air.
  const std::string base = R"({"launch":{"speed":800,"angle":2},"drag":{"model":"G7","bc":0.305}})";
  const RunResult a = run_traj({"summary", "-", "--set", "atmosphere.pressure=\"1013.25 hPa\""}, base);
  const RunResult b = run_traj({"summary", "-", "--set", "atmosphere.pressure=101325"}, base);
  const RunResult c = run_traj({"summary", "-", "--set", "atmosphere.density=1.2250"}, base);
  ASSERT_EQ(a.rc, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  // ISA sea level air: the book's 1.225 kg/m^3 to 4 digits.
  EXPECT_NEAR(field(a.out, "range"), field(c.out, "range"), 2e-4 * field(c.out, "range"));
  // Humid air is lighter and carries further; "50 %" is 0.5.
  const RunResult h = run_traj({"summary", "-", "--set", "atmosphere.pressure=101325", "--set",
                                "atmosphere.humidity=\"80 %\""}, base);
  const RunResult g = run_traj({"summary", "-", "--set", "atmosphere.pressure=101325", "--set",
                                "atmosphere.humidity=0.8"}, base);
  ASSERT_EQ(h.rc, 0) << h.err;
  EXPECT_EQ(h.out, g.out);
  EXPECT_GT(field(h.out, "range"), field(a.out, "range"));
}

TEST(BallisticsCliTest, SweepOverBallisticCoefficient) {
  const RunResult r = run_traj({"sweep", "-", "--vary", "drag.bc=0.2:0.4:0.1"}, kBareBc);
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 4u) << r.out;  // header and three points
  EXPECT_EQ(ls[0].rfind("drag.bc,", 0), 0u) << ls[0];
  EXPECT_EQ(csv_value(ls[0], ls[2], "drag.bc"), 0.3);
  // A higher BC flies further.
  EXPECT_LT(csv_value(ls[0], ls[1], "range"), csv_value(ls[0], ls[2], "range"));
  EXPECT_LT(csv_value(ls[0], ls[2], "range"), csv_value(ls[0], ls[3], "range"));
}

TEST(BallisticsCliTest, ShippedRifleScenarios) {
  for (const char* f : {"scenarios/rifle_308_g1.json", "scenarios/rifle_65cm_g7.json"}) {
    const RunResult r = run_traj({"summary", source_path(f)});
    ASSERT_EQ(r.rc, 0) << f << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    // On the target plane at 1000 yd: the shipped rifles have a target and no ground.
    EXPECT_NE(r.out.find("\"status\":\"target\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"impact\":null"), std::string::npos) << r.out;
    EXPECT_GT(field(r.out, "max_mach"), 2.3) << f;  // supersonic at the muzzle
    const std::string target = r.out.substr(r.out.find("\"target\":{"));
    EXPECT_NEAR(field(target, "distance"), 3000.0, 1e-9) << f;  // ft
    EXPECT_LT(field(target, "speed") * 0.3048 / kC15, 1.3) << f;  // below Mach 1.3 at 1000 yd
  }
}

}  // namespace
}  // namespace traj::test
