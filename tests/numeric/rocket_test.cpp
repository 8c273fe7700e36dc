// Rockets and variable mass against closed forms: the book's constant-burn
// rocket (rocket equation), thrust curves (rocket equation with the
// effective exhaust speed), the pad and the rail, and mass gathered or shed
// at zero absolute velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "events.hpp"
#include "forces/thrust.hpp"
#include "traj/io/motor.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kRel = 1e-9;       // numeric vs closed form, relative (issue promise)
constexpr double kTimeTol = 1e-9;   // s, event times
constexpr double kG = 9.8;          // m/s^2
constexpr double kDenseAcrossSwitch = 1e-6;  // relative, dense output inside a step with a discontinuity

// The book's rocket: m0 = dry + propellant, burn rate m', exhaust speed u, straight up.
Problem constant_burn(double dry, double prop, double rate, double u, double angle_deg = 90.0) {
  Problem p;
  p.gravity = kG;
  const double a = angle_deg * std::numbers::pi / 180;
  p.launch.direction = angle_deg == 90.0 ? Vec3(0, 1, 0) : Vec3(std::cos(a), std::sin(a), 0);
  RocketDef r;
  r.stages = {make_stage(ConstantBurn{rate, u, prop / rate}, prop)};
  p.rocket = r;
  p.body.mass = dry + prop;
  p.solver.max_time = 1000;
  return p;
}

// v(t) = u ln(m0/m) - g t, h(t) = (u/k)[(1 - kt) ln(1 - kt) + kt] - g t^2/2, k = m'/m0.
double burn_speed(double m0, double rate, double u, double g, double t) {
  return u * std::log(m0 / (m0 - rate * t)) - g * t;
}
double burn_height(double m0, double rate, double u, double g, double t) {
  const double k = rate / m0;
  return (u / k) * ((1 - k * t) * std::log(1 - k * t) + k * t) - 0.5 * g * t * t;
}

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

TEST(RocketTest, ConstantBurnMatchesRocketEquation) {
  const double dry = 60, prop = 40, rate = 2, u = 2000, m0 = dry + prop, tb = prop / rate;
  const Problem p = constant_burn(dry, prop, rate, u);
  EXPECT_FALSE(closed_form_applies(p));
  const Summary s = solve(p, {}, nullptr);
  ASSERT_TRUE(s.rocket && s.rocket->burnout);
  const EventPoint& b = *s.rocket->burnout;
  EXPECT_EQ(b.t, tb);
  const double vb = burn_speed(m0, rate, u, kG, tb), hb = burn_height(m0, rate, u, kG, tb);
  EXPECT_LE(rel(b.x[4], vb), kRel) << b.x[4] << " vs " << vb;
  EXPECT_LE(rel(b.x[1], hb), kRel) << b.x[1] << " vs " << hb;
  EXPECT_LE(rel(b.x[6], dry), 1e-14);
  // Coast: apex from the burnout state.
  EXPECT_LE(rel(s.apex.value().x[1], hb + vb * vb / (2 * kG)), kRel);
  EXPECT_NEAR(s.apex.value().t, tb + vb / kG, kTimeTol);
  // Fall from the apex to the ground.
  const double h_apex = hb + vb * vb / (2 * kG);
  EXPECT_NEAR(s.time_of_flight.value(), tb + vb / kG + std::sqrt(2 * h_apex / kG), kTimeTol);
  EXPECT_EQ(s.status, Status::impact);
  EXPECT_LE(rel(s.max_speed, std::sqrt(2 * kG * h_apex)), kRel);  // impact is faster than burnout here
  // Largest acceleration just before burnout: m'u / m_dry - g.
  EXPECT_LE(rel(s.max_acceleration, rate * u / dry - kG), kRel);
  EXPECT_DOUBLE_EQ(s.rocket->total_impulse, rate * u * tb);
  ASSERT_TRUE(s.rocket->liftoff_time);
  EXPECT_EQ(*s.rocket->liftoff_time, 0.0);
}

