// Miller's stability factor and Litz's spin drift (traj/spin_drift.hpp),
// checked against the formulas worked in the shooters' units by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "traj/spin_drift.hpp"

namespace traj {
namespace {

constexpr double kIn = 0.0254;
constexpr double kGrain = 0.45359237 / 7000.0;
constexpr double kFps = 0.3048;
constexpr double kRel = 1e-12;  // the same formula in other units: rounding only

// .308 Win, 168 gr Sierra MatchKing, 1.215 in long, 1:12 in twist: t = 12 / 0.308
// = 38.961 calibers, l = 1.215 / 0.308 = 3.9448 calibers, so
//   Sg = 30 * 168 / (38.961^2 * 0.308^3 * 3.9448 * (1 + 3.9448^2)) = 1.73937
// at Miller's 2800 ft/s in his standard air, and 1.73937 (2650/2800)^(1/3) = 1.70774 at 2650 ft/s.
constexpr double kSg308At2800 = 30.0 * 168.0 /
                                ((12.0 / 0.308) * (12.0 / 0.308) * 0.308 * 0.308 * 0.308 * (1.215 / 0.308) *
                                 (1.0 + (1.215 / 0.308) * (1.215 / 0.308)));

double sg308(double fps, double density) {
  return miller_stability_factor(168 * kGrain, 0.308 * kIn, 1.215 * kIn, 12 * kIn, fps * kFps, density);
}

TEST(MillerTest, The308MatchKing) {
  EXPECT_NEAR(kSg308At2800, 1.73937, 1e-5);  // the hand value above
  EXPECT_NEAR(sg308(2800, kMillerReferenceDensity), kSg308At2800, kRel * kSg308At2800);
  EXPECT_NEAR(sg308(2650, kMillerReferenceDensity), 1.70774, 1e-5);
  EXPECT_NEAR(sg308(2650, kMillerReferenceDensity), kSg308At2800 * std::cbrt(2650.0 / 2800.0), kRel);
}

TEST(MillerTest, Scaling) {
  const double base = sg308(2800, kMillerReferenceDensity);
  // Thinner air overturns less: Sg goes as 1 / rho (Miller's (T + 460)/519 * 29.92/P).
  EXPECT_NEAR(sg308(2800, kMillerReferenceDensity / 2), 2 * base, kRel * base);
  // A 1:10 twist instead of 1:12: Sg goes as 1 / twist^2.
  const double fast = miller_stability_factor(168 * kGrain, 0.308 * kIn, 1.215 * kIn, 10 * kIn, 2800 * kFps,
                                              kMillerReferenceDensity);
  EXPECT_NEAR(fast, base * 1.44, kRel * fast);
  // Twice the mass: twice Sg.
  const double heavy = miller_stability_factor(336 * kGrain, 0.308 * kIn, 1.215 * kIn, 12 * kIn, 2800 * kFps,
                                               kMillerReferenceDensity);
  EXPECT_NEAR(heavy, 2 * base, kRel * heavy);
  EXPECT_EQ(sg308(0, kMillerReferenceDensity), 0.0);
}

TEST(LitzTest, SpinDrift) {
  // SD = 1.25 (Sg + 1.2) t^1.83 inches: Sg 1.5 and 1.5 s give 1.25 * 2.7 * 1.5^1.83 = 7.0880 in.
  EXPECT_NEAR(litz_spin_drift(1.5, 1.5) / kIn, 7.08795, 1e-5);
  EXPECT_NEAR(litz_spin_drift(1.5, 1.0) / kIn, 1.25 * 2.7, kRel);
  EXPECT_EQ(litz_spin_drift(1.5, 0.0), 0.0);
}

Problem rifle(bool right_hand) {
  Problem p;
  p.body.mass = 168 * kGrain;
  p.body.diameter = 0.308 * kIn;
  p.body.area = std::numbers::pi * p.body.diameter * p.body.diameter / 4;
  p.body.length = 1.215 * kIn;
  p.drag = DragDef{QuadraticDrag{ConstantCd{0.3}}};
  p.launch.velocity = Vec3(2650 * kFps, 0, 0);
  p.twist = TwistDef{12 * kIn, right_hand};
  return p;
}

TEST(SpinDriftTest, ProblemLevel) {
  const Problem right = rifle(true);
  // The air at the muzzle: the default constant air, 1.225 kg/m^3 = Miller's standard.
  ASSERT_TRUE(stability_factor(right).has_value());
  EXPECT_NEAR(*stability_factor(right), 1.70774, 1e-5);
  const double sd = litz_spin_drift(*stability_factor(right), 1.2);
  EXPECT_NEAR(*spin_drift_at(right, 1.2), sd, kRel * sd);          // right-hand: +z (right)
  EXPECT_NEAR(*spin_drift_at(rifle(false), 1.2), -sd, kRel * sd);  // left-hand: -z
  Problem none = right;
  none.twist.reset();
  EXPECT_FALSE(stability_factor(none).has_value());
  EXPECT_FALSE(spin_drift_at(none, 1.0).has_value());
  Problem vacuum = right;
  vacuum.drag.reset();  // no air forces: no yaw of repose, no drift
  EXPECT_FALSE(spin_drift_at(vacuum, 1.0).has_value());
}

}  // namespace
}  // namespace traj
