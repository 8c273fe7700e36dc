// Rows downrange (the tracker's downrange event and the closed form's) and
// zeroing, in the core: every method places a row at the exact distance on
// its dense output, the rows change no step, the run ends on the last one,
// and aim_zero matches the vacuum closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "traj/aim.hpp"
#include "traj/io/parameters.hpp"
#include "traj/io/scenario.hpp"
#include "traj/range_table.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kG = 9.8;             // m/s^2
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kTimeRel = 1e-12;     // relative: x(t) is linear in t in vacuum, exact for every method
constexpr double kDistTol = 1e-9;      // m, a row's distance along the azimuth
constexpr double kHeightRel = 1e-10;   // relative, y against the closed form (adaptive methods and rk4)
constexpr double kZeroAngleTol = 1e-10;  // rad, aim_zero against the closed form (Brent stops at 1e-11)

io::Scenario scenario(const std::string& text) { return io::parse_scenarios(text, io::SourceInfo{"test", ""}, {})[0]; }

// 300 m/s at 10 deg from 5 m, azimuth 30 deg: rows along a direction with x and z parts.
const std::string kVacuum = R"({"gravity":9.8,"launch":{"speed":300,"angle":10,"azimuth":30,"height":5}})";

struct Rows {
  std::vector<double> d, t;
  std::vector<StateVec> x;
  Summary sum;
};

Rows fly(const Problem& p, double every, double to, bool numeric, double interval = 0.0,
         std::vector<Sample>* samples = nullptr) {
  Rows r;
  SampleSink sink;
  if (samples) sink = [&](const Sample& s) { samples->push_back(s); };
  Problem q = p;
  q.solver.force_numeric = numeric;
  r.sum = solve(q, SolveOptions{interval}, sink, DownrangeGrid{every, to}, [&](double d, const Sample& s) {
    r.d.push_back(d);
    r.t.push_back(s.t);
    r.x.push_back(s.x);
  });
  return r;
}

TEST(RangeTableTest, EveryMethodPlacesRowsAtTheExactDistance) {
  const double v = 300.0, th = 10.0 * kDeg, az = 30.0 * kDeg, vh = v * std::cos(th);
  for (const char* method : {"dopri5", "dop853", "rk4", "euler"}) {
    io::Scenario s = scenario(R"({"gravity":9.8,"launch":{"speed":300,"angle":10,"azimuth":30,"height":5},)"
                              R"("solver":{"method":")" + std::string(method) + R"("}})");
    const Rows r = fly(s.problem, 250.0, 2000.0, true);
    ASSERT_EQ(r.d.size(), 8u) << method;
    EXPECT_EQ(r.sum.status, Status::downrange) << method;
    EXPECT_EQ(r.sum.final_state.t, r.t.back()) << method;
    EXPECT_FALSE(r.sum.impact) << method;
    for (std::size_t k = 0; k < r.d.size(); ++k) {
      const double d = 250.0 * static_cast<double>(k + 1);
      EXPECT_EQ(r.d[k], d) << method;
      const Vec3 pos = position(r.x[k]);
      EXPECT_NEAR(pos.x() * std::cos(az) + pos.z() * std::sin(az), d, kDistTol) << method;
      EXPECT_NEAR(-pos.x() * std::sin(az) + pos.z() * std::cos(az), 0.0, kDistTol) << method;
      EXPECT_NEAR(r.t[k], d / vh, kTimeRel * d / vh) << method;
      if (std::string(method) != "euler") {
        const double y = 5.0 + d * std::tan(th) - kG * d * d / (2 * vh * vh);
        EXPECT_NEAR(pos.y(), y, kHeightRel * y) << method;
      }
    }
  }
}

