#include "traj/terminal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "events.hpp"
#include "force_model.hpp"

namespace traj {

namespace {

// The lowest speed at which excess(v) = drag - weight turns >= 0 (the one a
// body falling from rest reaches): a doubling scan upward from 1e-9 m/s finds
// the first speed b where it holds, a scan in steps of 5 % from b/4 finds the
// first bracket (the drag of a C_D(Re) law may fall with the speed, through
// the drag crisis, within a factor 2 but not within 5 %), and Brent's method
// the root in it, to 1e-13 relative. +infinity when drag never balances the
// weight below 1e12 m/s (no air).
template <class Excess>
double lowest_root(Excess excess) {
  double b = 1e-9;
  if (excess(b) >= 0.0) return b;
  while (excess(b) < 0.0) {
    b *= 2.0;
    if (!(b < 1e12)) return std::numeric_limits<double>::infinity();
  }
  double a = std::max(1e-9, b / 4.0), ga = excess(a);
  if (ga >= 0.0) return a;
  for (double c = a * 1.05;; c = std::min(c * 1.05, b)) {
    const double gc = excess(c);
    if (gc >= 0.0) return brent_root(excess, a, c, ga, gc, 1e-13 * c);
    a = c;
    ga = gc;
  }
}

}  // namespace

double terminal_velocity(const TerminalInput& in) {
  // The upward force of the body's own drag model (force_model.hpp: the one
  // the trajectory flies with) on a body falling straight down at v, in still air.
  BodyDef body;
  body.mass = in.mass;
  body.area = in.area;
  body.diameter = in.diameter;
  const ForceModel model = body_drag_model(in.drag, body);
  const auto drag = [&](double v) {
    ForceInputs f{};
    f.r = Vec3::Zero();
    f.v = Vec3(0.0, -v, 0.0);
    f.v_rel = f.v;
    f.speed_rel = v;
    f.mass = in.mass;
    f.air = in.air;
    ForceSum sum;
    std::visit([&](const auto& m) { m.apply(f, sum, nullptr); }, model);
    return sum.force.y() + in.drag.cd_scale * sum.drag.y();  // as the right-hand side sums them
  };
  const double weight = in.mass * in.gravity;
  // A force that is a power law of the speed (linear drag: F(2v) = 2 F(v);
  // a constant C_D: F(2v) = 4 F(v), exactly, as doubling is) balances the
  // weight in closed form; any other (C_D of Re or Mach) at the lowest root.
  const double f1 = drag(1.0), f2 = drag(2.0);
  if (f2 == 2.0 * f1) return weight / f1;
  if (f2 == 4.0 * f1) return std::sqrt(weight / f1);
  return lowest_root([&](double v) { return drag(v) - weight; });
}

}  // namespace traj
