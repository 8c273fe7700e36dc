#pragma once
// A spinning bullet's gyroscopic stability and its spin drift, from the
// rifling twist (empirical estimates, reported beside the trajectory: the
// point-mass trajectory itself has no yaw of repose and does not drift).
//
// Miller's stability factor (D. Miller, "A New Rule for Estimating Rifling
// Twist", Precision Shooting, March 2005):
//   Sg = 30 m / (t^2 d^3 l (1 + l^2)) * f_v * f_a
// with m the mass in grains, d the diameter in inches, t the twist in
// calibers per turn and l the length in calibers; f_v = (v / 2800 ft/s)^(1/3)
// corrects for the muzzle speed v, and f_a = rho_std / rho for the air:
// Miller's ((T + 460) / (59 + 460)) (29.92 / P) (T in degF, P in inHg) is
// the ideal-gas density ratio to his standard air (59 degF, 29.92 inHg,
// rho_std = 1.225 kg/m^3), so traj takes the density of the air at the muzzle.
//
// Litz's spin drift (B. Litz, Applied Ballistics for Long Range Shooting,
// 2009): SD = 1.25 (Sg + 1.2) t^1.83 inches after a time of flight t in
// seconds, to the right for a right-hand twist.
#include <optional>

#include "traj/problem.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

inline constexpr double kMillerReferenceDensity = 1.225;  // kg/m^3, 59 degF and 29.92 inHg

// Sg from SI inputs: mass (kg), diameter, length and twist (m per turn),
// muzzle speed (m/s) and air density (kg/m^3); all > 0 but the speed (0 gives 0).
double miller_stability_factor(double mass, double diameter, double length, double twist, double speed,
                               double density);

// Litz's spin drift (m, >= 0) after `time` s of flight for a stability factor sg.
double litz_spin_drift(double sg, double time);

// The problem's Sg at the muzzle (its launch speed, the air at the launch
// point), when it has a twist and drag; else none.
std::optional<double> stability_factor(const Problem& p);

// The spin drift `time` s after launch along z (m: + right for a right-hand
// twist, - for a left-hand one), when the problem has a twist and drag; else
// none. For per-row use (range tables): it recomputes Sg each call (a few
// pow calls), so hoist stability_factor when calling it in a tight loop.
std::optional<double> spin_drift_at(const Problem& p, double time);

}  // namespace traj