TEST(RangeTableTest, ClosedFormRowsEqualTheIntegratorsAndEndOnTheLast) {
  const io::Scenario s = scenario(kVacuum);
  const Rows a = fly(s.problem, 250.0, 1000.0, false), n = fly(s.problem, 250.0, 1000.0, true);
  ASSERT_EQ(a.d.size(), 4u);
  ASSERT_EQ(n.d.size(), 4u);
  EXPECT_EQ(a.sum.status, Status::downrange);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(a.t[k], n.t[k], kTimeRel * a.t[k]);
    EXPECT_NEAR(a.x[k][1], n.x[k][1], kHeightRel * a.x[k][1]);
  }
  // --to past the impact (3158 m): rows to the impact, which ends the run as usual.
  const Rows all = fly(s.problem, 250.0, 1e6, false), alln = fly(s.problem, 250.0, 1e6, true);
  EXPECT_EQ(all.d.size(), 12u);
  EXPECT_EQ(alln.d.size(), 12u);
  EXPECT_EQ(all.sum.status, Status::impact);
  EXPECT_EQ(alln.sum.status, Status::impact);
  // `to` not a multiple: the last row is the last multiple below it.
  EXPECT_EQ(fly(s.problem, 250.0, 999.0, true).d.back(), 750.0);
  // Decimal spacing: 0.1 m rows are at 0.1 k to the digit (0.3, not 0.30000000000000004).
  const Rows dec = fly(s.problem, 0.1, 1.0, true);
  ASSERT_EQ(dec.d.size(), 10u);
  EXPECT_EQ(dec.d[2], 0.3);
  EXPECT_EQ(dec.d[9], 1.0);
}

TEST(RangeTableTest, RowsChangeNoStep) {
  // The same flight with and without rows: the same steps, the same time samples.
  const io::Scenario s = scenario(R"({"launch":{"speed":800,"angle":1,"height":2},"drag":{"model":"G7","bc":0.3}})");
  std::vector<Sample> with, without;
  const Rows r = fly(s.problem, 37.0, std::numeric_limits<double>::infinity(), true, 0.01, &with);
  Problem numeric = s.problem;
  numeric.solver.force_numeric = true;
  const Summary plain = solve(numeric, SolveOptions{0.01}, [&](const Sample& x) { without.push_back(x); });
  EXPECT_GT(r.d.size(), 10u);
  EXPECT_EQ(r.sum.steps, plain.steps);
  EXPECT_EQ(r.sum.time_of_flight, plain.time_of_flight);
  ASSERT_EQ(with.size(), without.size());
  for (std::size_t i = 0; i < with.size(); ++i) EXPECT_EQ(with[i].x, without[i].x);
}

TEST(RangeTableTest, RangeRowMeasuresFromTheSight) {
  // Level line of sight 0.05 m above the muzzle: drop = y0 + h - y, its angle atan(drop / d).
  io::Scenario s = scenario(R"({"gravity":9.8,"launch":{"speed":300,"angle":10,"height":5,"sight_height":0.05}})");
  std::vector<RangeRow> rows;
  const Summary sum = range_table(s.problem, RangeTableOptions{500.0, 1500.0}, [&](const RangeRow& r) {
    rows.push_back(r);
  });
  EXPECT_EQ(sum.status, Status::downrange);
  ASSERT_EQ(rows.size(), 3u);
  for (const RangeRow& r : rows) {
    const double drop = 5.05 - r.x[1];
    EXPECT_NEAR(r.drop, drop, 1e-12 * std::fabs(drop));
    EXPECT_NEAR(r.drop_angle, std::atan2(drop, r.distance), 1e-15);
    EXPECT_EQ(r.windage, 0.0);
    EXPECT_NEAR(r.energy, 0.5 * 1.0 * r.speed * r.speed, 1e-12 * r.energy);  // default mass 1 kg
    EXPECT_NEAR(r.mach, r.speed / 340.293988026089, 1e-12);
  }
}

TEST(RangeTableTest, ZeroAgainstTheVacuumClosedForm) {
  // Through (D, y0 + h): tan(theta) = (v^2 - sqrt(v^4 - g (g D^2 + 2 h v^2))) / (g D), the low arc.
  for (const double h : {0.0, 0.05, 0.5}) {
    for (const double D : {50.0, 300.0, 2000.0}) {
      const io::Scenario s = scenario(R"({"gravity":9.8,"launch":{"speed":300,"height":5,"sight_height":)" +
                                      std::to_string(h) + "}}");
      const ZeroSolution z = aim_zero(s.problem, io::launch_family(s), D);
      ASSERT_TRUE(z.found) << h << " " << D;
      const double v = 300.0;
      const double want = std::atan((v * v - std::sqrt(v * v * v * v - kG * (kG * D * D + 2 * h * v * v))) / (kG * D));
      EXPECT_NEAR(z.angle, want, kZeroAngleTol) << h << " " << D;
      EXPECT_LE(z.miss, 1e-6);
      EXPECT_EQ(z.at_zero.distance, D);
    }
  }
  // Beyond the maximum range there is no zero.
  const io::Scenario s = scenario(R"({"gravity":9.8,"launch":{"speed":30,"height":5}})");
  EXPECT_FALSE(aim_zero(s.problem, io::launch_family(s), 200.0).found);
}

