// Magnus force models: direction, magnitude against hand-computed values,
// the published C_L(S) fits, spin decay, and the scenario's spin block.
#include <gtest/gtest.h>

#include "lift_models.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "force_model.hpp"
#include "traj/io/error.hpp"
#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kForceRel = 1e-12;  // relative, force vs the hand-computed value
constexpr double kCoeffAbs = 1e-12;  // dimensionless, C_L / C_D vs the fit evaluated by hand
constexpr double kOrthoAbs = 1e-12;  // N*m/s, |F . v| for a perpendicular force
constexpr double kRateRel = 1e-12;   // relative, rad/s from rpm / rps

Problem ball(LiftModel model, double rate, Vec3 axis = Vec3::UnitZ(), double radius = 0.05) {
  Problem p;
  p.body.mass = 0.145;
  p.body.diameter = 2.0 * radius;
  p.body.area = kPi * radius * radius;
  SpinDef s;
  s.rate = rate;
  s.axis = axis.normalized();
  s.model = model;
  p.spin = s;
  return p;
}

ForceInputs flow(Vec3 v_rel, double rho = 1.225, double t = 0.0) {
  ForceInputs in{};
  in.t = t;
  in.r = Vec3::Zero();
  in.v = v_rel;
  in.v_rel = v_rel;
  in.speed_rel = v_rel.norm();
  in.mass = 0.145;
  in.air.density = rho;
  return in;
}

Vec3 force(const Problem& p, const ForceInputs& in, Diagnostics* d = nullptr) {
  ForceSum sum;
  MagnusForce(p).apply(in, sum, d);
  return sum.force + sum.drag;  // the model's own C_D adds to the drag (scaled by drag.cd_scale in the System)
}

TEST(MagnusTest, KuttaSphereMatchesBookFormula) {
  // The book's F_L = (2 pi^2 rho v r^4 omega) / (2 r), r = 0.05 m, rho = 1.225,
  // omega = 100 rad/s, v = 30 m/s: pi^2 * 1.225 * 0.05^3 * 100 * 30 = 4.533849521750425 N.
  const Problem p = ball(KuttaSphereLift{}, 100.0);
  const Vec3 f = force(p, flow(Vec3(30, 0, 0)));
  EXPECT_NEAR(f.y(), 4.533849521750425, 4.533849521750425 * kForceRel);
  EXPECT_NEAR(f.x(), 0.0, kOrthoAbs);
  EXPECT_NEAR(f.z(), 0.0, kOrthoAbs);
  // The book's formula, as printed, against the implementation (not the sample
  // program's PI * RHO * RHO * r^3 * omega).
  const double r = 0.05, rho = 1.225, v = 30.0, w = 100.0;
  EXPECT_NEAR(f.y(), 2 * kPi * kPi * rho * v * std::pow(r, 4) * w / (2 * r), 4.53 * kForceRel);
}

TEST(MagnusTest, KuttaCylinderMatchesBookFormula) {
  // F_L = 2 pi rho L v r^2 omega: L = 0.3 m, r = 0.025 m, rho = 1.2, v = 8 m/s,
  // omega = 10 rps = 20 pi rad/s: 0.7106115168784339 N.
  Problem p = ball(KuttaCylinderLift{}, 20.0 * kPi, Vec3::UnitZ(), 0.025);
  p.body.length = 0.3;
  const Vec3 f = force(p, flow(Vec3(8, 0, 0), 1.2));
  EXPECT_NEAR(f.y(), 0.7106115168784339, 0.7106115168784339 * kForceRel);
  EXPECT_NEAR(f.x(), 0.0, kOrthoAbs);
  EXPECT_NEAR(f.z(), 0.0, kOrthoAbs);
}

