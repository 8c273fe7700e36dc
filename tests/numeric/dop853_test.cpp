// DOP853 against closed forms: its order of accuracy with fixed steps, its
// tolerance on vacuum and linear-drag flight, its dense output between steps,
// and the apex and impact events located on that dense output.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "events.hpp"
#include "integrators/dop853.hpp"
#include "integrators/dopri5.hpp"
#include "traj/solve.hpp"
#include "traj/vacuum.hpp"

namespace traj {
namespace {

constexpr double kG = 9.8;  // m/s^2

// Linear drag F = -k v (no wind), launch from (0, y0) with (vx0, vy0).
struct LinearDragFlight {
  double m = 2.0;    // kg
  double k = 0.8;    // kg/s
  double vx0 = 40.0, vy0 = 30.0, y0 = 0.0;  // m/s, m

  double tau() const { return m / k; }  // s
  double decay(double t) const { return std::exp(-t / tau()); }
  double x(double t) const { return tau() * vx0 * (1.0 - decay(t)); }
  double y(double t) const {
    return y0 + tau() * (vy0 + m * kG / k) * (1.0 - decay(t)) - (m * kG / k) * t;
  }
  double vx(double t) const { return vx0 * decay(t); }
  double vy(double t) const { return (1.0 / k) * decay(t) * (k * vy0 + m * kG) - m * kG / k; }
  double apex_time() const { return tau() * std::log1p(k * vy0 / (m * kG)); }
  // Impact on y = 0 by Brent's method on the closed form itself.
  double impact_time() const {
    auto g = [&](double t) { return y(t); };
    const double a = apex_time(), b = 100.0;
    return brent_root(g, a, b, g(a), g(b), 1e-15);
  }

  StateVec state(double t) const { return make_state(Vec3(x(t), y(t), 0), Vec3(vx(t), vy(t), 0), m); }

  Problem problem(double tol) const {
    Problem p;
    p.gravity = kG;
    p.body.mass = m;
    p.launch.position = Vec3(0, y0, 0);
    p.launch.velocity = Vec3(vx0, vy0, 0);
    p.drag = DragDef{LinearDrag{k}};
    p.solver.method = Method::dop853;
    p.solver.rtol = tol;
    p.solver.atol = tol;
    return p;
  }

