// The driver's loop for dop853, in a translation unit of its own (see methods.hpp).
#include "methods.hpp"

namespace traj {

template DriveCounts drive<Dop853, FlightObserver>(const Problem&, const Rhs&, FlightMode&, FlightObserver&);

}  // namespace traj
