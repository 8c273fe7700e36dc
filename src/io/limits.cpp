#include "traj/io/limits.hpp"

#include <cmath>

#include <fmt/format.h>

#include "json_reader.hpp"
#include "traj/io/error.hpp"
#include "traj/flight_time.hpp"
#include "traj/solve.hpp"

namespace traj::io {

double time_bound(const Scenario& s) {
  return simulated_time_bound(s.problem, closed_form_applies(s.problem) && !s.problem.solver.force_numeric);
}

void check_row_count(const Scenario& s, double interval, std::string_view origin) {
  const double T = time_bound(s);
  if (!std::isfinite(T)) {
    throw InputError(fmt::format("{}: {}: cannot sample the flight: its duration overflows (launch speed too large?)",
                                 s.source, origin));
  }
  const double rows = T / interval + 2.0;  // launch, the grid, the final row
  if (rows <= kMaxRows) return;
  const bool analytic = closed_form_applies(s.problem) && !s.problem.solver.force_numeric;
  const std::string count = std::isfinite(rows) ? fmt::format("about {:.3g}", rows) : "countless";
  throw InputError(fmt::format("{}: {}: {:g} s gives {} rows over {:g} s, more than the limit of {:g}; {}",
                               s.source, origin, interval, count, T, kMaxRows,
                               analytic ? "raise the interval" : "raise the interval or lower solver.max_time"));
}

std::optional<std::string> incomplete_reason(const Scenario& s, const Summary& sum) {
  const SolverDef& solver = s.problem.solver;
  const double t = sum.final_state.t;
  switch (sum.status) {
    case Status::max_time:
      if (s.explicit_max_time) return std::nullopt;
      if (!s.problem.target.ground && s.problem.target.distance) {
        return fmt::format("stopped at the default solver.max_time {:g} s before reaching the target plane at {} "
                           "(a shooter's scenario has no ground; set solver.max_time to fly longer, or give "
                           "target.height for a ground)",
                           solver.max_time, detail::show_quantity(*s.problem.target.distance, Dim::length, s.units));
      }
      if (!s.problem.target.ground) {
        return fmt::format("stopped at the default solver.max_time {:g} s: a shooter's scenario has no ground (give "
                           "target.distance for a target plane, or target.height for a ground)",
                           solver.max_time);
      }
      return fmt::format("stopped at the default solver.max_time {:g} s before reaching the ground (set solver.max_time "
                         "to fly longer)",
                         solver.max_time);
    case Status::max_steps:
      if (s.explicit_max_steps) return std::nullopt;
      return fmt::format("stopped after the default solver.max_steps {} at t = {:g} s (the flight is stiff or "
                         "loops; set solver.max_steps, or solver.method)",
                         solver.max_steps, t);
    case Status::step_underflow:
      return fmt::format("the step size fell below solver.min_step {:g} s at t = {:g} s", solver.min_step, t);
    case Status::non_finite: return fmt::format("the state became non-finite at t = {:g} s", t);
    case Status::no_liftoff:
      return fmt::format("the rocket never lifts off: its first stage burns out at t = {:g} s without its thrust ever "
                         "exceeding its weight along the launch direction (lighten it, or give it a stronger motor)",
                         t);
    default: return std::nullopt;
  }
}

}  // namespace traj::io

namespace traj::io {

std::optional<std::string> launch_end_reason(const Scenario& s, const Summary& sum) {
  if (sum.status != Status::impact || sum.final_state.t != 0.0) return std::nullopt;
  const Vec3& v = s.problem.launch.velocity;
  const char* how = v.isZero() ? "at rest" : v.y() < 0.0 ? "downward" : "level";
  return fmt::format("the flight ends at launch: launched {} from the target plane y={} (give launch.angle above 0, "
                     "or launch.height above target.height)",
                     how, detail::show_quantity(s.problem.target.height, Dim::length, s.units));
}

std::optional<std::string> unreached_reason(const Scenario& s, const Summary& sum) {
  if (sum.status != Status::ground) return std::nullopt;
  const auto len = [&](double m) { return detail::show_quantity(m, Dim::length, s.units); };
  const std::string why =
      sum.apex ? fmt::format("apex {}", len(position(sum.apex->x).y()))
               : fmt::format("no apex: launched level or downward from y={}", len(s.problem.launch.position.y()));
  return fmt::format("target plane y={} is never reached ({}); the run ends on the ground",
                     len(s.problem.target.height), why);
}

}  // namespace traj::io
