#pragma once
// The flight's mode: the discrete part of its state, which events switch and
// the right-hand side reads (the rail, the recovery devices). A run owns its
// mode as a value (solve.cpp, each lane of ensemble.cpp); the right-hand side
// receives it with every evaluation (ForceInputs::mode) and never changes
// it; the event finder reports each change it locates (ModeChange) and the
// driver applies it between steps (driver.hpp). The stages need no mode:
// their ignitions and burnouts are fixed times (the stage clock), and a
// separation is a jump of the state's mass. Private to the core.
#include <algorithm>
#include <array>
#include <cstddef>
#include <variant>
#include <vector>

#include "number.hpp"
#include "traj/forces/thrust.hpp"

namespace traj {

struct FlightMode {
  double left_rail = kNever;        // s, when the rocket left the rail (kNever: on it, or no rail)
  std::vector<double> deployed_at;  // s, each recovery device's deployment (kNever: not deployed)
  // s, sorted: where the mode makes the right-hand side not smooth (each
  // deployment and the end of its inflation); the driver ends steps on them.
  std::vector<double> breakpoints;
};

// The rocket left the rail at t: from then on the rail no longer guides it
// (a rocket coming down near the pad is not put back on it).
struct LeftRail {
  double t;  // s
};
// Recovery device `device` deploys at t and is fully open inflation_time later.
struct Deployed {
  std::size_t device;
  double t;               // s
  double inflation_time;  // s
};
using ModeChange = std::variant<LeftRail, Deployed>;

inline void add_mode_breakpoint(FlightMode& m, double t) {
  m.breakpoints.insert(std::upper_bound(m.breakpoints.begin(), m.breakpoints.end(), t), t);
}

inline void apply(FlightMode& m, const ModeChange& c) {
  std::visit(Overloaded{[&](const LeftRail& r) { m.left_rail = r.t; },
                        [&](const Deployed& d) {
                          m.deployed_at[d.device] = d.t;
                          add_mode_breakpoint(m, d.t);
                          if (d.inflation_time > 0.0) add_mode_breakpoint(m, d.t + d.inflation_time);
                        }},
             c);
}

// The modes of kLanes trajectories, each lane's own (its run's).
using LaneModes = std::array<const FlightMode*, kLanes>;
// What an evaluation over T receives: one trajectory's mode, or each lane's.
template <class T>
using ModeOf = std::conditional_t<kIsLanes<T>, LaneModes, FlightMode>;
// How ForceInputsT<T> refers to it.
template <class T>
using ModeRefOf = std::conditional_t<kIsLanes<T>, LaneModes, const FlightMode*>;

}  // namespace traj
