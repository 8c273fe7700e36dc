#pragma once
// How long a flight lasts, estimated before it is flown: for choosing the
// output interval and bounding the number of rows. Closed forms only; no
// integration.
#include "traj/problem.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

// Rough time of flight (s): the closed form's (gravity only, even when drag
// is on) to the target plane, or to the ground when the plane is above the
// apex; for a rocket its burn, vacuum coast and fall.
double flight_time_estimate(const Problem& p);

// Upper bound (s) on the simulated time: the closed form's end time when the
// closed form is used (`closed_form`), since it samples the whole flight
// whatever max_time says; else solver.max_time.
double simulated_time_bound(const Problem& p, bool closed_form);

// The default solver.max_time (s): a bound on the whole flight from its
// energy and its slowest descent, so a run under the defaults reaches the
// ground. Up: the vertical launch speed plus, for a rocket, its whole
// delta-v with no gravity or drag loss, decelerated by gravity alone; the
// apex is then at most that speed's vacuum height. Down: a fall from rest
// from that apex at the terminal speed of the lightest mass in the densest
// air the flight meets (quadratic drag: t = (v_t/g) acosh(exp(g H / v_t^2)),
// never shorter than the vacuum fall). With spin, gravity is lessened by the
// lift at launch (up to 90 % of the weight). Times two, plus 10 s.
double default_max_time(const Problem& p);

// The default solver.max_steps: 10^6 for the adaptive methods (a flight
// takes 10^2 to 10^4 steps), and twice max_time / dt for the fixed-step ones.
long default_max_steps(const Problem& p);

}  // namespace traj
