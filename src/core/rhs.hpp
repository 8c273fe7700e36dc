#pragma once
// One trajectory's right-hand side in its flight's current mode: the system
// and the mode it receives (mode.hpp), a view of both. The run owns them
// (solve.cpp, each lane of ensemble.cpp); the steppers, the event finder,
// the sampler and the extremes evaluate through this, and only the driver
// changes the mode, between steps. Private to the core.
#include <type_traits>

#include "force_model.hpp"
#include "mode.hpp"
#include "traj/result.hpp"
#include "traj/vec.hpp"

namespace traj {

struct Rhs {
  const System& sys;
  const FlightMode& mode;

  StateVec operator()(double t, const StateVec& x) const { return sys(t, x, mode); }
  // dx/dt just before t (differs from operator() only at a breakpoint).
  StateVec left_limit(double t, const StateVec& x) const { return sys.left_limit(t, x, mode); }
  Diagnostics diagnostics(double t, const StateVec& x) const { return sys.diagnostics(t, x, mode); }
  double mach(const StateVec& x) const { return sys.mach(x); }
};
// A view: it can change neither the system nor the mode.
static_assert(std::is_const_v<std::remove_reference_t<decltype(Rhs::sys)>> &&
              std::is_const_v<std::remove_reference_t<decltype(Rhs::mode)>>);

}  // namespace traj
