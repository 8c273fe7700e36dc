#include "traj/flight_time.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "forces/magnus.hpp"
#include "traj/terminal.hpp"
#include "traj/vacuum.hpp"

namespace traj {

namespace {

// The rocket equation for each stage in turn (no losses): the ideal delta-v
// (m/s), each stage at its motor's mean effective exhaust speed, the mass
// falling by its propellant and, at each separation, by the spent stage.
double ideal_delta_v(const RocketDef& r, double m0) {
  double dv = 0.0, m = m0;
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    const StageDef& s = r.stages[i];
    const double m1 = m - s.propellant_mass;
    dv += total_impulse(s.motor) / s.propellant_mass * std::log(m / m1);
    m = i + 1 < r.stages.size() ? m1 - s.dropped_mass : m1;
  }
  return dv;
}

// Burn at the motors' mean effective exhaust speeds (the rocket equation less
// gravity loss over the burn, delays included), then a vacuum coast to apex and a fall from it.
double rocket_estimate(const Problem& p) {
  const RocketDef& r = *p.rocket;
  const double tb = last_burnout_time(r);
  const double vb = std::max(ideal_delta_v(r, p.body.mass) - p.gravity * tb, 0.0);
  const double hb = 0.5 * vb * tb;
  const double coast_up = vb / p.gravity;
  const double fall = std::sqrt(2.0 * (hb + 0.5 * vb * coast_up) / p.gravity);
  return tb + coast_up + fall;
}

// The largest part of the weight spin lift can carry, at the launch speed
// and spin in the densest air (0.9 at most: lift that beats gravity keeps
// the bound finite and the run then says it stopped at the default limit).
double lift_fraction(const Problem& p) {
  if (!p.spin) return 0.0;
  const SpinDef& s = *p.spin;
  const double v = p.launch.velocity.norm(), r = 0.5 * p.body.diameter, w = std::fabs(s.rate);
  const double rho = p.atmosphere.at(std::min(0.0, p.target.height)).density;
  double lift = 0.0;  // N
  if (std::holds_alternative<KuttaSphereLift>(s.model)) {
    lift = rho * std::numbers::pi * std::numbers::pi * r * r * r * w * v;
  } else if (std::holds_alternative<KuttaCylinderLift>(s.model)) {
    lift = 2.0 * std::numbers::pi * rho * p.body.length * r * r * w * v;
  } else if (v > 0.0) {
    lift = 0.5 * rho * v * v * p.body.area * lift_coefficient(s.model, spin_factor(r, w, v));
  }
  const double f = lift / (p.body.mass * p.gravity);
  return std::isfinite(f) ? std::clamp(f, 0.0, 0.9) : 0.9;
}

}  // namespace

double flight_time_estimate(const Problem& p) {
  if (p.rocket) return rocket_estimate(p);
  return VacuumFlight(p).end_time();
}

double simulated_time_bound(const Problem& p, bool closed_form) {
  return closed_form ? VacuumFlight(p).end_time() : p.solver.max_time;
}

double default_max_time(const Problem& p) {
  const double g = p.gravity * (1.0 - lift_fraction(p));  // spin lift may carry part of the weight
  double up = std::max(p.launch.velocity.y(), 0.0);  // m/s, the fastest upward speed
  double burn = 0.0;                                 // s
  double lightest = p.body.mass;                     // kg
  if (p.rocket) {
    const RocketDef& r = *p.rocket;
    burn = last_burnout_time(r);
    up += ideal_delta_v(r, p.body.mass);  // the rocket equation, no losses
    lightest = burnout_mass(r, p.body.mass);
  }
  if (p.mass_rate && p.mass_rate->rate < 0.0 && std::isfinite(p.mass_rate->duration)) {
    lightest = p.body.mass + p.mass_rate->rate * p.mass_rate->duration;
  }
  const double height = std::max(p.launch.position.y() - p.target.height, 0.0) + up * burn + up * up / (2.0 * g);
  double down = std::sqrt(2.0 * height / g);
  if (p.drag) {
    TerminalInput in;
    in.mass = lightest;
    in.gravity = g;
    in.area = p.body.area;
    in.diameter = p.body.diameter;
    in.drag = *p.drag;
    in.air = p.atmosphere.at(std::min(0.0, p.target.height));  // the densest air: the ground's
    const double vt = terminal_velocity(in);
    if (std::isfinite(vt) && vt > 0.0) {
      const double x = g * height / (vt * vt);
      const double fall = vt / g * (x > 20.0 ? x + std::log(2.0) : std::acosh(std::exp(x)));
      down = std::max(down, fall);
    }
  }
  if (!p.recovery.empty()) {
    // Under every device at once, in the densest air, the lightest body falls the
    // whole height at its terminal speed at the slowest; the deployment waits add to it.
    double cd_area = 0.0, wait = 0.0;
    for (const RecoveryDevice& d : p.recovery) {
      cd_area += d.cd_area;
      wait = std::max(wait, d.time + d.delay + d.inflation_time);
    }
    if (p.rocket && p.rocket->ejection_delay) wait += burn + *p.rocket->ejection_delay;
    const double rho = p.atmosphere.at(std::min(0.0, p.target.height)).density;
    const double vt = std::sqrt(2.0 * lightest * g / (rho * cd_area));
    if (std::isfinite(vt) && vt > 0.0) down = std::max(down, wait + height / vt);
  }
  const double factor = 2.0;
  const double t = factor * (burn + up / g + down) + 10.0;
  return std::isfinite(t) ? t : std::numeric_limits<double>::max();
}

long default_max_steps(const Problem& p) {
  constexpr long kAdaptive = 1'000'000;
  if (p.solver.method == Method::dopri5 || p.solver.method == Method::dop853) return kAdaptive;
  const double n = 2.0 * p.solver.max_time / p.solver.dt;
  return n < 1e12 ? std::max(kAdaptive, static_cast<long>(n)) : 1'000'000'000'000L;
}

}  // namespace traj
