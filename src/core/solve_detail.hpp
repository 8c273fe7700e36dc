#pragma once
// The steps of solve() that follow the integration, shared with the
// ensemble (ensemble.cpp), which integrates in SIMD lanes what integrate()
// does one trajectory at a time. Private to the core.
#include "driver.hpp"
#include "traj/problem.hpp"
#include "traj/result.hpp"

namespace traj {

// What integrate() adds to the tracker's summary: the loop's counts, the
// terminal velocity, the spin and twist figures.
void complete_numeric(const Problem& p, const DriveCounts& n, Summary& s);

// What solve() does with every run's summary: an overflow flagged
// non_finite, spent stages flown on, the closed form's events.
void complete_solve(const Problem& p, Summary& s);

}  // namespace traj
