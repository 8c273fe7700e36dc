#pragma once
// Aerodynamic drag. Linear (viscous) drag F = -k v, quadratic drag
// Rt = 1/2 rho v^2 A Cd on the air-relative velocity, with Cd constant, a
// function of Reynolds number (smooth sphere), or a user table Cd(Re) or
// Cd(Mach); or a standard drag function scaled by a ballistic coefficient
// (StandardDrag below; its force model is src/core/forces/standard_drag.hpp).
#include <string>
#include <variant>
#include <vector>

#include "traj/vec.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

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

// What a Cd table is a function of: the Reynolds number (interpolated in
// log10 Re) or the Mach number (interpolated in Mach).
enum class CdVariable { re, mach };

// A table of Cd against Re or Mach, interpolated by a monotone cubic
// (Fritsch & Carlson 1980) in log10(Re) or in Mach: it passes through every
// row, never overshoots between rows, and is C1, so the integrator's error
// control stays reliable where linear interpolation would put a kink at every
// row. Outside the table Cd is held at the end values (documented in docs/scenario-format.md "Drag").
struct TableCd {
  CdVariable variable = CdVariable::re;
  std::vector<double> x;       // strictly increasing abscissae: log10(Re), or Mach (>= 0)
  std::vector<double> cd;      // > 0
  std::string source;          // file name, for messages
  std::vector<double> slope;   // dCd/dx at each row, from prepare()
  std::vector<double> kinks;   // the rows where the interpolant is not twice differentiable, from prepare()

  void prepare();  // computes `slope` and `kinks`; call once after filling x and cd
  // Cd at Reynolds number re or Mach number mach, whichever the table is of.
  double at(double re, double mach) const;
  // Cd at abscissa value x (log10 Re or Mach).
  double at_x(double x) const;
  // The abscissa (log10 Re or Mach) at Reynolds number re and Mach number mach.
  double abscissa(double re, double mach) const;
  // The fraction s in (0, 1) of the way from abscissa a to b at which the
  // first kink strictly after a (toward b) lies; 1 when none lies between.
  // The driver ends steps near them (a step across one fails the error estimate).
  double row_fraction(double a, double b) const;
};

using CdModel = std::variant<ConstantCd, SmoothSphereCd, TableCd>;

struct QuadraticDrag {
  CdModel cd;
};

// A standard drag function (G1, G7, ...): the drag coefficient C_D,std(M) of
// a standard projectile against Mach, and a body's ballistic coefficient
// BC = m / (i d^2) against it (i the form factor). The deceleration is
//   a = rho |v| C_D,std(M) pi / (8 BC) * v      (docs/physics.md "Standard drag functions").
struct StandardDrag {
  std::string function;  // "G7", for messages
  TableCd cd;            // C_D,std against Mach (variable == mach)
  double bc = 0.0;       // kg/m^2, ballistic coefficient, > 0
  double form_factor = 0.0;  // i = m / (BC d^2) when the body's mass and diameter are known, else 0
                             // (only for the cd output: the body's C_D = i C_D,std)
};

struct DragDef {
  std::variant<LinearDrag, QuadraticDrag, StandardDrag> model;
  // Multiplies the body's C_D whatever the model gives it (constant, C_D(Re),
  // C_D(Mach), a standard drag function: there it divides the BC; a spin
  // model's own C_D), for an uncertain C_D. > 0. Not the recovery devices'
  // (theirs is their own cd); linear drag has no C_D (the scenario refuses it).
  // It acts in one place: the force model scales the sum of the drag forces
  // (System::eval_general; its plain-drag fast path and the terminal speed are
  // the same formula in closed form).
  double cd_scale = 1.0;
};

}  // namespace traj