// Rows along an inclined line of sight, in vacuum: the row at range d is the first root of
// (r(t) - o).u = d, a quadratic in t (u the line's direction, o the sight). The integrator's
// rows (Newton on the dense output, the vertical term included) against that root, and the
// closed form's (VacuumFlight) against it too.
TEST(RangeTableTest, RowsAlongAnInclinedLineOfSightAreTheQuadraticsRoot) {
  constexpr double kRowTimeRel = 1e-11;  // relative: the event's 1e-13 s and the integration at 1e-11
  for (const double look : {30.0, -15.0}) {
    io::Scenario s = scenario(R"({"gravity":9.8,"launch":{"speed":300,"angle":)" + std::to_string(look + 2.0) +
                              R"(,"azimuth":30,"height":500,"sight_height":0.05,"look_angle":)" + std::to_string(look) +
                              R"(},"target":{"height":0}})");
    const Problem& p = s.problem;
    const Sightline los = sightline(p);
    const Vec3 v0 = p.launch.velocity, c0 = p.launch.position - los.origin;
    const double b = v0.dot(los.along), q = 0.5 * kG * los.along.y();
    for (const bool numeric : {false, true}) {
      Problem pq = p;
      pq.solver.force_numeric = numeric;
      std::vector<RangeRow> rows;
      const Summary sum = range_table(pq, RangeTableOptions{250.0, 1000.0, true}, [&](const RangeRow& r) { rows.push_back(r); });
      ASSERT_EQ(rows.size(), 4u) << look << numeric;
      EXPECT_EQ(sum.status, Status::downrange);
      for (std::size_t k = 0; k < rows.size(); ++k) {
        const double d = 250.0 * static_cast<double>(k + 1), e = d - c0.dot(los.along);
        const double t = 2.0 * e / (b + std::sqrt(b * b - 4.0 * q * e));
        EXPECT_EQ(rows[k].distance, d);
        EXPECT_NEAR(rows[k].t, t, kRowTimeRel * t) << look << " " << numeric << " row " << k;
        EXPECT_NEAR((position(rows[k].x) - los.origin).dot(los.along), d, kDistTol) << look << numeric;
      }
    }
  }
}

// The vertical target plane in vacuum: crossed at t = X / (v cos(theta) cos(az-offset)), X its
// horizontal distance D cos(look) - h sin(look) downrange; the hit's drop is the closed form's.
TEST(RangeTableTest, TheTargetPlaneIsCrossedWhereTheClosedFormSays) {
  constexpr double kHitRel = 1e-11;  // relative: the event's 1e-13 s and the integration at 1e-11
  io::Scenario s = scenario(R"({"gravity":9.8,"launch":{"speed":300,"angle":22,"azimuth":30,"sight_height":0.05,)"
                            R"("look_angle":20},"target":{"distance":2000}})");
  const Problem& p = s.problem;
  const Summary sum = solve(p, SolveOptions{}, nullptr);
  ASSERT_EQ(sum.status, Status::target);
  ASSERT_TRUE(sum.target);
  const double X = 2000.0 * std::cos(20.0 * kDeg) - 0.05 * std::sin(20.0 * kDeg);
  EXPECT_NEAR(target_plane_downrange(p), X, 1e-12 * X);
  const double vh = 300.0 * std::cos(22.0 * kDeg), t = X / vh;
  EXPECT_NEAR(sum.target->t, t, kHitRel * t);
  EXPECT_NEAR(sum.target->horizontal, X, kDistTol);
  // The closed form's point at t, measured against the line of sight.
  const Sightline los = sightline(p);
  const Vec3 r = p.launch.position + p.launch.velocity * t - 0.5 * kG * t * t * Vec3::UnitY();
  EXPECT_NEAR(sum.target->drop, -(r - los.origin).dot(los.up), 1e-8);  // m
  EXPECT_NEAR(sum.target->windage, 0.0, 1e-8);
  EXPECT_FALSE(sum.impact);  // no ground in a shooter's scenario
}

}  // namespace
}  // namespace traj