TEST(RocketTest, MidBurnStateMatchesClosedForm) {
  const double m0 = 100, rate = 2, u = 2000;
  const Problem p = constant_burn(60, 40, rate, u);
  double worst = 0;
  solve(p, {0.5}, [&](const Sample& s) {
    if (s.t <= 0 || s.t >= 20) return;
    worst = std::max(worst, rel(s.x[4], burn_speed(m0, rate, u, kG, s.t)));
    worst = std::max(worst, rel(s.x[1], burn_height(m0, rate, u, kG, s.t)));
    worst = std::max(worst, rel(s.x[6], m0 - rate * s.t));
  });
  EXPECT_LE(worst, kRel);
}

TEST(RocketTest, HeldOnPadUntilThrustExceedsWeight) {
  // T = 800 N against 980 N: liftoff when m = T/g, t* = (m0 - T/g)/m'.
  const double m0 = 100, rate = 2, u = 400, T = rate * u;
  const Problem p = constant_burn(70, 30, rate, u);
  const double t_lift = (m0 - T / kG) / rate;
  const Summary s = solve(p, {}, nullptr);
  ASSERT_TRUE(s.rocket->liftoff_time);
  EXPECT_NEAR(*s.rocket->liftoff_time, t_lift, 1e-12);
  // From liftoff: v = u ln(m(t*)/m(t)) - g (t - t*).
  const double tb = 15, m_lift = m0 - rate * t_lift;
  const double vb = u * std::log(m_lift / (m0 - rate * tb)) - kG * (tb - t_lift);
  ASSERT_TRUE(s.rocket->burnout);
  EXPECT_LE(rel(s.rocket->burnout->x[4], vb), kRel);
  EXPECT_EQ(s.status, Status::impact);
}

TEST(RocketTest, LaunchedWithSpeedIsNotHeld) {
  // 500 N against 980 N but moving up at 50 m/s: it flies (and decelerates) from t = 0.
  Problem p = constant_burn(90, 10, 1, 500);
  p.launch.velocity = Vec3(0, 50, 0);
  const Summary s = solve(p, {}, nullptr);
  ASSERT_TRUE(s.rocket->liftoff_time);
  EXPECT_EQ(*s.rocket->liftoff_time, 0.0);
  ASSERT_TRUE(s.rocket->burnout);
  // v(t) = v0 + u ln(m0/m) - g t
  EXPECT_LE(rel(s.rocket->burnout->x[4], 50 + burn_speed(100, 1, 500, kG, 10)), kRel);
  EXPECT_EQ(s.status, Status::impact);
}

TEST(RocketTest, NeverLeavingThePadEndsWithStatus) {
  const Problem p = constant_burn(90, 10, 1, 500);  // 500 N against 980 N
  const Summary s = solve(p, {}, nullptr);
  EXPECT_EQ(s.status, Status::no_liftoff);
  EXPECT_FALSE(s.impact);  // it never flew: no impact, no time of flight
  EXPECT_FALSE(s.time_of_flight);
  EXPECT_EQ(s.final_state.t, 10.0);
  EXPECT_FALSE(s.rocket->liftoff_time);
  EXPECT_EQ(s.final_state.x[1], 0.0);
  EXPECT_EQ(s.final_state.x[4], 0.0);
  EXPECT_LE(rel(s.final_state.x[6], 90.0), 1e-14);
  // Without the pad it falls through the launch plane at once.
  Problem free = p;
  free.rocket->wait_for_liftoff = false;
  const Summary f = solve(free, {}, nullptr);
  EXPECT_EQ(f.status, Status::impact);
  EXPECT_EQ(f.time_of_flight.value(), 0.0);
}

TEST(RocketTest, InfiniteThrustEndsNonFiniteNotHang) {
  // The scenario reader rejects this; the driver must still stop on a NaN first step.
  Problem p = constant_burn(1, 1, 1e300, 1e300);
  const Summary s = solve(p, {}, nullptr);
  EXPECT_EQ(s.status, Status::non_finite);
  EXPECT_EQ(s.steps, 0);
}

