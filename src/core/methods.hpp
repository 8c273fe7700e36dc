#pragma once
// The driver's loop (driver.hpp) for each solver method, each instantiated in
// its own translation unit, src/core/integrators/<method>.cpp: the inliner's
// growth budget is per unit, and with the four loops in one unit it left much
// of each step (the system's evaluation, the stepper's stages) out of line.
#include "driver.hpp"
#include "integrators/dop853.hpp"
#include "integrators/dopri5.hpp"
#include "integrators/euler.hpp"
#include "integrators/fixed_step.hpp"
#include "integrators/rk4.hpp"
#include "observer.hpp"
#include "traj/problem.hpp"

namespace traj {

extern template DriveCounts drive<Dopri5, FlightObserver>(const Problem&, const Rhs&, FlightMode&, FlightObserver&);
extern template DriveCounts drive<Dop853, FlightObserver>(const Problem&, const Rhs&, FlightMode&, FlightObserver&);
extern template DriveCounts drive<FixedStep<Rk4>, FlightObserver>(const Problem&, const Rhs&, FlightMode&, FlightObserver&);
extern template DriveCounts drive<FixedStep<Euler>, FlightObserver>(const Problem&, const Rhs&, FlightMode&, FlightObserver&);

// Integrates p with its solver.method (the one dispatch over the closed set of methods).
inline DriveCounts drive_method(const Problem& p, const Rhs& f, FlightMode& mode, FlightObserver& tr) {
  switch (p.solver.method) {
    case Method::dopri5: return drive<Dopri5>(p, f, mode, tr);
    case Method::dop853: return drive<Dop853>(p, f, mode, tr);
    case Method::rk4: return drive<FixedStep<Rk4>>(p, f, mode, tr);
    case Method::euler: return drive<FixedStep<Euler>>(p, f, mode, tr);
  }
  return drive<Dopri5>(p, f, mode, tr);  // unreachable: every Method is listed above
}

}  // namespace traj
