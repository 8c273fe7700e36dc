// traj table and zeroing through the CLI: rows at exact distances, the
// line of sight (drop, windage, MOA, mil) against hand computation and the
// vacuum closed form, launch.zero and aim --zero, English against SI, the
// end of the table before --to, option errors, and the spin_drift column.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_traj.hpp"
#include "traj/spin_drift.hpp"

namespace traj::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMoa = 10800.0 / kPi;  // true minutes of angle per radian
constexpr double kFt = 0.3048, kIn = 0.0254;  // m
constexpr double kRel = 1e-9;           // relative: printed numbers are exact (shortest round trip)
constexpr double kZeroTol = 1e-6;       // m, |drop| at the zero

using Row = std::map<std::string, double>;

// The rows of a table's CSV, by column name.
std::vector<Row> rows_of(const std::string& csv) {
  const auto ls = lines(csv);
  std::vector<Row> out;
  if (ls.empty()) return out;
  const auto names = split_csv(ls[0]);
  for (std::size_t i = 1; i < ls.size(); ++i) {
    const auto f = split_csv(ls[i]);
    Row r;
    for (std::size_t k = 0; k < names.size() && k < f.size(); ++k) r[names[k]] = std::stod(f[k]);
    out.push_back(r);
  }
  return out;
}

std::vector<Row> table(const std::vector<std::string>& args, const std::string& stdin_text = "") {
  std::vector<std::string> a{"table"};
  a.insert(a.end(), args.begin(), args.end());
  const RunResult r = run_traj(a, stdin_text);
  EXPECT_EQ(r.rc, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return rows_of(r.out);
}

// An angle for --set, exact.
std::string fmt_angle(double deg) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", deg);
  return buf;
}

void expect_rel(double got, double want, double rel, const std::string& what) {
  EXPECT_LE(std::fabs(got - want), rel * std::max(1.0, std::fabs(want))) << what << ": got " << got << ", want " << want;
}

const std::string kRifle = source_path("scenarios/rifle_308_g1.json");

