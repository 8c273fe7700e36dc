// The book's Tables 6-1 to 6-4 against hand-computed values (both unit
// systems), the generalised closed form against the tables, and the six
// properties of projectile motion the book lists, over random launches.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "book_formulas.hpp"
#include "traj/vacuum.hpp"

namespace traj {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kRel = 1e-12;  // relative tolerance for closed-form identities

namespace t1 = book::table_6_1;
namespace t2 = book::table_6_2;
namespace t3 = book::table_6_3;
namespace t4 = book::table_6_4;

Problem launch(double v0, double phi_deg, double g, double y0 = 0.0, double yt = 0.0, double azimuth_deg = 0.0) {
  Problem p;
  p.gravity = g;
  const double phi = phi_deg * kDeg, az = azimuth_deg * kDeg;
  p.launch.velocity = v0 * Vec3(std::cos(phi) * std::cos(az), std::sin(phi), std::cos(phi) * std::sin(az));
  p.launch.position = Vec3(0, y0, 0);
  p.target.height = yt;
  return p;
}

// Hand values: v0 = 50 m/s, 45 deg, g = 9.8 m/s^2 (SI). T = 2 v0 sin(phi)/g,
// h = v0^2 sin^2(phi)/(2g) = 2500/39.2, R = v0^2/g = 2500/9.8.
TEST(VacuumTableTest, Table61HandValuesSi) {
  const double v0 = 50, phi = 45 * kDeg, g = 9.8;
  EXPECT_NEAR(t1::T(v0, phi, g), 7.2153753182300754, 1e-12);
  EXPECT_NEAR(t1::h(v0, phi, g), 63.775510204081633, 1e-11);
  EXPECT_NEAR(t1::R(v0, phi, t1::T(v0, phi, g)), 255.10204081632653, 1e-10);
  EXPECT_NEAR(t1::x(v0, phi, 2.0), 70.710678118654752, 1e-11);
  EXPECT_NEAR(t1::y(v0, phi, g, 2.0), 70.710678118654752 - 19.6, 1e-11);
  EXPECT_NEAR(t1::vx(v0, phi), 35.355339059327376, 1e-12);
  EXPECT_NEAR(t1::vy(v0, phi, g, 2.0), 35.355339059327376 - 19.6, 1e-12);
  EXPECT_NEAR(t1::v(v0, phi, g, 2.0), std::hypot(35.355339059327376, 15.755339059327376), 1e-12);
}

// English: v0 = 190 ft/s, 30 deg, g = 32.2 ft/s^2. T = 190/32.2 s,
// h = 190^2/4/64.4 ft, R = 190^2 sin(60 deg)/32.2 ft.
TEST(VacuumTableTest, Table61HandValuesEnglish) {
  const double v0 = 190, phi = 30 * kDeg, g = 32.2;
  EXPECT_NEAR(t1::T(v0, phi, g), 5.9006211180124224, 1e-12);
  EXPECT_NEAR(t1::h(v0, phi, g), 140.13975155279503, 1e-10);
  EXPECT_NEAR(t1::R(v0, phi, t1::T(v0, phi, g)), 970.91667939808166, 1e-9);
}

// Target 20 m higher: v0 = 60 m/s, 40 deg. h = (60 sin40)^2/19.6, T = vy0/g + sqrt(2(h-20)/g).
TEST(VacuumTableTest, Table62HandValues) {
  const double v0 = 60, phi = 40 * kDeg, g = 9.8, b = 20;
  const double vy0 = 38.567256581192357;  // 60 sin 40 deg
  EXPECT_NEAR(t2::h(v0, phi, g), vy0 * vy0 / 19.6, 1e-10);
  EXPECT_NEAR(t2::T(v0, phi, g, b), 7.3127129581782820, 1e-11);
}

// Target 50 m lower: v0 = 30 m/s, 30 deg. h = 50 + 15^2/19.6, T = 15/9.8 + sqrt(2h/9.8).
TEST(VacuumTableTest, Table63HandValues) {
  const double v0 = 30, phi = 30 * kDeg, g = 9.8, b = 50;
  EXPECT_NEAR(t3::h(v0, phi, g, b), 61.479591836734694, 1e-11);
  EXPECT_NEAR(t3::T(v0, phi, g, b), 5.0727663178999550, 1e-11);
}

// Dropped from 500 ft at 176 ft/s (120 mph): T = sqrt(1000/32.2), R = 176 T.
TEST(VacuumTableTest, Table64HandValuesEnglish) {
  const double v0 = 176, g = 32.2, h = 500;
  const double T = t4::T(h, g);
  EXPECT_NEAR(T, 5.5727821257535282, 1e-12);
  EXPECT_NEAR(t4::R(v0, T), 980.80965413262096, 1e-9);
  EXPECT_NEAR(t4::y(h, g, T), 0.0, 1e-10);
  EXPECT_NEAR(t4::h(g, T), h, 1e-10);
  EXPECT_NEAR(t4::vx(v0), 176.0, 0.0);
  EXPECT_NEAR(t4::vy(g, 2.0), -64.4, 1e-12);
  EXPECT_NEAR(t4::v(v0, g, 2.0), std::hypot(176.0, 64.4), 1e-12);
  EXPECT_NEAR(t4::x(v0, 2.0), 352.0, 1e-12);
}

// The generalised solver reproduces each table's formulas.
TEST(VacuumFlightTest, MatchesTable61) {
  const Problem p = launch(50, 45, 9.8);
  const VacuumFlight f(p);
  const double phi = 45 * kDeg;
  EXPECT_NEAR(f.end_time(), t1::T(50, phi, 9.8), kRel * 10);
  EXPECT_NEAR(f.range(), t1::R(50, phi, t1::T(50, phi, 9.8)), kRel * 300);
  EXPECT_NEAR(f.apex_height(), t1::h(50, phi, 9.8), kRel * 100);
  for (double t : {0.0, 1.0, 3.3, 7.0}) {
    EXPECT_NEAR(f.position(t).x(), t1::x(50, phi, t), kRel * 300);
    EXPECT_NEAR(f.position(t).y(), t1::y(50, phi, 9.8, t), kRel * 300);
    EXPECT_NEAR(f.velocity(t).x(), t1::vx(50, phi), kRel * 50);
    EXPECT_NEAR(f.velocity(t).y(), t1::vy(50, phi, 9.8, t), kRel * 50);
    EXPECT_NEAR(f.speed(t), t1::v(50, phi, 9.8, t), kRel * 50);
  }
  EXPECT_EQ(classify(p), LaunchCase::same_level);
}

TEST(VacuumFlightTest, MatchesTable62And63And64) {
  {
    const VacuumFlight f(launch(60, 40, 9.8, 0, 20));
    EXPECT_NEAR(f.end_time(), t2::T(60, 40 * kDeg, 9.8, 20), 1e-12);
    EXPECT_NEAR(f.apex_height(), t2::h(60, 40 * kDeg, 9.8), 1e-11);
  }
  {
    const VacuumFlight f(launch(30, 30, 9.8, 50, 0));
    EXPECT_NEAR(f.end_time(), t3::T(30, 30 * kDeg, 9.8, 50), 1e-12);
    EXPECT_NEAR(f.apex_height(), t3::h(30, 30 * kDeg, 9.8, 50), 1e-11);
  }
  {
    const Problem p = launch(176, 0, 32.2, 500, 0);
    const VacuumFlight f(p);
    EXPECT_EQ(classify(p), LaunchCase::dropped);
    EXPECT_NEAR(f.end_time(), t4::T(500, 32.2), 1e-12);
    EXPECT_NEAR(f.range(), t4::R(176, t4::T(500, 32.2)), 1e-10);
  }
  {  // speed 0: free fall
    const VacuumFlight f(launch(0, 0, 9.8, 100, 0));
    EXPECT_NEAR(f.end_time(), std::sqrt(200 / 9.8), 1e-12);
    EXPECT_NEAR(f.range(), 0.0, 0.0);
  }
}

TEST(VacuumFlightTest, AzimuthRotatesRangeOnly) {
  const VacuumFlight a(launch(50, 30, 9.8, 0, 0, 0)), b(launch(50, 30, 9.8, 0, 0, 35));
  EXPECT_NEAR(a.range(), b.range(), 1e-10);
  EXPECT_NEAR(b.position(b.end_time()).z() / b.position(b.end_time()).x(), std::tan(35 * kDeg), 1e-12);
}

TEST(VacuumFlightTest, TargetAboveApexEndsOnTheGround) {
  // 10 m/s straight up (apex 5.10 m) at a plane 60 m up: never reached; the flight ends on the ground at 2 v0 / g.
  const VacuumFlight f(launch(10, 90, 9.8, 0, 60));
  EXPECT_FALSE(f.reaches_target());
  EXPECT_NEAR(f.apex_height(), 100 / 19.6, 1e-12);
  EXPECT_NEAR(f.end_time(), 20 / 9.8, 1e-12);
  const Summary s = f.run(0.0, nullptr);
  EXPECT_EQ(s.status, Status::ground);
  EXPECT_FALSE(s.impact);
  EXPECT_FALSE(s.time_of_flight);
  EXPECT_FALSE(s.range);
  ASSERT_TRUE(s.apex);
  EXPECT_EQ(s.final_state.x[1], 0.0);  // on the ground
  EXPECT_NEAR(s.final_state.x[4], -10.0, 1e-12);
  // Aimed down from 3 m at a higher plane: no apex, on the ground where y0 + vy0 t - g t^2 / 2 = 0.
  const Summary d = VacuumFlight(launch(10, -10, 9.8, 3, 5)).run(0.0, nullptr);
  EXPECT_EQ(d.status, Status::ground);
  EXPECT_FALSE(d.apex);
  const double vy = -10 * std::sin(10 * kDeg);
  EXPECT_NEAR(d.final_state.t, (vy + std::sqrt(vy * vy + 2 * 9.8 * 3)) / 9.8, 1e-12);
  // From the ground itself, aimed down: on the ground at once.
  EXPECT_EQ(VacuumFlight(launch(10, -10, 9.8, 0, 1)).run(0.0, nullptr).final_state.t, 0.0);
}

TEST(VacuumFlightTest, ApexOnlyWhenRising) {
  EXPECT_TRUE(VacuumFlight(launch(10, 30, 9.8, 5, 0)).run(0.0, nullptr).apex);
  EXPECT_FALSE(VacuumFlight(launch(10, 0, 9.8, 5, 0)).run(0.0, nullptr).apex);    // level: the table 6-4 drop
  EXPECT_FALSE(VacuumFlight(launch(10, -30, 9.8, 5, 0)).run(0.0, nullptr).apex);  // downward
}

// The book's six statements about projectile motion, over random launches.
class VacuumPropertyTest : public ::testing::Test {
 protected:
  std::mt19937_64 rng{20261212};
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
};

TEST_F(VacuumPropertyTest, SixStatementsHold) {
  for (int i = 0; i < 500; ++i) {
    const double v0 = uniform(1, 500), phi = uniform(1, 89), g = uniform(1, 40);
    const VacuumFlight f(launch(v0, phi, g));
    const double T = f.end_time();
    // 1. The trajectory is a parabola: y is quadratic in x (third difference vanishes).
    {
      auto y_of_x = [&](double x) { return f.position(x / (v0 * std::cos(phi * kDeg))).y(); };
      const double X = f.range(), d = X / 4;
      const double third = y_of_x(3 * d) - 3 * y_of_x(2 * d) + 3 * y_of_x(d) - y_of_x(0);
      EXPECT_NEAR(third, 0.0, 1e-9 * f.apex_height() + 1e-12);
    }
    // 2. 45 deg maximises range for a given speed.
    EXPECT_GE(VacuumFlight(launch(v0, 45, g)).range() * (1 + 1e-14), f.range());
    // 3. Impact speed equals launch speed on level ground.
    EXPECT_NEAR(f.speed(T), v0, 1e-12 * v0);
    // 4. vy = 0 at the apex.
    EXPECT_NEAR(f.velocity(f.apex_time()).y(), 0.0, 1e-12 * v0);
    // 5. Rise time equals fall time.
    EXPECT_NEAR(f.apex_time(), T - f.apex_time(), 1e-12 * T);
    // 6. Fall time equals the free-fall time from the apex height.
    const VacuumFlight drop(launch(0, 0, g, f.apex_height(), 0));
    EXPECT_NEAR(T - f.apex_time(), drop.end_time(), 1e-11 * T);
  }
}

TEST_F(VacuumPropertyTest, SamplesIncludeLaunchAndExactImpact) {
  const VacuumFlight f(launch(50, 45, 9.8));
  std::vector<Sample> rows;
  const Summary s = f.run(0.5, [&](const Sample& r) { rows.push_back(r); });
  ASSERT_GE(rows.size(), 2u);
  EXPECT_EQ(rows.front().t, 0.0);
  EXPECT_EQ(rows.back().t, s.time_of_flight.value());
  EXPECT_EQ(rows.back().x[1], 0.0);
  EXPECT_EQ(rows.size(), static_cast<std::size_t>(std::floor(s.time_of_flight.value() / 0.5)) + 2);
}

}  // namespace
}  // namespace traj