  // dx/dt of the same flight, for driving a stepper directly.
  StateVec operator()(double, const StateVec& s) const {
    StateVec d;
    d << s[3], s[4], s[5], -(k / m) * s[3], -(k / m) * s[4] - kG, -(k / m) * s[5], 0.0, 0.0;
    return d;
  }
};

// Largest position/velocity error after n fixed DOP853 steps over [0, T].
double fixed_step_error(const LinearDragFlight& f, double T, int n) {
  Dop853 stepper;
  const StepControl ctl = Dop853::control(1.0, 1.0);  // only the solution matters here
  const double h = T / n;
  StateVec x = f.state(0.0), k1 = f(0.0, x), x1, k13;
  for (int i = 0; i < n; ++i) {
    stepper.attempt(f, i * h, x, k1, h, x1, k13, ctl);
    x = x1;
    k1 = k13;
  }
  return (x - f.state(T)).cwiseAbs().maxCoeff();
}

TEST(Dop853Test, GlobalErrorFallsAsEighthPowerOfStep) {
  // Halving h divides the global error by 2^8 = 256 for an 8th-order method.
  constexpr double kMinOrder = 7.6, kMaxOrder = 8.6;  // observed order bounds (dimensionless)
  const LinearDragFlight f;
  const double T = 6.0;  // s, 2.4 time constants
  const double e1 = fixed_step_error(f, T, 3), e2 = fixed_step_error(f, T, 6), e3 = fixed_step_error(f, T, 12);
  ASSERT_GT(e3, 1e-13) << "errors must stay above round-off for the ratio to mean anything";
  const double p12 = std::log2(e1 / e2), p23 = std::log2(e2 / e3);
  EXPECT_GT(p12, kMinOrder);
  EXPECT_LT(p12, kMaxOrder);
  EXPECT_GT(p23, kMinOrder);
  EXPECT_LT(p23, kMaxOrder);
}

TEST(Dop853Test, DenseOutputIsSeventhOrder) {
  // The continuous extension's error at mid-step falls by ~2^8 when h halves
  // (local error of order 7 + 1).
  constexpr double kMinOrder = 7.0, kMaxOrder = 9.0;  // dimensionless
  const LinearDragFlight f;
  auto mid_error = [&](double h) {
    Dop853 stepper;
    const StepControl ctl = Dop853::control(1.0, 1.0);
    const StateVec x = f.state(0.0);
    StateVec x1, k13;
    stepper.attempt(f, 0.0, x, f(0.0, x), h, x1, k13, ctl);
    DenseSegment d;
    stepper.dense(f, 0.0, h, x, x1, d);
    double worst = 0.0;
    for (double th : {0.1, 0.3, 0.5, 0.7, 0.9})
      worst = std::max(worst, (d.at(th * h) - f.state(th * h)).cwiseAbs().maxCoeff());
    return worst;
  };
  const double e1 = mid_error(4.0), e2 = mid_error(2.0);
  ASSERT_GT(e2, 1e-13);
  const double p = std::log2(e1 / e2);
  EXPECT_GT(p, kMinOrder);
  EXPECT_LT(p, kMaxOrder);
}

TEST(Dop853Test, DenseOutputMatchesStepEnds) {
  constexpr double kEndTol = 1e-12;  // m and m/s, dense output at theta = 0 and 1
  const LinearDragFlight f;
  Dop853 stepper;
  const StepControl ctl = Dop853::control(1e-9, 1e-9);
  const StateVec x = f.state(0.0);
  StateVec x1, k13;
  const double h = 0.7;
  stepper.attempt(f, 0.0, x, f(0.0, x), h, x1, k13, ctl);
  DenseSegment d;
  stepper.dense(f, 0.0, h, x, x1, d);
  EXPECT_EQ(d.n, 8);
  EXPECT_LT((d.at(0.0) - x).cwiseAbs().maxCoeff(), kEndTol);
  EXPECT_LT((d.at(h) - x1).cwiseAbs().maxCoeff(), kEndTol);
  EXPECT_NEAR(d.at(0.5 * h, 1), d.at(0.5 * h)[1], kEndTol);
}

TEST(Dop853Test, ErrorEstimateShrinksWithStep) {
  // The scaled error norm of one step from the launch point: order 8 local
  // error (h^9) over a 5th-order estimate, so at least h^6 for small h.
  const LinearDragFlight f;
  const StepControl ctl = Dop853::control(1e-9, 1e-9);
  auto err = [&](double h) {
    Dop853 stepper;
    const StateVec x = f.state(0.0);
    StateVec x1, k13;
    return stepper.attempt(f, 0.0, x, f(0.0, x), h, x1, k13, ctl);
  };
  const double e1 = err(1.0), e2 = err(0.5);
  EXPECT_GT(e1, 0.0);
  EXPECT_GT(std::log2(e1 / e2), 6.0);
}

TEST(Dop853Test, LinearDragMeetsToleranceAndEventsMatchClosedForm) {
  constexpr double kTol = 1e-10;       // solver rtol = atol
  constexpr double kPosTol = 1e-7;     // m, positions at the events
  constexpr double kTimeTol = 1e-9;    // s, event times
  for (double y0 : {0.0, 25.0}) {
    SCOPED_TRACE(y0);
    LinearDragFlight f;
    f.y0 = y0;
    const Summary s = integrate(f.problem(kTol), 0.0, nullptr);
    ASSERT_EQ(s.status, Status::impact);
    const double ta = f.apex_time(), ti = f.impact_time();
    EXPECT_NEAR(s.apex.value().t, ta, kTimeTol);
    EXPECT_NEAR(s.apex.value().x[1], f.y(ta), kPosTol);
    EXPECT_NEAR(s.time_of_flight.value(), ti, kTimeTol);
    EXPECT_NEAR(s.range.value(), f.x(ti), kPosTol);
    EXPECT_NEAR(s.impact.value().x[4], f.vy(ti), kPosTol);
    EXPECT_GT(s.steps, 0);
  }
}

TEST(Dop853Test, DenseSamplesMatchClosedFormBetweenSteps) {
  constexpr double kTol = 1e-10;      // solver rtol = atol
  constexpr double kSampleTol = 1e-7; // m and m/s at the sample times
  const LinearDragFlight f;
  std::vector<Sample> rows;
  const Summary s = integrate(f.problem(kTol), 0.01, [&](const Sample& r) { rows.push_back(r); });
  ASSERT_EQ(s.status, Status::impact);
  ASSERT_GT(rows.size(), 10u * static_cast<std::size_t>(s.steps)) << "samples must fall inside steps";
  double worst = 0.0;
  for (const Sample& r : rows) worst = std::max(worst, (r.x - f.state(r.t)).head<6>().cwiseAbs().maxCoeff());
  EXPECT_LT(worst, kSampleTol);
}

TEST(Dop853Test, SamplingDoesNotChangeTheSteps) {
  // The dense output is built only on demand; asking for samples must not
  // change the steps taken, only add the dense evaluations.
  const LinearDragFlight f;
  for (Method m : {Method::dop853, Method::dopri5}) {
    SCOPED_TRACE(static_cast<int>(m));
    Problem p = f.problem(1e-9);
    p.solver.method = m;
    const Summary bare = integrate(p, 0.0, nullptr);
    const Summary sampled = integrate(p, 0.05, [](const Sample&) {});
    EXPECT_EQ(bare.steps, sampled.steps);
    EXPECT_EQ(bare.range.value(), sampled.range.value());
    EXPECT_EQ(bare.time_of_flight.value(), sampled.time_of_flight.value());
    EXPECT_EQ(bare.apex.value().t, sampled.apex.value().t);
    if (m == Method::dop853) {
      EXPECT_GT(sampled.rhs_evals, bare.rhs_evals);
      EXPECT_EQ((sampled.rhs_evals - bare.rhs_evals) % Dop853::kDenseEvals, 0);
    } else {
      EXPECT_EQ(sampled.rhs_evals, bare.rhs_evals);  // dopri5's dense output reuses its stages
    }
  }
}

TEST(Dop853Test, VacuumAgreesWithClosedForm) {
  constexpr double kAgreeRel = 1e-10;  // relative, at rtol = atol = 1e-12
  for (double y0 : {0.0, 50.0}) {
    SCOPED_TRACE(y0);
    Problem p;
    p.launch.position = Vec3(0, y0, 0);
    p.launch.velocity = Vec3(30.0, 40.0, 5.0);
    p.solver.method = Method::dop853;
    p.solver.rtol = 1e-12;
    p.solver.atol = 1e-12;
    const Summary a = solve(p, {}, nullptr);
    p.solver.force_numeric = true;
    const Summary n = solve(p, {}, nullptr);
    ASSERT_EQ(n.solver, SolverKind::numeric);
    ASSERT_EQ(n.status, Status::impact);
    EXPECT_NEAR(n.time_of_flight.value(), a.time_of_flight.value(), kAgreeRel * a.time_of_flight.value());
    EXPECT_NEAR(n.range.value(), a.range.value(), kAgreeRel * a.range.value());
    EXPECT_NEAR(n.apex.value().t, a.apex.value().t, kAgreeRel * a.apex.value().t);
    EXPECT_NEAR(n.apex.value().x[1], a.apex.value().x[1], kAgreeRel * a.apex.value().x[1]);
  }
}

TEST(Dop853Test, FewerEvaluationsThanDopri5AtTightTolerance) {
  // The reason the method exists: at rtol 1e-10 on a smooth flight it needs
  // fewer right-hand side evaluations than dopri5 for the same answer.
  constexpr double kRangeTol = 1e-6;  // m
  const LinearDragFlight f;
  Problem p = f.problem(1e-10);
  const Summary d8 = integrate(p, 0.0, nullptr);
  p.solver.method = Method::dopri5;
  const Summary d5 = integrate(p, 0.0, nullptr);
  EXPECT_LT(d8.rhs_evals, d5.rhs_evals);
  EXPECT_NEAR(d8.range.value(), d5.range.value(), kRangeTol);
}

TEST(Dop853Test, GolfBallAgreesWithDopri5AndMeetsTolerance) {
  // The benchmark's golf ball (quadratic drag, crosswind): no closed form, so
  // the two methods at 1e-13 check each other, and 1e-9 must land within a
  // few rtol * range of them.
  constexpr double kMethodsAgree = 2e-9;  // m, dop853 vs dopri5 at rtol 1e-13
  constexpr double kAtTol = 1e-7;         // m, dop853 at rtol 1e-9 vs the reference (rtol * range = 1.3e-7)
  auto golf = [](Method m, double tol) {
    Problem p;
    p.body.mass = 0.0459;
    p.body.diameter = 0.0427;
    p.body.area = std::numbers::pi * 0.0427 * 0.0427 / 4;
    const double a = 12.0 * std::numbers::pi / 180;
    p.launch.velocity = 70.0 * Vec3(std::cos(a), std::sin(a), 0);
    p.drag = DragDef{QuadraticDrag{ConstantCd{0.25}}};
    p.wind.velocity = Vec3(0, 0, 3);
    p.solver.method = m;
    p.solver.rtol = tol;
    p.solver.atol = tol;
    return integrate(p, 0.0, nullptr);
  };
  const Summary ref8 = golf(Method::dop853, 1e-13), ref5 = golf(Method::dopri5, 1e-13);
  EXPECT_NEAR(ref8.range.value(), ref5.range.value(), kMethodsAgree);
  EXPECT_NEAR(ref8.time_of_flight.value(), ref5.time_of_flight.value(), kMethodsAgree);
  const Summary s = golf(Method::dop853, 1e-9);
  EXPECT_NEAR(s.range.value(), ref8.range.value(), kAtTol);
  EXPECT_LT(s.rhs_evals, golf(Method::dopri5, 1e-9).rhs_evals);
}

}  // namespace
}  // namespace traj
