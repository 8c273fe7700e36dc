#include "traj/io/limits.hpp"

#include <cmath>

#include <fmt/format.h>

#include "traj/io/error.hpp"
#include "traj/flight_time.hpp"
#include "traj/solve.hpp"

namespace traj::io {

double time_bound(const Scenario& s) {
  return simulated_time_bound(s.problem, closed_form_applies(s.problem) && !s.force_numeric);
}

void check_row_count(const Scenario& s, double interval, std::string_view origin) {
  const double T = time_bound(s);
  if (!std::isfinite(T)) {
    throw InputError(fmt::format("{}: {}: cannot sample the flight: its duration overflows (launch speed too large?)",
                                 s.source, origin));
  }
  const double rows = T / interval + 2.0;  // launch, the grid, the final row
  if (rows <= kMaxRows) return;
  const bool analytic = closed_form_applies(s.problem) && !s.force_numeric;
  const std::string count = std::isfinite(rows) ? fmt::format("about {:.3g}", rows) : "countless";
  throw InputError(fmt::format("{}: {}: {:g} s gives {} rows over {:g} s, more than the limit of {:g}; {}",
                               s.source, origin, interval, count, T, kMaxRows,
                               analytic ? "raise the interval" : "raise the interval or lower solver.max_time"));
}

}  // namespace traj::io
