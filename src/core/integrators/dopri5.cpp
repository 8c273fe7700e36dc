// The driver's loop for dopri5, in a translation unit of its own (see methods.hpp).
#include "methods.hpp"

namespace traj {

template DriveCounts drive<Dopri5, FlightObserver>(const Problem&, const Rhs&, FlightMode&, FlightObserver&);

}  // namespace traj