TEST(TableCliTest, HeaderAndRowsAtExactMultiples) {
  const RunResult r = run_traj({"table", kRifle, "--every", "100 yd", "--to", "1000 yd"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto ls = lines(r.out);
  ASSERT_EQ(ls.size(), 11u) << r.out;
  EXPECT_EQ(ls[0], "range,x,t,y,z,speed,mach,drop,drop_moa,drop_mil,windage,windage_moa,windage_mil,energy,angle_deg");
  const auto rows = rows_of(r.out);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    // range is printed in the unit of --every: exactly 100 k yd; with a level line of sight x is the same
    // (the sight straight above the muzzle).
    EXPECT_EQ(split_csv(ls[k + 1])[0], std::to_string(100 * (k + 1)));
    EXPECT_EQ(rows[k].at("x"), rows[k].at("range"));
    if (k > 0) {
      EXPECT_GT(rows[k].at("t"), rows[k - 1].at("t"));
    }
  }
  // A decimal spacing: 0.1 m rows at 0.1, 0.2, 0.3 (not 0.30000000000000004), in an SI scenario at an azimuth.
  const std::string si = R"({"launch":{"speed":800,"angle":1,"azimuth":30,"height":2},"drag":{"model":"G7","bc":0.3}})";
  const RunResult d = run_traj({"table", "-", "--every", "0.1", "--to", "1"}, si);
  ASSERT_EQ(d.rc, 0) << d.err;
  const auto dl = lines(d.out);
  ASSERT_EQ(dl.size(), 11u);
  EXPECT_EQ(split_csv(dl[3])[0], "0.3");
  EXPECT_EQ(split_csv(dl[10])[0], "1");
  // Each row's position, from `traj run` at the row's time, is k * 0.1 m along the azimuth (to 1e-9 m).
  const auto rows_d = rows_of(d.out);
  for (std::size_t k = 0; k < rows_d.size(); ++k) {
    EXPECT_NEAR(rows_d[k].at("x"), 0.1 * (k + 1), 1e-9);
  }
}

TEST(TableCliTest, DistanceAlongTheAzimuthAgreesWithTheTrajectory) {
  // Rows are events on the dense output: the row's (t, y) lies on the trajectory `traj run` samples
  // at that t; the run's x, z give the distance along the azimuth (30 deg) = the row's x, to 1e-9 m.
  const std::string si = R"({"launch":{"speed":800,"angle":1,"azimuth":30,"height":2},"drag":{"model":"G7","bc":0.3}})";
  const auto rows = table({"-", "--every", "50", "--to", "500"}, si);
  ASSERT_EQ(rows.size(), 10u);
  for (const Row& row : {rows[0], rows[4], rows[9]}) {
    // Sample the run at exactly the row's time: one interval, then the first sample after launch.
    char interval[64];
    std::snprintf(interval, sizeof interval, "%.17g", row.at("t"));
    const RunResult r = run_traj({"run", "-", "--interval", interval}, si);
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto ls = lines(r.out);
    ASSERT_GT(ls.size(), 2u);
    const double x = csv_value(ls[0], ls[2], "x"), z = csv_value(ls[0], ls[2], "z");
    const double a = 30.0 * kPi / 180.0;
    EXPECT_NEAR(x * std::cos(a) + z * std::sin(a), row.at("x"), 1e-9);
    EXPECT_NEAR(-x * std::sin(a) + z * std::cos(a), row.at("z"), 1e-9);  // lateral, right of the azimuth
    EXPECT_NEAR(csv_value(ls[0], ls[2], "y"), row.at("y"), 1e-9);
  }
}

TEST(TableCliTest, ZeroCrossesTheLineOfSight) {
  // launch.zero 100 yd: the drop at 100 yd is 0 to 1e-6 m, for each drag function and the .22 LR's 50 yd.
  for (const auto& [file, zero] : {std::pair{"scenarios/rifle_308_g1.json", 100}, {"scenarios/rifle_65cm_g7.json", 100},
                                   {"scenarios/rifle_223_55gr_transonic.json", 100},
                                   {"scenarios/rimfire_22lr_subsonic.json", 50}}) {
    const std::string every = std::to_string(zero) + " yd";
    const auto rows = table({source_path(file), "--every", every, "--to", every});
    ASSERT_EQ(rows.size(), 1u) << file;
    EXPECT_LE(std::fabs(rows[0].at("drop")) * kIn, kZeroTol) << file;
    // The zero is the far crossing, going down: above the line just before it, below just after.
    const auto near = table({source_path(file), "--every", std::to_string(zero / 10) + " yd", "--to",
                             std::to_string(zero + zero / 10) + " yd"});
    ASSERT_EQ(near.size(), 11u) << file;
    EXPECT_LT(near[8].at("drop"), 0.0) << file;
    EXPECT_GT(near[10].at("drop"), 0.0) << file;
  }
}

TEST(TableCliTest, AimZeroIsTheScenariosZero) {
  const RunResult a = run_traj({"aim", kRifle, "--zero", "100 yd"});
  ASSERT_EQ(a.rc, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j.at("status"), "hit");
  EXPECT_EQ(j.at("solve"), "zero");
  EXPECT_DOUBLE_EQ(j.at("zero").get<double>(), 100.0);  // echoed in the unit written
  EXPECT_EQ(j.at("zero_unit"), "yd");
  EXPECT_LE(j.at("miss").get<double>() * kFt, kZeroTol);
  // Flown at that elevation the scenario (its launch.zero replaced by the angle) meets the line of
  // sight at 100 yd too. (The scenario's own solve may differ from aim's within Brent's 1e-11 rad.)
  const std::string angle = fmt_angle(j.at("angle_deg").get<double>());
  const auto rows = table({kRifle, "--every", "100 yd", "--to", "100 yd", "--set", "launch.zero=null", "--set",
                           "launch.angle=" + angle});
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_LE(std::fabs(rows[0].at("drop")) * kIn, kZeroTol);
  // Without a sight height the bore itself crosses the line of sight: the vacuum closed form,
  // tan(theta) = (v^2 - sqrt(v^4 - g^2 D^2)) / (g D).
  const RunResult v = run_traj({"aim", "--zero", "100", "--set", "launch.speed=100", "--set", "launch.height=10"});
  ASSERT_EQ(v.rc, 0) << v.err;
  const double vv = 100.0, g = 9.8, D = 100.0;
  const double want = std::atan((vv * vv - std::sqrt(vv * vv * vv * vv - g * g * D * D)) / (g * D)) * 180.0 / kPi;
  EXPECT_NEAR(nlohmann::json::parse(v.out).at("angle_deg").get<double>(), want, 1e-9);
}

TEST(TableCliTest, ZeroAndAngleExcludeEachOther) {
  const RunResult r = run_traj({"summary", kRifle, "--set", "launch.angle=1"});
  EXPECT_EQ(r.rc, 2);
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("launch.zero: give angle or zero, not both"), std::string::npos) << r.err;
  const RunResult far = run_traj({"summary", kRifle, "--set", "launch.zero=5000 yd"});
  EXPECT_EQ(far.rc, 2);
  EXPECT_NE(far.err.find("launch.zero: no elevation at 2650 ft/s crosses the line of sight 15000 ft downrange"),
            std::string::npos)
      << far.err;
  const RunResult aim = run_traj({"aim", kRifle, "--zero", "5000 yd"});
  EXPECT_EQ(aim.rc, 6) << aim.err;
  EXPECT_EQ(nlohmann::json::parse(aim.out).at("status"), "unreachable");
  // A zero exists, but the look angle tilts it past vertical: no solution, saying so.
  const RunResult steep = run_traj({"aim", "--set", "launch.speed=800", "--set", "launch.look_angle=89.999", "--zero", "100"});
  EXPECT_EQ(steep.rc, 6) << steep.err;
  EXPECT_NE(steep.err.find("and the look angle give 90.04°, beyond 90°"), std::string::npos) << steep.err;
}