TEST(MagnusTest, ConstantClLift) {
  // 1/2 rho v^2 A C_L = 0.5 * 1.225 * 30^2 * pi 0.05^2 * 0.25 = 1.0823768439321086 N.
  const Problem p = ball(ConstantCl{0.25}, 100.0);
  Diagnostics d;
  const Vec3 f = force(p, flow(Vec3(30, 0, 0)), &d);
  EXPECT_NEAR(f.y(), 1.0823768439321086, 1.0823768439321086 * kForceRel);
  EXPECT_NEAR(d.cl, 0.25, kCoeffAbs);
  EXPECT_NEAR(d.spin, 100.0, 0.0);
}

TEST(MagnusTest, PublishedFitsAtHandValues) {
  // Nathan at S = 0.2: 1.120*0.2/(0.583+2.333*0.2); C_D at 2500 rpm: 0.3008 + 0.0292*2.5.
  EXPECT_NEAR(lift_coefficient(NathanLift{}, 0.2), 0.2134146341463415, kCoeffAbs);
  EXPECT_NEAR(spin_drag_coefficient(NathanLift{}, 0.2, 2500.0 * 2 * kPi / 60), 0.3738, kCoeffAbs);
  // Sawicki: 1.5 S below 0.1, 0.09 + 0.6 S above; continuous at 0.1 (0.15).
  EXPECT_NEAR(lift_coefficient(SawickiLift{}, 0.05), 0.075, kCoeffAbs);
  EXPECT_NEAR(lift_coefficient(SawickiLift{}, 0.2), 0.21, kCoeffAbs);
  EXPECT_NEAR(lift_coefficient(SawickiLift{}, 0.1 - 1e-12), lift_coefficient(SawickiLift{}, 0.1), 1e-11);
  // Ferguson at S = 0.2.
  EXPECT_NEAR(lift_coefficient(FergusonLift{}, 0.2), 0.24506, kCoeffAbs);
  EXPECT_NEAR(spin_drag_coefficient(FergusonLift{}, 0.2, 0.0), 0.283104, kCoeffAbs);
  // Held above S = 0.5.
  EXPECT_EQ(lift_coefficient(FergusonLift{}, 2.0), lift_coefficient(FergusonLift{}, 0.5));
  EXPECT_TRUE(lift_model_has_cd(NathanLift{}));
  EXPECT_TRUE(lift_model_has_cd(FergusonLift{}));
  EXPECT_FALSE(lift_model_has_cd(SawickiLift{}));
}

TEST(MagnusTest, SpinFactorInModelForce) {
  // r = 0.05, omega = 80, v = 20: S = 0.2; force = q A C_L(0.2).
  const Problem p = ball(SawickiLift{}, 80.0);
  const Vec3 f = force(p, flow(Vec3(20, 0, 0)));
  const double q_a = 0.5 * 1.225 * 400 * kPi * 0.0025;
  EXPECT_NEAR(f.y(), q_a * 0.21, q_a * 0.21 * kForceRel);
  EXPECT_NEAR(spin_factor(0.05, -80.0, 20.0), 0.2, kCoeffAbs);
  EXPECT_EQ(spin_factor(0.05, 0.0, 0.0), 0.0);
}

class MagnusModelTest : public ::testing::TestWithParam<int> {};

using test::model_of;

TEST_P(MagnusModelTest, PerpendicularToFlowAndAxis) {
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  Problem p = ball(model_of(GetParam()), 150.0, axis);
  p.body.length = 0.2;
  const Vec3 v(25, 7, -4);
  const Vec3 f = force(p, flow(v));
  ASSERT_GT(f.norm(), 1e-3) << lift_model_name(p.spin->model);
  EXPECT_NEAR(f.dot(v) / v.norm(), 0.0, kOrthoAbs);
  EXPECT_NEAR(f.dot(axis), 0.0, kOrthoAbs);
  // Along omega x v, and reversed with the spin.
  EXPECT_GT(f.dot(axis.cross(v)), 0.0);
  p.spin->rate = -150.0;
  EXPECT_LT(force(p, flow(v)).dot(axis.cross(v)), 0.0);
}

