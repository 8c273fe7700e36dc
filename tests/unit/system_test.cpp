// The right-hand side's fast path for plain drag (constant air, no wind
// layers, linear or constant-Cd drag) against the general pass over the
// force models, which a wind layer that is never reached forces.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "force_model.hpp"

namespace traj {
namespace {

// dx/dt, and the diagnostics, in the flight's mode at launch.
StateVec at_launch(const Problem& p, double t, const StateVec& x) {
  const System sys(p);
  return sys(t, x, sys.launch_mode());
}
Diagnostics diagnostics_at_launch(const Problem& p, const StateVec& x) {
  const System sys(p);
  return sys.diagnostics(0.0, x, sys.launch_mode());
}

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
    const StateVec fa = a(0.5, x, a.launch_mode()), fb = b(0.5, x, b.launch_mode());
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
  const StateVec f = at_launch(p, 0.0, x);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f[i], x[3 + i], 0.0);
    EXPECT_NEAR(f[3 + i], a[i], kRelTol * a.norm());
  }
  EXPECT_EQ(f[6], 0.0);
}

// drag.cd_scale acts once, on the sum of the body's drag: every model's drag
// force (and its reported C_D) is s times the unscaled one, the recovery
// devices' drag is not scaled.
TEST(SystemTest, CdScaleMultipliesEveryModelsBodyDrag) {
  constexpr double kScale = 1.3;
  TableCd mach;
  mach.variable = CdVariable::mach;
  mach.x = {0.0, 0.5, 1.0, 2.0};
  mach.cd = {0.30, 0.32, 0.55, 0.40};
  mach.prepare();
  TableCd re = mach;
  re.variable = CdVariable::re;
  re.x = {3.0, 4.0, 5.0, 6.0};
  re.prepare();
  StandardDrag g;
  g.cd = mach;
  g.bc = 120.0;
  g.form_factor = 1.1;
  const Vec3 v(70, 15, 0);
  std::vector<std::pair<const char*, Problem>> cases;
  for (const auto& [name, drag] : {std::pair{"constant (fast path)", DragDef{QuadraticDrag{ConstantCd{0.25}}}},
                                   {"smooth sphere", DragDef{QuadraticDrag{SmoothSphereCd{}}}},
                                   {"Mach table", DragDef{QuadraticDrag{mach}}},
                                   {"Re table", DragDef{QuadraticDrag{re}}},
                                   {"standard drag", DragDef{g}}}) {
    cases.emplace_back(name, plain(drag));
  }
  Problem nathan = plain(DragDef{QuadraticDrag{ConstantCd{0.25}}});
  SpinDef spin;
  spin.rate = 200.0;
  spin.axis = (v - nathan.wind.velocity).normalized();  // along the flow: no lift, the model's C_D only
  spin.model = NathanLift{};
  nathan.spin = spin;
  cases.emplace_back("spin model's own C_D", nathan);
  Problem replaced = plain(DragDef{QuadraticDrag{mach}});
  RecoveryDevice chute;
  chute.kind = DeployKind::time;
  chute.time = 10.0;  // not yet: the body's drag, inside the recovery force
  chute.cd_area = 0.5;
  chute.replaces_body_drag = true;
  replaced.recovery.push_back(chute);
  cases.emplace_back("body drag a device will replace", replaced);
  for (auto& [name, p] : cases) {
    SCOPED_TRACE(name);
    const StateVec x = make_state(Vec3(0, 0, 0), v, p.body.mass);
    const StateVec f1 = at_launch(p, 0.0, x);
    const double cd1 = diagnostics_at_launch(p, x).cd;
    p.drag->cd_scale = kScale;
    const StateVec fs = at_launch(p, 0.0, x);
    for (int i = 3; i < 6; ++i) {
      const double g_i = i == 4 ? -p.gravity : 0.0;
      EXPECT_NEAR(fs[i] - g_i, kScale * (f1[i] - g_i), kRelTol * 10 * std::fabs(f1[i] - g_i)) << i;
    }
    EXPECT_GT(cd1, 0.0);
    EXPECT_NEAR(diagnostics_at_launch(p, x).cd, kScale * cd1, kRelTol * cd1);
  }
  // A deployed device replacing the body's drag: its drag alone, the same at any scale.
  replaced.recovery[0].time = 0.0;
  const StateVec x = make_state(Vec3(0, 0, 0), v, replaced.body.mass);
  replaced.drag->cd_scale = 1.0;
  const StateVec f1 = at_launch(replaced, 1.0, x);
  replaced.drag->cd_scale = kScale;
  const StateVec fs = at_launch(replaced, 1.0, x);
  for (int i = 3; i < 6; ++i) EXPECT_NEAR(fs[i], f1[i], kRelTol * (1.0 + std::fabs(f1[i]))) << i;
}

}  // namespace
}  // namespace traj