TEST(TableCliTest, MoaAndMilAgainstHandComputation) {
  // Level line of sight h above the muzzle: drop = y0 + h - y, seen from the sight over x: atan(drop / x).
  const auto rows = table({kRifle, "--every", "100 yd", "--to", "1000 yd", "--set", "wind={\"velocity\":[0,0,15]}"});
  ASSERT_EQ(rows.size(), 10u);
  const double y0 = 0.0, h = 1.5 / 12.0;  // ft
  for (const Row& r : rows) {
    const double x_ft = r.at("x") * 3.0;  // yd -> ft
    const double drop_ft = y0 + h - r.at("y");
    expect_rel(r.at("drop"), drop_ft * 12.0, kRel, "drop (in)");
    expect_rel(r.at("drop_moa"), std::atan2(drop_ft, x_ft) * kMoa, kRel, "drop_moa");
    expect_rel(r.at("drop_mil"), std::atan2(drop_ft, x_ft) * 1000.0, kRel, "drop_mil");
    expect_rel(r.at("windage"), r.at("z") * 12.0, kRel, "windage (in)");
    expect_rel(r.at("windage_moa"), std::atan2(r.at("z"), x_ft) * kMoa, kRel, "windage_moa");
    expect_rel(r.at("windage_mil"), std::atan2(r.at("z"), x_ft) * 1000.0, kRel, "windage_mil");
    EXPECT_GT(r.at("windage"), 0.0);  // the wind blows to +z, the right
    // Energy: m v^2 / 2 with 168 gr in slug, in ft*lbf.
    const double m = 168.0 * 6.479891e-5 / 14.59390293720636;
    expect_rel(r.at("energy"), 0.5 * m * r.at("speed") * r.at("speed"), kRel, "energy");
    EXPECT_LT(r.at("angle_deg"), 0.0);  // descending past the zero
  }
}

TEST(TableCliTest, VacuumTableAgainstTheClosedForm) {
  // y(x) = x tan(theta) - g x^2 / (2 v^2 cos^2 theta) from y0, t = x / (v cos theta); closed form and integrator.
  // The ground given (target.height): a sight alone would leave the scenario without one, and
  // the closed form needs it.
  const std::string s = R"({"launch":{"speed":300,"angle":10,"height":5,"sight_height":0.05},"target":{"height":0}})";
  const double v = 300.0, th = 10.0 * kPi / 180.0, g = 9.8, y0 = 5.0, h = 0.05;
  for (const char* solver : {"analytic", "numeric"}) {
    const auto rows = table({"-", "--every", "250", "--solver", solver}, s);
    ASSERT_EQ(rows.size(), 12u) << solver;  // the range is 3158 m
    for (const Row& r : rows) {
      const double x = r.at("x");
      const double y = y0 + x * std::tan(th) - g * x * x / (2 * v * v * std::cos(th) * std::cos(th));
      expect_rel(r.at("y"), y, kRel, std::string("y ") + solver);
      expect_rel(r.at("t"), x / (v * std::cos(th)), kRel, std::string("t ") + solver);
      expect_rel(r.at("drop"), (y0 + h - y) * 100.0, kRel, std::string("drop (cm) ") + solver);
      const double vy = v * std::sin(th) - g * x / (v * std::cos(th));
      expect_rel(r.at("angle_deg"), std::atan2(vy, v * std::cos(th)) * 180.0 / kPi, kRel, "angle_deg");
    }
  }
}

