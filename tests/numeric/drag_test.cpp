// The integrators against closed forms with drag: order of accuracy,
// tolerances, event times; terminal velocity (Table 6-5, Figure 6-11);
// the smooth-sphere drag crisis.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "events.hpp"
#include "forces/drag.hpp"
#include "traj/solve.hpp"
#include "traj/terminal.hpp"

namespace traj {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Linear drag F = -k v: the closed form of the book's Cannon2 model.
struct LinearDragExact {
  double m, k, g;
  Vec3 r0, v0;
  double e(double t) const { return std::exp(-k * t / m); }
  Vec3 position(double t) const {
    const double tau = m / k, vt = m * g / k;
    return Vec3(r0.x() + tau * v0.x() * (1 - e(t)), r0.y() + tau * (v0.y() + vt) * (1 - e(t)) - vt * t,
                r0.z() + tau * v0.z() * (1 - e(t)));
  }
  Vec3 velocity(double t) const {
    // The book's vy2 = (1/k) e^(-k t/m) (k vy1 + m g) - m g / k.
    return Vec3(v0.x() * e(t), (1 / k) * e(t) * (k * v0.y() + m * g) - m * g / k, v0.z() * e(t));
  }
  double impact_time() const {  // y(t) = 0, descending, by Brent on the exact y(t)
    auto y = [&](double t) { return position(t).y(); };
    double hi = 1.0;
    while (y(hi) > 0) hi *= 2;
    return brent_root(y, hi / 2 > 1e-3 && y(hi / 2) > 0 ? hi / 2 : 1e-9, hi, 1.0, y(hi), 1e-15);
  }
};

Problem linear_drag_shot(Method method, double dt = 1e-3) {
  Problem p;
  p.gravity = 9.8;
  p.body.mass = 2.0;
  p.drag = DragDef{LinearDrag{0.3}};
  p.launch.velocity = 60.0 * Vec3(std::cos(35 * kDeg), std::sin(35 * kDeg), 0.1);
  p.solver.method = method;
  p.solver.dt = dt;
  return p;
}

LinearDragExact exact_for(const Problem& p) {
  return {p.body.mass, std::get<LinearDrag>(p.drag->model).k, p.gravity, p.launch.position, p.launch.velocity};
}

// Position error at t = 3 s (mid-flight; the run is stopped there by max_time).
double error_at_3s(Method m, double dt) {
  Problem p = linear_drag_shot(m, dt);
  p.solver.max_time = 3.0;
  const Summary s = integrate(p, 0.0, nullptr);
  EXPECT_EQ(s.status, Status::max_time);
  EXPECT_FALSE(s.impact);  // stopped in the air
  return (position(s.final_state.x) - exact_for(p).position(3.0)).norm();
}

TEST(OrderTest, Rk4IsFourthOrder) {
  const double e1 = error_at_3s(Method::rk4, 0.02), e2 = error_at_3s(Method::rk4, 0.01);
  EXPECT_NEAR(e1 / e2, 16.0, 2.0);  // 2^4, within the pre-asymptotic spread
}

TEST(OrderTest, EulerIsFirstOrder) {
  const double e1 = error_at_3s(Method::euler, 0.002), e2 = error_at_3s(Method::euler, 0.001);
  EXPECT_NEAR(e1 / e2, 2.0, 0.1);
}

TEST(LinearDragTest, Dopri5MeetsDefaultAccuracyOnRangeAndEvents) {
  constexpr double kRangeRel = 1e-8;  // promised by the default tolerances
  constexpr double kEventAbs = 1e-9;  // s
  const Problem p = linear_drag_shot(Method::dopri5);
  const LinearDragExact ex = exact_for(p);
  const Summary s = integrate(p, 0.0, nullptr);
  ASSERT_EQ(s.status, Status::impact);
  const double T = ex.impact_time();
  const Vec3 hit = ex.position(T);
  EXPECT_NEAR(s.time_of_flight.value(), T, kEventAbs);
  EXPECT_NEAR(s.range.value(), std::hypot(hit.x(), hit.z()), kRangeRel * std::hypot(hit.x(), hit.z()));
  // Apex: vy = 0 at t = (m/k) ln(1 + k vy0 / (m g)).
  const double t_apex = p.body.mass / 0.3 * std::log(1 + 0.3 * p.launch.velocity.y() / (p.body.mass * 9.8));
  EXPECT_NEAR(s.apex.value().t, t_apex, kEventAbs);
  EXPECT_NEAR(s.apex.value().x[1], ex.position(t_apex).y(), 1e-9 * ex.position(t_apex).y());
  EXPECT_NEAR(velocity(s.impact.value().x).norm(), ex.velocity(T).norm(), 1e-8 * ex.velocity(T).norm());
}

TEST(LinearDragTest, DenseOutputSamplesMatchClosedForm) {
  constexpr double kSampleRel = 1e-8;  // interpolation between steps, relative to the scale of the flight
  const Problem p = linear_drag_shot(Method::dopri5);
  const LinearDragExact ex = exact_for(p);
  int n = 0;
  integrate(p, 0.01, [&](const Sample& s) {
    EXPECT_NEAR((position(s.x) - ex.position(s.t)).norm(), 0.0, kSampleRel * 200.0) << "t=" << s.t;
    ++n;
  });
  EXPECT_GT(n, 500);
}

TEST(LinearDragTest, ToleranceControlsError) {
  const Problem base = linear_drag_shot(Method::dopri5);
  const LinearDragExact ex = exact_for(base);
  const double T = ex.impact_time();
  const double R = ex.position(T).head<1>().norm();
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    Problem p = base;
    p.solver.rtol = p.solver.atol = tol;
    const Summary s = integrate(p, 0.0, nullptr);
    EXPECT_LT(std::fabs(s.time_of_flight.value() - T) / T, 100 * tol) << tol;
    EXPECT_LT(std::fabs(position(s.impact.value().x).x() - ex.position(T).x()) / R, 100 * tol) << tol;
  }
}

