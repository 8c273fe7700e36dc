#include "traj/flight_time.hpp"

#include <algorithm>
#include <cmath>

#include "traj/vacuum.hpp"

namespace traj {

namespace {

// Burn at the motor's mean effective exhaust speed (the rocket equation less
// gravity loss), then a vacuum coast to apex and a fall from it.
double rocket_estimate(const Problem& p) {
  const RocketDef& r = *p.rocket;
  const double tb = burn_time(r.motor);
  const double m0 = p.body.mass, m1 = m0 - r.propellant_mass;
  const double u_eff = total_impulse(r.motor) / r.propellant_mass;
  const double vb = std::max(u_eff * std::log(m0 / m1) - p.gravity * tb, 0.0);
  const double hb = 0.5 * vb * tb;
  const double coast_up = vb / p.gravity;
  const double fall = std::sqrt(2.0 * (hb + 0.5 * vb * coast_up) / p.gravity);
  return tb + coast_up + fall;
}

}  // namespace

std::optional<double> flight_time_estimate(const Problem& p) {
  if (p.rocket) return rocket_estimate(p);
  try {
    return VacuumFlight(p).time_of_flight();
  } catch (const Unreachable&) {
    return std::nullopt;
  }
}

double simulated_time_bound(const Problem& p, bool closed_form) {
  if (closed_form) {
    try {
      return VacuumFlight(p).time_of_flight();
    } catch (const Unreachable&) {
    }
  }
  return p.solver.max_time;
}

}  // namespace traj