TEST(TableCliTest, LookAngleTiltsRifleAndSight) {
  // Vacuum, sight h, the zero found on a level line (bore beta above it), then tilted by alpha = 20 deg:
  // elevation alpha + beta; drop = x sin(alpha) + h - (y - y0) cos(alpha) perpendicular to the
  // line, seen over x cos(alpha) + (y - y0) sin(alpha) along it.
  const std::string s = R"({"launch":{"speed":300,"height":5,"sight_height":0.05,"zero":100,"look_angle":20}})";
  const RunResult a = run_traj({"aim", "-", "--zero", "100"}, s);
  ASSERT_EQ(a.rc, 0) << a.err;
  const auto j = nlohmann::json::parse(a.out);
  const double beta = j.at("sight_angle_deg").get<double>() * kPi / 180.0, alpha = 20.0 * kPi / 180.0;
  EXPECT_NEAR(j.at("angle_deg").get<double>() * kPi / 180.0, alpha + beta, 1e-15);
  const double v = 300.0, g = 9.8, h = 0.05, th = alpha + beta;
  const auto rows = table({"-", "--every", "100", "--to", "500"}, s);
  ASSERT_EQ(rows.size(), 5u);
  for (const Row& r : rows) {
    const double x = r.at("x");
    const double dy = x * std::tan(th) - g * x * x / (2 * v * v * std::cos(th) * std::cos(th));
    const double drop = x * std::sin(alpha) + h - dy * std::cos(alpha);
    const double along = x * std::cos(alpha) + dy * std::sin(alpha);
    expect_rel(r.at("drop"), drop * 100.0, 1e-8, "drop (cm)");
    expect_rel(r.at("drop_mil"), std::atan2(drop, along) * 1000.0, 1e-8, "drop_mil");
  }
  // Uphill the shot strikes above the line of sight at the zero distance.
  EXPECT_LT(rows[0].at("drop"), 0.0);
}

TEST(TableCliTest, EnglishAndSiGiveTheSameRows) {
  // The same shot written in each system: the .308 with a 5 ft/s (1.524 m/s) crosswind.
  const std::string en = R"({"units":"english","gravity":"9.80665 m/s^2","launch":{"speed":2650,"sight_height":"1.5 in","zero":"100 yd",)"
                         R"("height":100},"body":{"mass":"168 gr","diameter":"0.308 in"},"drag":{"model":"G1","bc":0.462},)"
                         R"("atmosphere":{"temperature":59,"pressure":29.92},"wind":{"velocity":[0,0,5]}})";
  const std::string si = R"({"units":"si","gravity":9.80665,"launch":{"speed":"2650 ft/s","sight_height":"1.5 in","zero":"100 yd",)"
                         R"("height":"100 ft"},"body":{"mass":"168 gr","diameter":"0.308 in"},"drag":{"model":"G1","bc":0.462},)"
                         R"("atmosphere":{"temperature":15,"pressure":"29.92 inHg"},"wind":{"velocity":[0,0,1.524]}})";
  const auto e = table({"-", "--every", "100 m", "--to", "800 m"}, en);
  const auto s = table({"-", "--every", "100 m", "--to", "800 m"}, si);
  ASSERT_EQ(e.size(), 8u);
  ASSERT_EQ(s.size(), 8u);
  constexpr double kAgree = 1e-9;  // relative: the same SI problem up to the rounding of unit conversions
  constexpr double kFtLbf = 1.3558179483314004;  // J
  for (std::size_t k = 0; k < e.size(); ++k) {
    EXPECT_EQ(e[k].at("x"), s[k].at("x"));  // both in m, the unit of --every
    expect_rel(s[k].at("t"), e[k].at("t"), kAgree, "t");
    expect_rel(s[k].at("y"), e[k].at("y") * kFt, kAgree, "y");
    expect_rel(s[k].at("z"), e[k].at("z") * kFt, kAgree, "z");
    expect_rel(s[k].at("speed"), e[k].at("speed") * kFt, kAgree, "speed");
    expect_rel(s[k].at("mach"), e[k].at("mach"), kAgree, "mach");
    expect_rel(s[k].at("drop"), e[k].at("drop") * kIn * 100.0, kAgree, "drop");  // cm and in
    expect_rel(s[k].at("drop_moa"), e[k].at("drop_moa"), kAgree, "drop_moa");
    expect_rel(s[k].at("windage_mil"), e[k].at("windage_mil"), kAgree, "windage_mil");
    expect_rel(s[k].at("energy"), e[k].at("energy") * kFtLbf, kAgree, "energy");
    expect_rel(s[k].at("angle_deg"), e[k].at("angle_deg"), kAgree, "angle_deg");
  }
}

