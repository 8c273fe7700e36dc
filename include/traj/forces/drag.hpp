#pragma once
// Aerodynamic drag. Linear (viscous) drag F = -k v, or quadratic drag
// Rt = 1/2 rho v^2 A Cd on the air-relative velocity, with Cd constant, a
// function of Reynolds number (smooth sphere), or a user table Cd(Re).
#include <string>
#include <variant>
#include <vector>

#include "traj/vec.hpp"

namespace traj {

// F = -k * v_rel (the book's Cannon2 model).
struct LinearDrag {
  double k = 0.0;  // kg/s, > 0
};

struct ConstantCd {
  double cd = 0.47;  // dimensionless, > 0
};

// Morrison (2013), "An Introduction to Fluid Mechanics", eq. 8.83: a single
// correlation for a smooth sphere over 0 < Re <= 1e6, with the drag crisis
// centred near Re = 2.6e5. Above 1e6 Cd is held at its Re = 1e6 value.
struct SmoothSphereCd {
  static constexpr double kMaxRe = 1e6;
  static double at(double re);
};

// A table of Cd against Re, interpolated in log10(Re) by a monotone cubic
// (Fritsch & Carlson 1980): it passes through every row, never overshoots
// between rows, and is C1, so the integrator's error control stays reliable
// where linear interpolation would put a kink at every row. Outside the
// table Cd is held at the end values (documented in README).
struct TableCd {
  std::vector<double> log_re;  // strictly increasing log10(Re)
  std::vector<double> cd;      // > 0
  std::string source;          // file name, for messages
  std::vector<double> slope;   // dCd/dlog10(Re) at each row, from prepare()

  void prepare();  // computes `slope`; call once after filling log_re and cd
  double at(double re) const;
};

using CdModel = std::variant<ConstantCd, SmoothSphereCd, TableCd>;

struct QuadraticDrag {
  CdModel cd;
};

struct DragDef {
  std::variant<LinearDrag, QuadraticDrag> model;
};

}  // namespace traj
