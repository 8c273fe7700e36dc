#include "traj/terminal.hpp"

#include <cmath>

#include "events.hpp"
#include "forces/drag.hpp"

namespace traj {

double terminal_velocity(const TerminalInput& in) {
  const double weight = in.mass * in.gravity;
  if (const auto* lin = std::get_if<LinearDrag>(&in.drag.model)) return weight / lin->k;
  const auto& cd = std::get<QuadraticDrag>(in.drag.model).cd;
  const double q = 0.5 * in.air.density * in.area;
  if (!cd_depends_on_re(cd)) return std::sqrt(weight / (q * cd_at(cd, 0.0)));
  // Excess of drag over weight at speed v; the lowest root is the terminal speed.
  const double nu = in.air.kinematic_viscosity();
  auto excess = [&](double v) { return q * v * v * cd_at(cd, reynolds(v, in.diameter, nu)) - weight; };
  // Scan upward geometrically from a tiny speed to bracket the first sign change.
  double a = 1e-9, ga = excess(a);
  if (ga >= 0.0) return a;
  for (double b = a * 1.05; b < 1e12; b *= 1.05) {
    const double gb = excess(b);
    if (gb >= 0.0) return brent_root(excess, a, b, ga, gb, 1e-13 * b);
    a = b;
    ga = gb;
  }
  return std::sqrt(weight / (q * cd_at(cd, 1e300)));  // unreachable for finite inputs
}

}  // namespace traj