TEST(TableCliTest, JsonHasTheColumnsUnits) {
  const RunResult r = run_traj({"table", kRifle, "--every", "100 yd", "--to", "300 yd", "--format", "json", "--precision", "4"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("status"), "downrange");
  EXPECT_EQ(j.at("columns").at("x"), "yd");
  EXPECT_EQ(j.at("columns").at("y"), "ft");
  EXPECT_EQ(j.at("columns").at("drop"), "in");
  EXPECT_EQ(j.at("columns").at("energy"), "ft*lbf");
  ASSERT_EQ(j.at("table").size(), 3u);
  EXPECT_EQ(j.at("table")[1].at("x"), 200);
  // --precision 4: the 200-yd drop (4.2758... in) has four significant digits.
  EXPECT_EQ(j.at("table")[1].at("drop").dump(), "4.276");
}

const std::string kTwist = source_path("scenarios/rifle_308_spin_drift.json");

TEST(TableCliTest, SpinDriftIsTheSummarysAtEachRowsTime) {
  constexpr double kDriftRel = 1e-12;  // relative: one function (traj::spin_drift_at) at one time, printed exactly
  const RunResult sum = run_traj({"summary", kTwist});
  ASSERT_EQ(sum.rc, 0) << sum.err;
  const auto js = nlohmann::json::parse(sum.out);
  ASSERT_EQ(js.at("status"), "target");
  const double sg = js.at("stability_factor").get<double>();
  const double drift_in = js.at("target").at("spin_drift").get<double>();  // in, as the table's
  // The row at the target's range (1000 yd, the line of sight level) is the hit on the target plane.
  const RunResult at = run_traj({"table", kTwist, "--every", "1000 yd", "--to", "1000 yd"});
  ASSERT_EQ(at.rc, 0) << at.err;
  const auto ls = lines(at.out);
  ASSERT_EQ(ls.size(), 2u) << at.out;
  EXPECT_EQ(ls[0], "range,x,t,y,z,speed,mach,drop,drop_moa,drop_mil,windage,windage_moa,windage_mil,energy,angle_deg,"
                   "spin_drift");  // appended: the columns before it keep their places
  const Row hit = rows_of(at.out).at(0);
  expect_rel(hit.at("t"), js.at("target").at("time").get<double>(), kDriftRel, "t at the target's row");
  expect_rel(hit.at("spin_drift"), drift_in, kDriftRel, "spin_drift (in) at the target's row");
  expect_rel(hit.at("drop"), js.at("target").at("drop").get<double>(), kDriftRel, "drop (in) at the target's row");
  // Every 100 yd: Litz's formula at the row's time with the summary's Sg, 1.25 (Sg + 1.2) t^1.83 in.
  const auto rows = table({kTwist, "--every", "100 yd", "--to", "1000 yd"});
  ASSERT_EQ(rows.size(), 10u);
  for (const Row& r : rows) {
    expect_rel(r.at("spin_drift") * kIn, litz_spin_drift(sg, r.at("t")), kDriftRel, "spin_drift (Litz)");
    expect_rel(r.at("spin_drift"), 1.25 * (sg + 1.2) * std::pow(r.at("t"), 1.83), kDriftRel, "spin_drift (in)");
    // Not in windage: the flight does not drift, windage is the trajectory's z (the wind's push) alone.
    expect_rel(r.at("windage"), r.at("z") * 12.0, kRel, "windage (in) without the drift");
  }
  EXPECT_NEAR(rows[9].at("spin_drift"), 10.24, 0.005);  // docs/physics.md: 10.2 in at 1000 yd
  EXPECT_LT(rows[9].at("windage"), 0.0);                  // the wind from the right pushes left, the drift is right
  // A left-hand twist drifts left, by as much.
  const auto left = table({kTwist, "--every", "100 yd", "--to", "1000 yd", "--set", "body.twist_direction=left"});
  ASSERT_EQ(left.size(), 10u);
  for (std::size_t k = 0; k < rows.size(); ++k) EXPECT_EQ(left[k].at("spin_drift"), -rows[k].at("spin_drift"));
  // JSON: the same numbers, the column's unit named.
  const RunResult j = run_traj({"table", kTwist, "--every", "100 yd", "--to", "1000 yd", "--format", "json"});
  ASSERT_EQ(j.rc, 0) << j.err;
  const auto jt = nlohmann::json::parse(j.out);
  EXPECT_EQ(jt.at("columns").at("spin_drift"), "in");
  ASSERT_EQ(jt.at("table").size(), 10u);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(jt.at("table")[k].at("spin_drift").get<double>(), rows[k].at("spin_drift"));
  }
}

