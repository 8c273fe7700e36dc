// The shooters' frames through the CLI (issue 23): the target plane and its
// summary group, aiming at it, a rifle without a ground, Monte Carlo on the
// target plane with the rifle's zero, one unit per value (the echo of aim's
// distances, energy only with a mass, spin drift) and the top view's
// orientation. The line-of-sight table against an independent model is the
// ctest reference.line_of_sight (tests/reference/compare_line_of_sight.py).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"

namespace traj::test {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
constexpr double kIn = 0.0254, kYd = 0.9144;  // m
constexpr double kZeroTol = 1e-6;             // m, |drop| at a solved zero (or target aim)
constexpr double kSameHit = 1e-9;             // relative: one flight, printed twice

const std::string kRifle = source_path("scenarios/rifle_308_g1.json");  // zero 100 yd, target 1000 yd

json summary(const std::vector<std::string>& args) {
  std::vector<std::string> a{"summary"};
  a.insert(a.end(), args.begin(), args.end());
  const RunResult r = run_traj(a);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return json::parse(r.out);
}

// A rifle written from the docs, as a user would: 6.5 Creedmoor 140 gr, G7 BC 0.326, 200 yd zero,
// no launch height and no ground.
constexpr const char* kDocsRifle =
    R"({"units":"english","body":{"mass":"140 gr","diameter":"0.264 in"},"drag":{"model":"G7","bc":0.326},)"
    R"("launch":{"speed":2710,"sight_height":"1.5 in","zero":"200 yd"}})";

TEST(ShooterCliTest, ARifleFromTheDocsTabulatesTo1000Yards) {
  const RunResult r = run_traj({"table", "-", "--every", "100 yd", "--to", "1000 yd", "--format", "json"}, kDocsRifle);
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j.at("status"), "downrange");
  ASSERT_EQ(j.at("table").size(), 10u);
  EXPECT_EQ(j.at("table")[9].at("range"), 1000);
  EXPECT_LE(std::fabs(j.at("table")[1].at("drop").get<double>()) * kIn, kZeroTol);  // the 200 yd zero
  EXPECT_LT(j.at("table")[9].at("y").get<double>(), 0.0);  // below the launch height: no ground to stop it
}

TEST(ShooterCliTest, WithoutATargetOrGroundTheDefaultLimitSaysWhy) {
  const RunResult r = run_traj({"summary", "-"}, kDocsRifle);
  EXPECT_EQ(r.rc, 5) << r.err;
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("incomplete (max_time): stopped at the default solver.max_time"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a shooter's scenario has no ground (give target.distance for a target plane, or "
                       "target.height for a ground)"),
            std::string::npos)
      << r.err;
  // target.height written: the ground is back, the run lands (exit 0).
  const RunResult g = run_traj({"summary", "-", "--set", "target.height=0"}, kDocsRifle);
  EXPECT_EQ(g.rc, 0) << g.err;
  EXPECT_EQ(json::parse(g.out).at("status"), "impact");
}

