#pragma once
// Terminal velocity: the speed at which drag balances weight in free fall.
//   quadratic drag: v_t = sqrt(2 m g / (Cd rho A)), solved self-consistently
//                   when Cd depends on Re or Mach (the lowest speed where drag =
//                   weight, the one a body falling from rest reaches);
//   standard drag:  rho v_t^2 C_D,std(v_t / c) pi / (8 BC) = g, likewise;
//   linear drag:    v_t = m g / k.
#include "traj/atmosphere.hpp"
#include "traj/forces/drag.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

struct TerminalInput {
  double mass = 1.0;      // kg
  double gravity = 9.8;   // m/s^2
  double area = 0.0;      // m^2
  double diameter = 0.0;  // m (for Re)
  DragDef drag;
  AirState air;           // density, viscosity (Re) and speed of sound (Mach)
};

double terminal_velocity(const TerminalInput& in);  // m/s

}  // namespace traj