TEST(TableCliTest, SpinDriftColumnOnlyWithTwistAndDrag) {
  // No twist: the columns as before (HeaderAndRowsAtExactMultiples has the exact header), none in JSON.
  const RunResult j = run_traj({"table", kRifle, "--every", "100 yd", "--to", "200 yd", "--format", "json"});
  ASSERT_EQ(j.rc, 0) << j.err;
  EXPECT_EQ(j.out.find("spin_drift"), std::string::npos) << j.out;
  // A twist without drag has no drift (a warning says so): no column either.
  const RunResult v = run_traj({"table", "-", "--every", "100", "--to", "300"},
                               R"({"launch":{"speed":800,"angle":10},"body":{"mass":0.01,"diameter":0.0078,)"
                               R"("length":0.03,"twist":"1:10 in"}})");
  EXPECT_EQ(v.rc, 0) << v.err;
  EXPECT_NE(v.err.find("body.twist: has no effect without drag"), std::string::npos) << v.err;
  ASSERT_EQ(lines(v.out).size(), 4u) << v.out;
  EXPECT_EQ(lines(v.out)[0].find("spin_drift"), std::string::npos) << v.out;
  // SI: cm, as windage; the same drift as the same shot's inches in English (gravity and air written
  // out: the systems' defaults differ).
  const std::string body = R"("body":{"mass":"168 gr","diameter":"0.308 in","length":"1.215 in","twist":"1:12 in"},)"
                           R"("drag":{"model":"G1","bc":0.462}})";
  const auto en = table({"-", "--every", "100 m", "--to", "500 m"},
                        R"({"units":"english","gravity":"9.80665 m/s^2","atmosphere":{"temperature":59,"pressure":29.92},)"
                        R"("launch":{"speed":2650,"angle":0.5},)" + body);
  const auto si = table({"-", "--every", "100 m", "--to", "500 m"},
                        R"({"units":"si","gravity":9.80665,"atmosphere":{"temperature":15,"pressure":"29.92 inHg"},)"
                        R"("launch":{"speed":"2650 ft/s","angle":0.5},)" + body);
  ASSERT_EQ(en.size(), 5u);
  ASSERT_EQ(si.size(), 5u);
  constexpr double kAgree = 1e-9;  // relative: the same SI problem up to the rounding of unit conversions
  for (std::size_t k = 0; k < en.size(); ++k) {
    EXPECT_GT(en[k].at("spin_drift"), 0.0);
    expect_rel(si[k].at("spin_drift"), en[k].at("spin_drift") * kIn * 100.0, kAgree, "spin_drift cm and in");
  }
  const RunResult sj = run_traj({"table", "-", "--every", "100 m", "--to", "100 m", "--format", "json"},
                                R"({"units":"si","launch":{"speed":800,"angle":0.5},)" + body);
  ASSERT_EQ(sj.rc, 0) << sj.err;
  EXPECT_EQ(nlohmann::json::parse(sj.out).at("columns").at("spin_drift"), "cm");
}