TEST(ShooterCliTest, TheTargetIsTheTablesRowAtItsRange) {
  const json s = summary({kRifle});
  EXPECT_EQ(s.at("status"), "target");
  EXPECT_TRUE(s.at("impact").is_null());
  const json& t = s.at("target");
  EXPECT_DOUBLE_EQ(t.at("distance").get<double>(), 3000.0);  // ft
  // A level line of sight: the plate is the table's plane at 1000 yd.
  const RunResult r = run_traj({"table", kRifle, "--every", "1000 yd", "--to", "1000 yd", "--format", "json"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const json row = json::parse(r.out).at("table").at(0);
  for (const char* k : {"drop", "drop_moa", "drop_mil", "windage", "speed", "energy", "angle_deg"}) {
    const double a = t.at(k).get<double>(), b = row.at(k).get<double>();
    EXPECT_LE(std::fabs(a - b), kSameHit * std::max(1.0, std::fabs(b))) << k;
  }
  EXPECT_LE(std::fabs(t.at("time").get<double>() - row.at("t").get<double>()), 1e-12);
  // Uphill the plate stands across the line of fire at the slant range's point: D cos(look) downrange
  // (less the sight's offset, sight_height sin(look)).
  const json up = summary({kRifle, "--set", "launch.look_angle=30"});
  const double look = 30.0 * kPi / 180.0;
  EXPECT_NEAR(up.at("target").at("x").get<double>(), 3000.0 * std::cos(look) - 1.5 / 12.0 * std::sin(look), 1e-9);
}

TEST(ShooterCliTest, AimAtTheTargetStrikesItOnTheLineOfSight) {
  for (const char* look : {"0", "30", "-20"}) {
    const RunResult a = run_traj({"aim", kRifle, "--set", std::string("launch.look_angle=") + look});
    ASSERT_EQ(a.rc, 0) << a.err;
    const json j = json::parse(a.out);
    EXPECT_EQ(j.at("solve"), "target");
    EXPECT_EQ(j.at("status"), "hit");
    EXPECT_LE(j.at("miss").get<double>() * 0.3048, kZeroTol) << look;
    // Flown at that elevation the summary's hit is on the line of sight.
    char angle[64];
    std::snprintf(angle, sizeof angle, "%.17g", j.at("angle_deg").get<double>());
    const json s = summary({kRifle, "--set", std::string("launch.look_angle=") + look, "--set", "launch.zero=null",
                            "--set", std::string("launch.angle=") + angle});
    EXPECT_LE(std::fabs(s.at("target").at("drop").get<double>()) * kIn, kZeroTol) << look;
    // The correction to dial is the change from the zeroed elevation: about the drop seen from the sight.
    const json z = summary({kRifle, "--set", std::string("launch.look_angle=") + look});
    EXPECT_NEAR(j.at("correction_moa").get<double>(), z.at("target").at("drop_moa").get<double>(), 1.0) << look;
  }
}

TEST(ShooterCliTest, MonteCarloSpreadsTheHitsVerticallyWithTheRiflesZero) {
  constexpr double kNoSpread = 1e-9;  // in: samples of one scenario are one flight
  const auto stats = [](const std::vector<std::string>& extra) {
    std::vector<std::string> a{"montecarlo", kRifle, "--samples", "64", "--seed", "7"};
    a.insert(a.end(), extra.begin(), extra.end());
    const RunResult r = run_traj(a);
    EXPECT_EQ(r.rc, 0) << r.err;
    return json::parse(r.out);
  };
  // At the target (1000 yd): a 15 ft/s spread in muzzle velocity is inches of vertical spread, no windage.
  const json far = stats({"--vary-normal", "launch.speed=2650,15"});
  EXPECT_EQ(far.at("on_target"), 64);
  EXPECT_GT(far.at("target_drop").at("stddev").get<double>(), 3.0);  // in
  EXPECT_EQ(far.at("target_windage").at("stddev").get<double>(), 0.0);
  EXPECT_NEAR(far.at("target_dispersion").at("major").get<double>(), far.at("target_drop").at("stddev").get<double>(),
              1e-9 * far.at("target_drop").at("stddev").get<double>());
  // At the zero distance (100 yd) the fixed zero still spreads: the slower bullets strike low.
  const json at_zero = stats({"--set", "target.distance=100 yd", "--vary-normal", "launch.speed=2650,15"});
  EXPECT_GT(at_zero.at("target_drop").at("stddev").get<double>(), 0.005);  // in
  // Only without a spread in velocity is there none there: every sample on the zero.
  const json fixed = stats({"--set", "target.distance=100 yd", "--vary-normal", "launch.speed=2650,0"});
  EXPECT_LE(fixed.at("target_drop").at("stddev").get<double>(), kNoSpread);
  EXPECT_LE(std::fabs(fixed.at("target_drop").at("mean").get<double>()) * kIn, kZeroTol);
  // Re-zeroed at each sample (the old behaviour) there would be no spread at 100 yd: varying the
  // zero itself re-solves it, and then every hit is on the line of sight.
  const json rezeroed = stats({"--set", "target.distance=100 yd", "--vary-normal", "launch.speed=2650,15",
                               "--vary-uniform", "launch.zero=100 yd,100 yd"});
  EXPECT_LE(rezeroed.at("target_drop").at("stddev").get<double>() * kIn, kZeroTol);
}

TEST(ShooterCliTest, EachValueInOneUnit) {
  // aim --zero "200 yd" echoes 200 yd, not 600 ft; a bare number stays in the scenario's unit.
  const RunResult yd = run_traj({"aim", kRifle, "--zero", "200 yd"});
  ASSERT_EQ(yd.rc, 0) << yd.err;
  EXPECT_EQ(json::parse(yd.out).at("zero"), 200);
  EXPECT_EQ(json::parse(yd.out).at("zero_unit"), "yd");
  const RunResult ft = run_traj({"aim", kRifle, "--zero", "600"});
  ASSERT_EQ(ft.rc, 0) << ft.err;
  EXPECT_EQ(json::parse(ft.out).at("zero"), 600);
  EXPECT_EQ(json::parse(ft.out).at("zero_unit"), "ft");
  // --target in the unit written.
  const RunResult t = run_traj({"aim", "--set", "launch.speed=50", "--target", "100 m,0 m"});
  ASSERT_EQ(t.rc, 0) << t.err;
  EXPECT_EQ(json::parse(t.out).at("target").at("x"), 100);
  EXPECT_EQ(json::parse(t.out).at("target").at("unit"), "m");
  // energy only with a mass: the table's column and the target's field.
  const std::string bare_bc = R"({"units":"english","drag":{"model":"G1","bc":0.462},)"
                              R"("launch":{"speed":2650,"sight_height":"1.5 in","zero":"100 yd"},"target":{"distance":"300 yd"}})";
  const RunResult nt = run_traj({"table", "-", "--every", "100 yd", "--to", "300 yd"}, bare_bc);
  ASSERT_EQ(nt.rc, 0) << nt.err;
  EXPECT_EQ(lines(nt.out)[0].find("energy"), std::string::npos) << nt.out;
  const RunResult ns = run_traj({"summary", "-"}, bare_bc);
  ASSERT_EQ(ns.rc, 0) << ns.err;
  EXPECT_FALSE(json::parse(ns.out).at("target").contains("energy")) << ns.out;
  const RunResult ask = run_traj({"table", "-", "--every", "100 yd", "--columns", "range,energy"}, bare_bc);
  EXPECT_EQ(ask.rc, 2);
  EXPECT_NE(ask.err.find("\"energy\": not in this table (it needs body.mass or body.weight)"), std::string::npos)
      << ask.err;
  // spin_drift: the summary's (at an impact, or the target's at the hit) and the table's are all in inches.
  const std::string twist = source_path("scenarios/rifle_308_spin_drift.json");
  const json s = summary({twist});
  ASSERT_EQ(s.at("status"), "target");
  EXPECT_NEAR(s.at("target").at("spin_drift").get<double>(), 10.24, 0.005);  // in at 1000 yd (docs/physics.md)
  const json landed = summary({twist, "--set", "target.distance=null", "--set", "target.height=0"});
  ASSERT_EQ(landed.at("status"), "impact");
  const double sg = landed.at("stability_factor").get<double>(), tof = landed.at("time_of_flight").get<double>();
  EXPECT_NEAR(landed.at("spin_drift").get<double>(), 1.25 * (sg + 1.2) * std::pow(tof, 1.83), 1e-12 * 100.0);  // in
  const RunResult h = run_traj({"summary", twist, "--format", "csv", "--header-units"});
  ASSERT_EQ(h.rc, 0) << h.err;
  EXPECT_NE(lines(h.out)[0].find(",target_spin_drift[in],"), std::string::npos) << lines(h.out)[0];
  EXPECT_NE(lines(h.out)[0].find(",spin_drift[in],"), std::string::npos) << lines(h.out)[0];
}

TEST(ShooterCliTest, TargetDistanceErrorsAreOneLine) {
  const RunResult neg = run_traj({"summary", kRifle, "--set", "target.distance=-5"});
  EXPECT_EQ(neg.rc, 2);
  EXPECT_EQ(lines(neg.err).size(), 1u) << neg.err;
  EXPECT_NE(neg.err.find("target.distance: must be > 0, got -5 ft"), std::string::npos) << neg.err;
  // Steeply up with a tall sight the line's point close by lies behind the muzzle.
  const RunResult behind = run_traj({"summary", kRifle, "--set", "launch.look_angle=89", "--set",
                                     "launch.sight_height=10", "--set", "target.distance=0.001"});
  EXPECT_EQ(behind.rc, 2);
  EXPECT_NE(behind.err.find("target.distance: the target plane"), std::string::npos) << behind.err;
  EXPECT_NE(behind.err.find("not ahead of it"), std::string::npos) << behind.err;
}

// The first point of a trajectory's path and its impact marker, in picture coordinates.
std::pair<double, double> start_and_impact_y(const std::string& svg) {
  const std::size_t p = svg.find("<path class=\"trajectory\"");
  const std::size_t m = svg.find(" d=\"M", p);
  const std::size_t comma = svg.find(',', m);
  const double y0 = std::atof(svg.c_str() + comma + 1);
  const std::size_t c = svg.find("<circle class=\"impact\"");
  const std::size_t cy = svg.find("cy=\"", c);
  return {y0, std::atof(svg.c_str() + cy + 4)};
}

TEST(ShooterCliTest, TopViewDrawsRightOfTheLineOfFireDownThePage) {
  // Azimuth 5 deg: the shot goes to +z (right of +x). Seen from above, downrange to the right of the
  // page, right of the line of fire is down the page: the impact lies below the launch.
  const RunResult top = run_traj({"plot", "--view", "top", "--set", "launch.speed=40", "--set", "launch.angle=30",
                                  "--set", "launch.azimuth=5"});
  ASSERT_EQ(top.rc, 0) << top.err;
  const auto [launch_y, impact_y] = start_and_impact_y(top.out);
  EXPECT_GT(impact_y, launch_y + 10.0) << top.out.substr(0, 400);  // px
  // The side view keeps +y up: the landing below the launch 10 m up.
  const RunResult side = run_traj({"plot", "--set", "launch.speed=20", "--set", "launch.height=10"});
  ASSERT_EQ(side.rc, 0) << side.err;
  const auto [y0, y1] = start_and_impact_y(side.out);
  EXPECT_GT(y1, y0 + 10.0);
}

}  // namespace
}  // namespace traj::test