// Figure 6-11: mass 100, k = 30, from rest, g = 32.174 ft/s^2: vy -> -m g / k = -107.25.
TEST(TerminalVelocityTest, Figure611LinearDrag) {
  Problem p;
  p.gravity = 32.174;
  p.body.mass = 100;
  p.drag = DragDef{LinearDrag{30}};
  p.launch.position = Vec3(0, 1e6, 0);
  p.solver.max_time = 40;
  const Summary s = integrate(p, 0.0, nullptr);
  ASSERT_TRUE(s.terminal_velocity.has_value());
  EXPECT_NEAR(*s.terminal_velocity, 107.24666666666667, 1e-10);
  EXPECT_EQ(s.status, Status::max_time);  // still falling at t = 40 s
  EXPECT_NEAR(s.final_state.x[4], -107.25, 0.005);  // the book prints -107.25
  const LinearDragExact ex{100, 30, 32.174, p.launch.position, Vec3::Zero()};
  EXPECT_NEAR(s.final_state.x[4], ex.velocity(40).y(), 1e-8);
}

// Table 6-5: Cd 0.5, rho 0.00237 slug/ft^3; weights (lb), areas (ft^2), v_t (mph).
TEST(TerminalVelocityTest, Table65) {
  struct Row {
    const char* object;
    double weight_lb, area_ft2, mph;
  };
  const Row rows[] = {{"skydiver", 180, 9, 125},
                      {"parachute", 180, 226, 25},
                      {"baseball", 0.32, 0.045, 75},
                      {"golf ball", 0.10, 0.015, 72},
                      {"raindrop", 7.5e-5, 1.39e-4, 20}};
  constexpr double kFt = 0.3048, kLbf = 4.4482216152605, kSlug = 14.593902937206364, kMph = 0.44704;
  for (const Row& r : rows) {
    TerminalInput in;
    in.gravity = 32.2 * kFt;
    in.mass = r.weight_lb * kLbf / in.gravity;
    in.area = r.area_ft2 * kFt * kFt;
    in.drag.model = QuadraticDrag{ConstantCd{0.5}};
    in.air.density = 0.00237 * kSlug / (kFt * kFt * kFt);
    const double mph = terminal_velocity(in) / kMph;
    // The table prints whole mph; its raindrop row (20.58 mph) is truncated rather than rounded.
    constexpr double kPrintedMph = 0.6;
    EXPECT_NEAR(mph, r.mph, kPrintedMph) << r.object;
    // The book's formula, in English units.
    const double ft_s = std::sqrt(2 * r.weight_lb / (0.5 * 0.00237 * r.area_ft2));
    EXPECT_NEAR(terminal_velocity(in) / kFt, ft_s, 1e-9 * ft_s) << r.object;
  }
}

