#include "scenario_zero.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "scenario_derive.hpp"
#include "scenario_values.hpp"
#include "traj/aim.hpp"
#include "traj/io/parameters.hpp"

namespace traj::io::detail {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kZeroTolerance = 1e-6;  // m, |drop| at the zero of a solved launch.zero

[[noreturn]] void too_steep(const Checker& c, double sight_angle, double angle) {
  c.fail("launch.look_angle", fmt::format("with the zero's {:g} deg above the line of sight the elevation {:g} deg "
                                          "is beyond 90 deg",
                                          sight_angle * 180.0 / kPi, angle * 180.0 / kPi));
}
}  // namespace

double solve_zero(Scenario& s) {
  const ScenarioValues& v = *s.values;
  const Checker c{v.prefix, v.units};
  AimOptions o;
  o.miss_tol = kZeroTolerance;
  const ZeroSolution z = aim_zero(s.problem, launch_family(s), *v.launch.zero, o);
  if (!z.found && z.miss <= kZeroTolerance) too_steep(c, z.sight_angle, z.angle);
  if (!z.found) {
    c.fail("launch.zero", fmt::format("no elevation at {} crosses the line of sight {} downrange",
                                      c.show(*v.launch.speed, Dim::speed), c.show(*v.launch.zero, Dim::length)));
  }
  fly_zeroed(s, z.sight_angle);
  return z.sight_angle;
}

void fly_zeroed(Scenario& s, double sight_angle) {
  const double angle = sight_angle + s.problem.sight.look_angle;  // as traj::aim_zero adds them
  if (!(std::fabs(angle) <= kPi / 2)) too_steep(Checker{s.values->prefix, s.values->units}, sight_angle, angle);
  ScenarioValues w = *s.values;
  w.launch.zero.reset();
  w.launch.angle = angle;
  std::shared_ptr<const ScenarioValues> values = std::move(s.values);
  s = derive(w);
  s.values = std::move(values);
}

void zero_point(Scenario& s, std::optional<double> nominal, bool rezero) {
  if (!s.values->launch.zero) return;
  if (rezero || !nominal) {
    (void)solve_zero(s);
  } else {
    fly_zeroed(s, *nominal);
  }
}

bool moves_zero(std::string_view path) { return path == "launch.zero" || path == "launch.sight_height"; }

}  // namespace traj::io::detail
