#pragma once
// How long a flight lasts, estimated before it is flown: for choosing the
// output interval and bounding the number of rows. Closed forms only; no
// integration.
#include <optional>

#include "traj/problem.hpp"

namespace traj {

// Rough time of flight (s): the closed form's (gravity only, even when drag
// is on), or for a rocket its burn, vacuum coast and fall. Empty when the
// closed form cannot reach the target plane.
std::optional<double> flight_time_estimate(const Problem& p);

// Upper bound (s) on the simulated time: the closed form's time of flight
// when the closed form is used (`closed_form`), since it samples the whole
// flight whatever max_time says; else solver.max_time.
double simulated_time_bound(const Problem& p, bool closed_form);

}  // namespace traj