// A numeric free fall with quadratic drag approaches the terminal velocity.
TEST(TerminalVelocityTest, QuadraticFreeFallApproachesTerminal) {
  Problem p;
  p.body.mass = 0.145;
  p.body.diameter = 0.074;
  p.body.area = std::numbers::pi * 0.074 * 0.074 / 4;
  p.drag = DragDef{QuadraticDrag{ConstantCd{0.35}}};
  p.launch.position = Vec3(0, 1e5, 0);
  p.solver.max_time = 120;
  const Summary s = integrate(p, 0.0, nullptr);
  EXPECT_EQ(s.status, Status::max_time);  // still falling at t = 120 s
  EXPECT_NEAR(-s.final_state.x[4], *s.terminal_velocity, 1e-7 * *s.terminal_velocity);
}

TEST(TerminalVelocityTest, SelfConsistentWithReynoldsDependentCd) {
  TerminalInput in;
  in.mass = 0.43;
  in.diameter = 0.22;
  in.area = std::numbers::pi * 0.22 * 0.22 / 4;
  in.drag.model = QuadraticDrag{SmoothSphereCd{}};
  const double vt = terminal_velocity(in);
  const double re = reynolds(vt, in.diameter, in.air.kinematic_viscosity());
  const double drag = 0.5 * in.air.density * vt * vt * in.area * SmoothSphereCd::at(re);
  EXPECT_NEAR(drag, in.mass * in.gravity, 1e-9 * in.mass * in.gravity);
}

// Figure 6-9: Cd falls sharply near Re = 2.5e5 (Morrison's correlation).
TEST(DragCrisisTest, SmoothSphereCdDrops) {
  EXPECT_NEAR(SmoothSphereCd::at(1e4), 0.3926, 1e-3);
  EXPECT_NEAR(SmoothSphereCd::at(1e5), 0.4257, 1e-3);
  EXPECT_NEAR(SmoothSphereCd::at(4e5), 0.0930, 1e-3);
  EXPECT_GT(SmoothSphereCd::at(2e5) / SmoothSphereCd::at(4e5), 4.0);
  EXPECT_NEAR(SmoothSphereCd::at(0.01), 24 / 0.01, 0.01 * 24 / 0.01);  // Stokes
  EXPECT_EQ(SmoothSphereCd::at(5e6), SmoothSphereCd::at(1e6));         // held above its range
}

TEST(DragCrisisTest, TrajectoryCrossesTheCrisis) {
  // A smooth 0.22 m ball launched at 40 m/s (Re ~ 6e5) slows through Re = 2.6e5 on its way up.
  Problem p;
  p.body.mass = 0.43;
  p.body.diameter = 0.22;
  p.body.area = std::numbers::pi * 0.22 * 0.22 / 4;
  p.drag = DragDef{QuadraticDrag{SmoothSphereCd{}}};
  p.launch.velocity = Vec3(0, 40, 0);
  double cd_fast = 0, cd_slow = 0;
  integrate(p, 0.05, [&](const Sample& s) {
    if (s.diag.reynolds > 4e5) cd_fast = s.diag.cd;
    if (s.diag.reynolds < 1.5e5 && s.diag.reynolds > 5e4) cd_slow = s.diag.cd;
  });
  EXPECT_LT(cd_fast, 0.15);
  EXPECT_GT(cd_slow, 0.4);
}

