// The driver's loop for rk4, in a translation unit of its own (see methods.hpp).
#include "methods.hpp"

namespace traj {

template DriveCounts drive<FixedStep<Rk4>, FlightObserver>(const Problem&, const Rhs&, FlightMode&, FlightObserver&);

}  // namespace traj
