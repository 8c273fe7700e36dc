#include "traj/terminal.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "events.hpp"
#include "forces/drag.hpp"

namespace traj {

namespace {

// The lowest speed at which excess(v) = drag - weight turns >= 0 (the one a
// body falling from rest reaches), bracketed by a geometric scan upward from
// `start`, a speed below which drag cannot balance the weight (1e-9 m/s when
// nothing better is known). `fallback` is returned if none is found below 1e12 m/s.
template <class Excess>
double lowest_root(Excess excess, double fallback, double start = 1e-9) {
  if (!(start > 1e-9 && start < 1e12)) start = 1e-9;
  double a = start, ga = excess(a);
  if (ga >= 0.0) return a;
  for (double b = a * 1.05; b < 1e12; b *= 1.05) {
    const double gb = excess(b);
    if (gb >= 0.0) return brent_root(excess, a, b, ga, gb, 1e-13 * b);
    a = b;
    ga = gb;
  }
  return fallback;  // unreachable for finite inputs
}

}  // namespace

double terminal_velocity(const TerminalInput& in) {
  const double weight = in.mass * in.gravity;
  const double scale = in.drag.cd_scale;  // the force model's: it multiplies every drag force
  if (const auto* lin = std::get_if<LinearDrag>(&in.drag.model)) return weight / (lin->k * scale);
  const double c = in.air.speed_of_sound;
  if (const auto* sd = std::get_if<StandardDrag>(&in.drag.model)) {
    // Deceleration rho v^2 C_D,std(M) pi / (8 BC) against g (per unit mass).
    const double k = scale * in.air.density * std::numbers::pi / (8.0 * sd->bc);
    auto excess = [&](double v) { return k * v * v * sd->cd.at_x(v / c) - in.gravity; };
    // C_D,std never exceeds the table's largest value (the monotone cubic does not overshoot):
    // below sqrt(g / (k C_D,max)) the drag is short of the weight, so the scan starts there.
    const double cd_max = *std::max_element(sd->cd.cd.begin(), sd->cd.cd.end());
    return lowest_root(excess, std::sqrt(in.gravity / (k * sd->cd.cd.back())), std::sqrt(in.gravity / (k * cd_max)));
  }
  const auto& cd = std::get<QuadraticDrag>(in.drag.model).cd;
  const double q = 0.5 * in.air.density * in.area * scale;
  if (cd_is_constant(cd)) return std::sqrt(weight / (q * cd_at(cd, 0.0, 0.0)));
  const double nu = in.air.kinematic_viscosity();
  auto excess = [&](double v) { return q * v * v * cd_at(cd, reynolds(v, in.diameter, nu), v / c) - weight; };
  return lowest_root(excess, std::sqrt(weight / (q * cd_at(cd, 1e300, 1e300))));
}

}  // namespace traj