TEST_P(MagnusModelTest, ZeroWhenAxisAlongFlow) {
  Problem p = ball(model_of(GetParam()), 150.0, Vec3(1, 0, 0));
  p.body.length = 0.2;
  EXPECT_EQ(force(p, flow(Vec3(30, 0, 0))).norm(), 0.0);
  EXPECT_EQ(force(p, flow(Vec3(-30, 0, 0))).norm(), 0.0);
}

TEST_P(MagnusModelTest, ScalesWithSineOfAxisAngle) {
  // Axis 30 deg off the flow direction: half the lift of a perpendicular axis.
  Problem perp = ball(model_of(GetParam()), 150.0, Vec3::UnitZ());
  perp.body.length = 0.2;
  Problem tilted = perp;
  tilted.spin->axis = Vec3(std::cos(kPi / 6), 0, std::sin(kPi / 6));
  const Vec3 v(30, 0, 0);
  const double f0 = force(perp, flow(v)).norm();
  EXPECT_NEAR(force(tilted, flow(v)).norm(), 0.5 * f0, f0 * 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Models, MagnusModelTest, ::testing::Range(0, 6), [](const auto& info) {
  return std::string(lift_model_name(model_of(info.param)));
});

TEST(MagnusTest, ModelWithCdFitOwnsTheDrag) {
  Problem p = ball(NathanLift{}, 2500.0 * 2 * kPi / 60);
  p.drag = DragDef{QuadraticDrag{ConstantCd{0.5}}};
  ASSERT_TRUE(magnus_owns_drag(p));
  Diagnostics d;
  const Vec3 v(40, 0, 0);
  const Vec3 f = force(p, flow(v), &d);
  const double q_a = 0.5 * 1.225 * 1600 * kPi * 0.0025;
  EXPECT_NEAR(d.cd, 0.3738, kCoeffAbs);
  EXPECT_NEAR(f.x(), -q_a * 0.3738, q_a * kForceRel);
  // The System leaves DragForce out: total horizontal force is the fit's drag only.
  const System sys(p);
  const StateVec dx = sys(0.0, make_state(Vec3::Zero(), v, p.body.mass), sys.launch_mode());
  EXPECT_NEAR(dx[3] * p.body.mass, -q_a * 0.3738, q_a * kForceRel);
  // Opting out keeps drag.cd.
  p.spin->use_model_cd = false;
  EXPECT_FALSE(magnus_owns_drag(p));
  const System sys2(p);
  const StateVec dx2 = sys2(0.0, make_state(Vec3::Zero(), v, p.body.mass), sys2.launch_mode());
  EXPECT_NEAR(dx2[3] * p.body.mass, -q_a * 0.5, q_a * kForceRel);
}

TEST(MagnusTest, SpinDecaysExponentially) {
  Problem p = ball(KuttaSphereLift{}, 100.0);
  p.spin->decay_time = 4.0;
  EXPECT_NEAR(spin_rate_at(*p.spin, 4.0), 100.0 / std::exp(1.0), 1e-12);
  Diagnostics d;
  const Vec3 f0 = force(p, flow(Vec3(30, 0, 0), 1.225, 0.0));
  const Vec3 f8 = force(p, flow(Vec3(30, 0, 0), 1.225, 8.0), &d);
  EXPECT_NEAR(d.spin, 100.0 * std::exp(-2.0), 1e-12);
  EXPECT_NEAR(f8.y(), f0.y() * std::exp(-2.0), f0.y() * kForceRel);
}

TEST(MagnusTest, SpinTurnsOffTheClosedForm) {
  Problem p = ball(KuttaSphereLift{}, 0.0);
  EXPECT_FALSE(closed_form_applies(p));
  p.spin.reset();
  EXPECT_TRUE(closed_form_applies(p));
}

io::Scenario parse(const std::string& spin_json) {
  const std::string text = R"({"body":{"mass":0.145,"diameter":0.074},"launch":{"speed":40,"angle":20},"spin":)" +
                           spin_json + "}";
  return io::parse_scenarios(text, io::SourceInfo{"test", ""}, {}).at(0);
}

TEST(MagnusTest, ScenarioSpinUnits) {
  EXPECT_NEAR(parse(R"({"rate":"3000 rpm","model":"kutta_sphere"})").problem.spin->rate, 100.0 * kPi, 100.0 * kPi * kRateRel);
  EXPECT_NEAR(parse(R"({"rate":"60 rps","model":"kutta_sphere"})").problem.spin->rate, 120.0 * kPi, 120.0 * kPi * kRateRel);
  EXPECT_EQ(parse(R"({"rate":-25,"model":"kutta_sphere"})").problem.spin->rate, -25.0);  // bare number: rad/s
  const io::Scenario s = parse(R"({"rate":10,"axis":[0,3,4],"model":"cl","cl":0.2})");
  EXPECT_NEAR(s.problem.spin->axis.y(), 0.6, 1e-15);
  EXPECT_NEAR(s.problem.spin->axis.z(), 0.8, 1e-15);
  EXPECT_EQ(std::get<ConstantCl>(s.problem.spin->model).cl, 0.2);
  EXPECT_THROW(parse(R"({"rate":1})"), io::InputError);  // spin.model is required
  EXPECT_NEAR(launch_spin_factor(parse(R"({"rate":400,"model":"sawicki"})").problem), 0.037 * 400 / 40, 1e-15);
}

// The core reports S at launch and the C_D model in its summary, so writers compute no physics.
TEST(MagnusTest, SummaryCarriesLaunchSpinFactorAndCdModel) {
  const io::Scenario s = parse(R"({"rate":400,"model":"sawicki"})");
  const Summary sum = solve(s.problem, {}, nullptr);
  ASSERT_TRUE(sum.launch_spin_factor);
  EXPECT_NEAR(*sum.launch_spin_factor, 0.037 * 400 / 40, 1e-15);
  EXPECT_FALSE(sum.cd_model);  // no drag: nothing replaces drag.cd
  io::Scenario n = parse(R"({"rate":400,"model":"nathan"})");
  n.problem.drag = DragDef{QuadraticDrag{ConstantCd{0.35}}};
  n.problem.body.area = 0.0043;
  const Summary sn = solve(n.problem, {}, nullptr);
  ASSERT_TRUE(sn.cd_model);
  EXPECT_EQ(*sn.cd_model, "nathan");
  EXPECT_FALSE(sn.terminal_velocity);  // C_D follows the spin: no single terminal speed
  n.problem.spin->use_model_cd = false;
  EXPECT_FALSE(solve(n.problem, {}, nullptr).cd_model);
  EXPECT_FALSE(solve(parse(R"({"rate":400,"model":"sawicki"})").problem, {}, nullptr).terminal_velocity);
  Problem plain = s.problem;
  plain.spin.reset();
  EXPECT_FALSE(solve(plain, {}, nullptr).launch_spin_factor);
}

TEST(MagnusTest, ScenarioRejectsBadSpin) {
  EXPECT_THROW(parse(R"({"rate":10,"axis":[0,0,0]})"), io::InputError);
  EXPECT_THROW(parse(R"({"rate":10,"model":"kutta_cylinder"})"), io::InputError);
  EXPECT_THROW(parse(R"({"rate":10,"model":"cl"})"), io::InputError);
  EXPECT_THROW(parse(R"({"rate":10,"cl":0.3})"), io::InputError);
  EXPECT_THROW(parse(R"({"rate":10,"decay_time":0})"), io::InputError);
  EXPECT_THROW(parse(R"({"rate":10,"use_model_cd":false})"), io::InputError);
  EXPECT_THROW(parse(R"({"axis":[0,0,1]})"), io::InputError);
}

}  // namespace
}  // namespace traj
