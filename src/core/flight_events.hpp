#pragma once
// The events of every flight, as data (event_def.hpp): the apex, the
// target plane and the ground below it, and the downrange rows. Private to the core.
#include <vector>

#include "event_def.hpp"
#include "rhs.hpp"
#include "traj/problem.hpp"
#include "traj/solve.hpp"

namespace traj {

// The apex ("apogee": vy falling through 0; the summary keeps the highest of
// several), the shooter's vertical target plane (target: TargetDef::distance,
// recorded as Summary::target, with the Mach number of `f`), and, when the
// problem has one (TargetDef::ground), the impact plane (impact) and, below a
// higher impact plane, the ground.
std::vector<EventDef> flight_events(const Problem& p, const Rhs& f);

// The downrange rows: horizontal distances k * every from x0 along the
// azimuth (with grid.along_sight: ranges along the line of sight from the
// sight), each a row of `rows` (with f's diagnostics); the last one asked for (a finite `to`) ends the run.
// None when `rows` is empty or every is not > 0.
std::vector<EventDef> downrange_events(const Problem& p, const Rhs& f, const StateVec& x0,
                                       const DownrangeGrid& grid, const DownrangeSink& rows);

}  // namespace traj
