// The driver's loop for euler, in a translation unit of its own (see methods.hpp).
#include "methods.hpp"

namespace traj {

template DriveCounts drive<FixedStep<Euler>, FlightObserver>(const Problem&, const Rhs&, FlightMode&, FlightObserver&);

}  // namespace traj