TEST(TableCliTest, EndsBeforeToWithAWarning) {
  // The .22 LR from 100 ft above a ground (given: a shooter's scenario has none) reaches it at
  // ~665 yd: the table stops there, exit 5, one warning line.
  const std::string lr = source_path("scenarios/rimfire_22lr_subsonic.json");
  const std::vector<std::string> ground{"--set", "launch.height=100", "--set", "target.height=0"};
  std::vector<std::string> args{"table", lr, "--every", "100 yd", "--to", "1000 yd"};
  args.insert(args.end(), ground.begin(), ground.end());
  const RunResult r = run_traj(args);
  EXPECT_EQ(r.rc, 5);
  EXPECT_EQ(lines(r.out).size(), 7u) << r.out;  // header and 100..600 yd
  EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("incomplete: the table ends at 600 yd (impact at t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("before --to 1000 yd"), std::string::npos) << r.err;
  // Without --to (and without the target plane at 150 yd, which would end it) the table runs
  // to the impact: that is the answer, exit 0.
  std::vector<std::string> all_args{"table", lr, "--every", "100 yd", "--set", "target.distance=null"};
  all_args.insert(all_args.end(), ground.begin(), ground.end());
  const RunResult all = run_traj(all_args);
  EXPECT_EQ(all.rc, 0) << all.err;
  EXPECT_EQ(lines(all.out).size(), 7u);
  // Without a ground, --to 1000 yd flies through the target plane (150 yd): every row, exit 0;
  // without --to the target plane ends the table (the 100 yd row), exit 0.
  const RunResult through = run_traj({"table", lr, "--every", "100 yd", "--to", "1000 yd"});
  EXPECT_EQ(through.rc, 0) << through.err;
  EXPECT_EQ(lines(through.out).size(), 11u) << through.out;
  const RunResult to_target = run_traj({"table", lr, "--every", "100 yd", "--format", "json"});
  EXPECT_EQ(to_target.rc, 0) << to_target.err;
  const auto tj = nlohmann::json::parse(to_target.out);
  EXPECT_EQ(tj.at("status"), "target");
  EXPECT_EQ(tj.at("table").size(), 1u) << to_target.out;
  // A limit the scenario sets is a result, but not the table asked for up to --to.
  const RunResult lim = run_traj({"table", kRifle, "--every", "100 yd", "--to", "1000 yd", "--set", "solver.max_time=1"});
  EXPECT_EQ(lim.rc, 5);
  EXPECT_NE(lim.err.find("(max_time at t = 1 s"), std::string::npos) << lim.err;
  const RunResult lim_all = run_traj({"table", kRifle, "--every", "100 yd", "--set", "solver.max_time=1"});
  EXPECT_EQ(lim_all.rc, 0) << lim_all.err;
}

TEST(TableCliTest, BadDistancesAreOneLineExit2) {
  for (const auto& [every, msg] :
       {std::pair{"0", "--every: must be > 0 ft, got 0"}, {"-100 yd", "--every: must be > 0 ft, got -100 yd"},
        {"3 s", "--every: unit \"s\" is a time, expected a length"},
        {"far", "--every: expected a number with a unit"}, {"nan", "--every: must be finite"}}) {
    const RunResult r = run_traj({"table", kRifle, "--every", every});
    EXPECT_EQ(r.rc, 2) << every;
    EXPECT_TRUE(r.out.empty()) << every;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(msg), std::string::npos) << r.err;
  }
  const RunResult to = run_traj({"table", kRifle, "--every", "100 yd", "--to", "50 yd"});
  EXPECT_EQ(to.rc, 2);
  EXPECT_NE(to.err.find("--to: must be at least --every (100 yd), got 50 yd"), std::string::npos) << to.err;
  const RunResult many = run_traj({"table", kRifle, "--every", "0.01 mm", "--to", "1000 yd"});
  EXPECT_EQ(many.rc, 2) << many.err;
  EXPECT_NE(many.err.find("more than the limit of 1e+07"), std::string::npos) << many.err;
  const RunResult missing = run_traj({"table", kRifle});
  EXPECT_EQ(missing.rc, 2);
  EXPECT_NE(missing.err.find("--every"), std::string::npos) << missing.err;
  const RunResult two = run_traj({"table", kRifle, kRifle, "--every", "100 yd"});
  EXPECT_EQ(two.rc, 2);
  EXPECT_NE(two.err.find("table takes one scenario"), std::string::npos) << two.err;
  const RunResult zt = run_traj({"aim", kRifle, "--zero", "100 yd", "--target", "100"});
  EXPECT_EQ(zt.rc, 2);
  EXPECT_NE(zt.err.find("--zero and --target: give one"), std::string::npos) << zt.err;
  const RunResult z0 = run_traj({"aim", kRifle, "--zero", "0"});
  EXPECT_EQ(z0.rc, 2);
  EXPECT_NE(z0.err.find("--zero: must be > 0 ft, got 0"), std::string::npos) << z0.err;
  const RunResult look = run_traj({"summary", kRifle, "--set", "launch.look_angle=90"});
  EXPECT_EQ(look.rc, 2);
  EXPECT_NE(look.err.find("launch.look_angle: must be between -90 and 90 deg"), std::string::npos) << look.err;
  const RunResult sh = run_traj({"summary", kRifle, "--set", "launch.sight_height=-1"});
  EXPECT_EQ(sh.rc, 2);
  EXPECT_NE(sh.err.find("launch.sight_height: must be >= 0"), std::string::npos) << sh.err;
}