TEST(RocketTest, RailGuidesAlongLaunchDirection) {
  // On a rail inclined at theta the rocket moves along it: the book's rocket with g sin(theta).
  const double m0 = 100, rate = 2, u = 2000, theta_deg = 60, L = 50;
  const double theta = theta_deg * std::numbers::pi / 180, gs = kG * std::sin(theta);
  Problem p = constant_burn(60, 40, rate, u, theta_deg);
  p.rocket->rail_length = L;
  const Summary s = solve(p, {}, nullptr);
  ASSERT_TRUE(s.rocket->rail_exit);
  auto g = [&](double t) { return burn_height(m0, rate, u, gs, t) - L; };
  const double te = brent_root(g, 0.1, 20.0, g(0.1), g(20.0), 1e-14);
  EXPECT_NEAR(s.rocket->rail_exit->t, te, kTimeTol);
  const Vec3 v = velocity(s.rocket->rail_exit->x);
  EXPECT_LE(rel(v.norm(), burn_speed(m0, rate, u, gs, te)), kRel);
  // Still along the rail. The exit is located on the dense output of a step that spans the switch from
  // guided to free flight, so the direction holds to the interpolant's accuracy, not to kRel.
  EXPECT_NEAR(v.y() / v.x(), std::tan(theta), kDenseAcrossSwitch);
  // Off the rail gravity turns it: the burnout flight path is below the rail angle.
  const Vec3 vb = velocity(s.rocket->burnout->x);
  EXPECT_LT(std::atan2(vb.y(), vb.x()), theta - 1e-3);
  EXPECT_GT(s.range.value(), 0.0);
}

TEST(RocketTest, RailDoesNotGuideTheLandingNearThePad) {
  // A vertical 20 m rail: coming down in a crosswind, the rocket passes below 20 m again,
  // and the rail (left at its exit) no longer guides it. The descent equals a plain drag
  // body's flight from the rocket's apex state, so the landing agrees with it.
  constexpr double kLandingTol = 1e-6;  // m, the same coast by two routes (tolerance-limited)
  Problem p = constant_burn(1.0, 0.5, 0.25, 400.0);
  p.rocket->rail_length = 20.0;
  p.body.area = 0.005;
  p.body.diameter = 0.08;
  p.drag = DragDef{QuadraticDrag{ConstantCd{0.6}}};
  p.atmosphere.constant.density = 1.2;
  p.wind.velocity = Vec3(6, 0, 0);
  const Summary s = solve(p, {}, nullptr);
  ASSERT_TRUE(s.rocket->rail_exit && s.apex && s.impact);
  Problem coast = p;
  coast.rocket.reset();
  coast.body.mass = 1.0;  // dry
  coast.launch.position = position(s.apex->x);
  coast.launch.velocity = velocity(s.apex->x);
  const Summary c = solve(coast, {}, nullptr);
  ASSERT_TRUE(c.impact);
  EXPECT_NEAR(s.impact->t, s.apex->t + c.impact->t, kTimeTol * 1e3);
  EXPECT_NEAR(s.impact->x[0], c.impact->x[0], kLandingTol);
  EXPECT_NEAR(s.impact->x[3], c.impact->x[3], kLandingTol);  // m/s: the drag still turns it downwind
}

TEST(RocketTest, ThrustCurveBurnoutSpeedMatchesRocketEquation) {
  // No gravity, no drag: dv = -(I/m_p) dm/m, so dv = u_eff ln(m0/m1), u_eff = I_tot/m_prop.
  for (const char* file : {"Estes_C6.eng", "AeroTech_F32.eng", "Cesaroni_M1670.eng", "Estes_A8.rse"}) {
    SCOPED_TRACE(file);
    const io::MotorFile m = io::load_motor(std::string(TRAJ_SHARED_DIR) + "/motors/" + file);
    const double airframe = 2.0 * m.total_mass;
    Problem p;
    p.gravity = 0.0;
    p.launch.direction = Vec3(0, 1, 0);
    p.launch.position = Vec3(0, 1, 0);  // above the target plane: zero thrust at t = 0 is not an impact
    RocketDef r;
    r.stages = {make_stage(m.curve, m.propellant_mass)};
    p.rocket = r;
    p.body.mass = airframe + m.total_mass;
    p.solver.max_time = m.curve.burn_time() + 1.0;
    const Summary s = solve(p, {}, nullptr);
    ASSERT_TRUE(s.rocket->burnout);
    const double m0 = p.body.mass, m1 = m0 - m.propellant_mass;
    const double u_eff = m.curve.total_impulse() / m.propellant_mass;
    EXPECT_LE(rel(s.rocket->burnout->x[4], u_eff * std::log(m0 / m1)), kRel);
    EXPECT_LE(rel(s.rocket->burnout->x[6], m1), 1e-12);
    EXPECT_EQ(s.rocket->burnout->t, m.curve.burn_time());
    EXPECT_EQ(s.status, Status::max_time);
  }
}

