// The right-hand side's fast path for plain drag (constant air, no wind
// layers, linear or constant-Cd drag) against the general pass over the
// force models, which a wind layer that is never reached forces.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "force_model.hpp"

namespace traj {
namespace {

constexpr double kRelTol = 1e-14;  // dimensionless: the same formula, up to rounding

Problem plain(const DragDef& drag) {
  Problem p;
  p.body.mass = 0.0459;
  p.body.diameter = 0.0427;
  p.body.area = std::numbers::pi * 0.0427 * 0.0427 / 4;
  p.drag = drag;
  p.wind.velocity = Vec3(1.0, -0.5, 3.0);
  return p;
}

void expect_same_rhs(const Problem& fast) {
  Problem general = fast;
  general.wind.layers.push_back(WindLayer{1e9, Vec3(50, 0, 0)});  // above anything below: same wind
  const System a(fast), b(general);
  for (const StateVec& x : {make_state(Vec3(0, 0, 0), Vec3(70, 15, 0), 0.0459),
                            make_state(Vec3(30, 8, -2), Vec3(-5, -20, 4), 0.0459),
                            make_state(Vec3(0, 1, 0), Vec3(1, -0.5, 3), 0.0459)}) {
    const StateVec fa = a(0.5, x), fb = b(0.5, x);
    for (int i = 0; i < kStateDim; ++i) {
      EXPECT_NEAR(fa[i], fb[i], kRelTol * (1.0 + std::fabs(fb[i]))) << "component " << i;
    }
    EXPECT_EQ(fa[7], 0.0);
  }
}

TEST(SystemTest, ConstantCdFastPathMatchesGeneralPass) {
  expect_same_rhs(plain(DragDef{QuadraticDrag{ConstantCd{0.25}}}));
}

TEST(SystemTest, LinearDragFastPathMatchesGeneralPass) {
  expect_same_rhs(plain(DragDef{LinearDrag{0.01}}));
}

TEST(SystemTest, ConstantClLiftFastPathMatchesGeneralPass) {
  for (double rate : {300.0, -300.0}) {
    Problem p = plain(DragDef{QuadraticDrag{ConstantCd{0.25}}});
    SpinDef spin;
    spin.rate = rate;
    spin.axis = Vec3(0.2, 0.1, 1.0).normalized();
    spin.model = ConstantCl{0.15};
    p.spin = spin;
    expect_same_rhs(p);
  }
}

TEST(SystemTest, ConstantCdDragFormula) {
  // a = -(1/2 rho A Cd / m) |v - w| (v - w) - g y
  const Problem p = plain(DragDef{QuadraticDrag{ConstantCd{0.25}}});
  const StateVec x = make_state(Vec3(0, 0, 0), Vec3(70, 15, 0), p.body.mass);
  const Vec3 u = Vec3(70, 15, 0) - p.wind.velocity;
  const double c = 0.5 * p.atmosphere.constant.density * p.body.area * 0.25 / p.body.mass;
  const Vec3 a = -c * u.norm() * u - Vec3(0, p.gravity, 0);
  const StateVec f = System(p)(0.0, x);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f[i], x[3 + i], 0.0);
    EXPECT_NEAR(f[3 + i], a[i], kRelTol * a.norm());
  }
  EXPECT_EQ(f[6], 0.0);
}

}  // namespace
}  // namespace traj
