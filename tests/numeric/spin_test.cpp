// Spin in flight: symmetry of a tilted axis, backspin vs topspin, and the
// Magnus force doing no work.
#include <gtest/gtest.h>

#include "lift_models.hpp"

#include <cmath>
#include <numbers>

#include "force_model.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kMirrorAbs = 1e-8;  // m, |x1 - x2| and |z1 + z2| for mirrored axes
constexpr double kSpeedRel = 1e-8;   // relative, impact speed vs launch speed without drag

// A golf ball at 55 m/s and 12 deg with 3000 rpm about `axis` (+z is backspin).
Problem golf(LiftModel model, double rpm, Vec3 axis, bool drag = true) {
  Problem p;
  p.body.mass = 0.0459;
  p.body.diameter = 0.04267;
  p.body.area = kPi * p.body.diameter * p.body.diameter / 4;
  p.body.length = 0.04267;  // only read by kutta_cylinder
  const double a = 12.0 * kPi / 180;
  p.launch.velocity = 55.0 * Vec3(std::cos(a), std::sin(a), 0.0);
  if (drag) p.drag = DragDef{QuadraticDrag{ConstantCd{0.25}}};
  SpinDef s;
  s.rate = rpm * 2 * kPi / 60;
  s.axis = axis.normalized();
  s.model = model;
  p.spin = s;
  return p;
}

Summary run(const Problem& p) { return solve(p, SolveOptions{}, nullptr); }

class SpinFlightTest : public ::testing::TestWithParam<int> {};

using test::model_of;

TEST_P(SpinFlightTest, MirroredTiltGivesMirroredDrift) {
  const double t = 25.0 * kPi / 180;
  const Summary a = run(golf(model_of(GetParam()), 3000, Vec3(0, -std::sin(t), std::cos(t))));
  const Summary b = run(golf(model_of(GetParam()), 3000, Vec3(0, std::sin(t), std::cos(t))));
  ASSERT_EQ(a.status, Status::impact);
  ASSERT_EQ(b.status, Status::impact);
  // Axis tipped down on the right (-y) pushes the ball right (+z): a slice.
  EXPECT_GT(a.impact.value().x[2], 1.0);
  EXPECT_NEAR(a.impact.value().x[2], -b.impact.value().x[2], kMirrorAbs);
  EXPECT_NEAR(a.impact.value().x[0], b.impact.value().x[0], kMirrorAbs);
  EXPECT_NEAR(a.time_of_flight.value(), b.time_of_flight.value(), kMirrorAbs);
}

TEST_P(SpinFlightTest, BackspinLengthensTopspinShortens) {
  const Summary back = run(golf(model_of(GetParam()), 3000, Vec3::UnitZ()));
  const Summary none = run(golf(model_of(GetParam()), 0, Vec3::UnitZ()));
  const Summary top = run(golf(model_of(GetParam()), -3000, Vec3::UnitZ()));
  // Where each run ended: kutta_cylinder's backspin glides on past the 60 s max_time (no impact).
  const auto carry = [](const Summary& s) { return std::hypot(s.final_state.x[0], s.final_state.x[2]); };
  EXPECT_GT(carry(back), carry(none) + 1.0);
  EXPECT_LT(carry(top), carry(none) - 1.0);
  EXPECT_GT(back.apex.value().x[1], none.apex.value().x[1]);
  EXPECT_LT(top.apex.value().x[1], none.apex.value().x[1]);
  EXPECT_NEAR(back.final_state.x[2], 0.0, kMirrorAbs);  // no drift without a tilt
}

TEST_P(SpinFlightTest, MagnusDoesNoWorkWithoutDrag) {
  // Lift is perpendicular to the velocity: the same-level impact speed equals
  // the launch speed (as in the book's Figure 6-13 sample, which has no drag).
  Problem p = golf(model_of(GetParam()), 2000, Vec3(0.2, -0.3, 1.0), false);
  const Summary s = run(p);
  ASSERT_EQ(s.status, Status::impact);
  EXPECT_NEAR(velocity(s.impact.value().x).norm(), 55.0, 55.0 * kSpeedRel);
}

INSTANTIATE_TEST_SUITE_P(Models, SpinFlightTest, ::testing::Range(0, 6),
                         [](const auto& info) { return std::string(lift_model_name(model_of(info.param))); });

TEST(SpinFlightTest, DecayReducesTheLiftGain) {
  const Problem steady = golf(SawickiLift{}, 3000, Vec3::UnitZ());
  Problem decaying = golf(SawickiLift{}, 3000, Vec3::UnitZ());  // built, not copied (g++ 12 -Wmaybe-uninitialized)
  decaying.spin->decay_time = 2.0;
  const Summary none = run(golf(SawickiLift{}, 0, Vec3::UnitZ()));
  const double r_decay = run(decaying).range.value();
  EXPECT_LT(r_decay, run(steady).range.value() - 1.0);
  EXPECT_GT(r_decay, none.range.value() + 1.0);
}

}  // namespace
}  // namespace traj