TEST(RocketTest, ThrustCurveLiftoffWhenThrustEqualsWeight) {
  const io::MotorFile m = io::load_motor(std::string(TRAJ_SHARED_DIR) + "/motors/Estes_C6.eng");
  Problem p;
  p.gravity = kG;
  p.launch.direction = Vec3(0, 1, 0);
  RocketDef r;
  r.stages = {make_stage(m.curve, m.propellant_mass)};
  p.rocket = r;
  p.body.mass = 0.05 + m.total_mass;
  const Summary s = solve(p, {}, nullptr);
  ASSERT_TRUE(s.rocket->liftoff_time);
  const double t = *s.rocket->liftoff_time;
  const double weight = (p.body.mass - propellant_burned(p.rocket->stages[0], t)) * kG;
  EXPECT_NEAR(m.curve.at(t), weight, 1e-9);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 0.031);  // on the first segment (0.946 N at 0.031 s)
  EXPECT_EQ(s.status, Status::impact);
  EXPECT_GT(s.apex.value().x[1], 10.0);
}

TEST(MassRateTest, GatheringMassFromRestWhileFalling) {
  // d(mv)/dt = m g with m = m0 + k t from rest: v = g (m0 t + k t^2/2) / (m0 + k t),
  // fall = g/(2k^2) [(s^2 - m0^2)/2 - m0^2 ln(s/m0)], s = m0 + k t.
  const double m0 = 0.01, k = 0.002, h0 = 1000;
  Problem p;
  p.gravity = kG;
  p.body.mass = m0;
  p.launch.position = Vec3(0, h0, 0);
  p.mass_rate = MassRateDef{k, kNever};
  const Summary s = solve(p, {}, nullptr);
  ASSERT_EQ(s.status, Status::impact);
  const double T = s.time_of_flight.value(), sT = m0 + k * T;
  EXPECT_LE(rel(-s.impact.value().x[4], kG * (m0 * T + 0.5 * k * T * T) / sT), kRel);
  const double fall = kG / (2 * k * k) * (0.5 * (sT * sT - m0 * m0) - m0 * m0 * std::log(sT / m0));
  EXPECT_LE(rel(fall, h0), kRel);
  EXPECT_LE(rel(s.impact.value().x[6], sT), 1e-13);
  // Slower than a body of constant mass would be.
  EXPECT_LT(-s.impact.value().x[4], std::sqrt(2 * kG * h0));
}

TEST(MassRateTest, SheddingMassAtRestSpeedsUpHorizontally) {
  // Horizontal momentum is conserved by mass left at rest: m vx = m0 vx0, so vx = m0 vx0 / (m0 - c t)
  // until the minimum mass, then constant.
  const double m0 = 2.0, c = 0.05, vx0 = 20, h0 = 500, t_stop = 8.0;
  Problem p;
  p.gravity = kG;
  p.body.mass = m0;
  p.launch.position = Vec3(0, h0, 0);
  p.launch.velocity = Vec3(vx0, 0, 0);
  p.mass_rate = MassRateDef{-c, t_stop};
  double worst = 0;
  const Summary s = solve(p, {0.25}, [&](const Sample& r) {
    const double m = m0 - c * std::min(r.t, t_stop);
    worst = std::max(worst, rel(r.x[3], m0 * vx0 / m));
    worst = std::max(worst, rel(r.x[6], m));
  });
  EXPECT_LE(worst, kRel);
  ASSERT_EQ(s.status, Status::impact);
  EXPECT_LE(rel(s.impact.value().x[3], m0 * vx0 / (m0 - c * t_stop)), kRel);
}

}  // namespace
}  // namespace traj