TEST(TableCliTest, SweepAndMonteCarloKeepTheRiflesZero) {
  // The zero is the rifle's (docs/many-runs.md): solved once on the scenario as read, so a sweep
  // point is the base elevation flown at its speed, not a summary zeroed at that speed.
  const RunResult sw = run_traj({"sweep", kRifle, "--vary", "launch.speed=2400,2900", "--format", "json"});
  ASSERT_EQ(sw.rc, 0) << sw.err;
  const auto pts = lines(sw.out);
  ASSERT_EQ(pts.size(), 2u);
  const RunResult base = run_traj({"aim", kRifle, "--zero", "100 yd"});
  ASSERT_EQ(base.rc, 0) << base.err;
  const std::string base_angle = fmt_angle(nlohmann::json::parse(base.out).at("angle_deg").get<double>());
  const auto fixed_at = [&](const std::string& speed) {
    const RunResult r = run_traj({"summary", kRifle, "--set", "launch.zero=null", "--set", "launch.angle=" + base_angle,
                                  "--set", "launch.speed=" + speed});
    EXPECT_EQ(r.rc, 0) << r.err;
    return nlohmann::json::parse(r.out).at("target").at("drop").get<double>();
  };
  // The drop on the target plane at 1000 yd (in).
  for (const auto& [i, speed] : {std::pair{0, "2400"}, {1, "2900"}}) {
    const double drop = nlohmann::json::parse(pts[static_cast<std::size_t>(i)]).at("target").at("drop").get<double>();
    expect_rel(drop, fixed_at(speed), 1e-12, "target drop");
    const RunResult one = run_traj({"summary", kRifle, "--set", std::string("launch.speed=") + speed});
    ASSERT_EQ(one.rc, 0) << one.err;
    EXPECT_GT(std::fabs(drop - nlohmann::json::parse(one.out).at("target").at("drop").get<double>()), 1.0)
        << "the zero was solved again at " << speed << " ft/s";
  }
  // Monte Carlo likewise: a sample's drop on the target is the base elevation's at its drawn speed.
  const std::string samples = ::testing::TempDir() + "table_cli_mc.jsonl";
  const RunResult mc = run_traj({"montecarlo", kRifle, "--samples", "2", "--seed", "3", "--vary-normal",
                                 "launch.speed=2650,30", "--samples-out", samples});
  ASSERT_EQ(mc.rc, 0) << mc.err;
  std::FILE* f = std::fopen(samples.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char line[4096] = {};
  ASSERT_NE(std::fgets(line, sizeof line, f), nullptr);
  std::fclose(f);
  std::remove(samples.c_str());
  const auto first = nlohmann::json::parse(line);
  char sp[64];
  std::snprintf(sp, sizeof sp, "%.17g", first.at("launch.speed").get<double>());
  expect_rel(first.at("target_drop").get<double>(), fixed_at(sp), 1e-12, "mc target drop");
}

}  // namespace
}  // namespace traj::test