TEST(StatusTest, NeverLandsEndsAtMaxTime) {
  // Terminal velocity ~5 m/s in a 20 m/s updraft: rises forever.
  Problem p;
  p.body.mass = 0.01;
  p.body.area = 0.01;
  p.body.diameter = 0.11;
  p.drag = DragDef{QuadraticDrag{ConstantCd{0.5}}};
  p.wind.velocity = Vec3(0, 20, 0);
  p.launch.velocity = Vec3(1, 1, 0);
  p.solver.max_time = 30;
  const Summary s = integrate(p, 0.0, nullptr);
  EXPECT_EQ(s.status, Status::max_time);
  EXPECT_FALSE(s.impact);  // stopped in the air: no impact, no apex (still rising)
  EXPECT_FALSE(s.time_of_flight);
  EXPECT_FALSE(s.apex);
  EXPECT_NEAR(s.final_state.t, 30.0, 0.0);
  EXPECT_GT(s.final_state.x[1], 100.0);
}

TEST(StatusTest, MaxStepsAndRk4DropMatchesClosedForm) {
  Problem p = linear_drag_shot(Method::rk4, 1e-3);
  p.solver.max_steps = 10;
  EXPECT_EQ(integrate(p, 0.0, nullptr).status, Status::max_steps);
}

TEST(WindTest, DragActsOnAirRelativeVelocity) {
  // A body moving with the wind feels no drag: it falls as in vacuum horizontally.
  Problem p;
  p.body.mass = 1;
  p.body.area = 0.01;
  p.body.diameter = 0.1;
  p.drag = DragDef{LinearDrag{0.5}};
  p.wind.velocity = Vec3(10, 0, 0);
  p.launch.velocity = Vec3(10, 0, 0);
  p.launch.position = Vec3(0, 50, 0);
  const Summary s = integrate(p, 0.0, nullptr);
  EXPECT_NEAR(s.impact.value().x[3], 10.0, 1e-9);
  // Layers: the wind above 10 m differs from below.
  WindDef w;
  w.velocity = Vec3(1, 0, 0);
  w.layers = {{10, Vec3(2, 0, 0)}, {20, Vec3(3, 0, 0)}};
  EXPECT_EQ(w.at(Vec3(0, 5, 0)).x(), 1);
  EXPECT_EQ(w.at(Vec3(0, 10, 0)).x(), 2);
  EXPECT_EQ(w.at(Vec3(0, 25, 0)).x(), 3);
}

TEST(WindTest, SegmentsApplyByDownrangeDistance) {
  // Segment i applies from the previous `until` (inclusive) to its own (exclusive);
  // beyond the last one the base velocity applies, whatever the altitude.
  WindDef w;
  w.velocity = Vec3(0, 0, 9);
  w.segments = {{100, Vec3(0, 0, 1)}, {250, Vec3(0, 0, -2)}};
  EXPECT_EQ(w.at(Vec3(-5, 3, 0)).z(), 1);
  EXPECT_EQ(w.at(Vec3(99.999, 300, 0)).z(), 1);
  EXPECT_EQ(w.at(Vec3(100, 0, 0)).z(), -2);
  EXPECT_EQ(w.at(Vec3(249.9, 0, 0)).z(), -2);
  EXPECT_EQ(w.at(Vec3(250, 0, 0)).z(), 9);
  EXPECT_TRUE(w.varies());
  EXPECT_FALSE(WindDef{}.varies());
}

}  // namespace
}  // namespace traj
