#include "forces/magnus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

#include "forces/drag.hpp"

namespace traj {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadPerSecToRpm = 60.0 / (2.0 * kPi);

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

bool is_kutta(const LiftModel& m) {
  return std::holds_alternative<KuttaSphereLift>(m) || std::holds_alternative<KuttaCylinderLift>(m);
}

}  // namespace

std::string_view lift_model_name(const LiftModel& m) {
  return std::visit(Overloaded{[](const KuttaSphereLift&) { return std::string_view("kutta_sphere"); },
                               [](const KuttaCylinderLift&) { return std::string_view("kutta_cylinder"); },
                               [](const ConstantCl&) { return std::string_view("cl"); },
                               [](const NathanLift&) { return std::string_view("nathan"); },
                               [](const SawickiLift&) { return std::string_view("sawicki"); },
                               [](const FergusonLift&) { return std::string_view("ferguson"); }},
                    m);
}

bool lift_model_has_cd(const LiftModel& m) {
  return std::holds_alternative<NathanLift>(m) || std::holds_alternative<FergusonLift>(m);
}

double spin_factor(double radius, double omega, double speed) {
  const double num = radius * std::fabs(omega);
  if (num == 0.0) return 0.0;
  if (speed == 0.0) return std::numeric_limits<double>::infinity();
  return num / speed;
}

double lift_coefficient(const LiftModel& m, double s) {
  return std::visit(Overloaded{[](const KuttaSphereLift&) { return 0.0; },
                               [](const KuttaCylinderLift&) { return 0.0; },
                               [](const ConstantCl& c) { return c.cl; },
                               [s](const NathanLift&) {
                                 if (std::isinf(s)) return 1.120 / 2.333;  // the limit S -> inf
                                 return 1.120 * s / (0.583 + 2.333 * s);
                               },
                               [s](const SawickiLift&) { return s < 0.1 ? 1.5 * s : 0.09 + 0.6 * s; },
                               [s](const FergusonLift&) {
                                 const double x = std::min(s, FergusonLift::kMaxS);
                                 return 0.0504 + 1.2031 * x - 1.1490 * x * x;
                               }},
                    m);
}

double spin_drag_coefficient(const LiftModel& m, double s, double omega) {
  if (std::holds_alternative<NathanLift>(m)) return 0.3008 + 0.0292 * (std::fabs(omega) * kRadPerSecToRpm) / 1000.0;
  if (std::holds_alternative<FergusonLift>(m)) {
    const double x = std::min(s, FergusonLift::kMaxS);
    return 0.1304 + 0.9287 * x - 0.8259 * x * x;
  }
  return 0.0;
}

double spin_rate_at(const SpinDef& spin, double t) {
  return spin.decay_time > 0.0 ? spin.rate * std::exp(-t / spin.decay_time) : spin.rate;
}

bool magnus_owns_drag(const Problem& p) {
  return p.spin && p.spin->use_model_cd && lift_model_has_cd(p.spin->model) && p.drag &&
         std::holds_alternative<QuadraticDrag>(p.drag->model);
}

double launch_spin_factor(const Problem& p) {
  const Vec3 v_rel = p.launch.velocity - p.wind.at(p.launch.position);
  return spin_factor(p.body.diameter / 2.0, p.spin->rate, v_rel.norm());
}

MagnusForce::MagnusForce(const Problem& p)
    : spin(*p.spin),
      radius(p.body.diameter / 2.0),
      area(p.body.area),
      inv_decay(p.spin->decay_time > 0.0 ? 1.0 / p.spin->decay_time : 0.0),
      owns_drag(magnus_owns_drag(p)) {
  const double r = radius;
  if (std::holds_alternative<KuttaSphereLift>(spin.model)) {
    // The book's F_L = (2 pi^2 rho v r^4 omega) / (2 r) = pi^2 rho r^3 omega v.
    kutta = kPi * kPi * r * r * r;
  } else if (std::holds_alternative<KuttaCylinderLift>(spin.model)) {
    kutta = 2.0 * kPi * p.body.length * r * r;  // F_L = 2 pi rho L v r^2 omega
  }
}

void MagnusForce::apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const {
  const double omega = inv_decay > 0.0 ? spin.rate * std::exp(-in.t * inv_decay) : spin.rate;
  const double v = in.speed_rel;
  const double rho = in.air.density;
  const double q = 0.5 * rho * v * v;
  const double s = spin_factor(radius, omega, v);
  double cl = 0.0;
  if (v > 0.0 && omega != 0.0) {
    // |omega x v_rel| = |omega| v sin(theta); zero when the axis is along the flow.
    const Vec3 w = omega * spin.axis;
    const Vec3 wxv = w.cross(in.v_rel);
    Vec3 lift;
    if (is_kutta(spin.model)) {
      lift = (rho * kutta) * wxv;
    } else {
      // 1/2 rho v^2 A C_L along (omega^ x v^), whose length is sin(theta).
      lift = (q * area * lift_coefficient(spin.model, s) / (std::fabs(omega) * v)) * wxv;
    }
    sum.force += lift;
    if (diag && q * area > 0.0) cl = std::copysign(lift.norm() / (q * area), omega);  // output only
  }
  if (owns_drag) {
    const double cd = spin_drag_coefficient(spin.model, s, omega);
    sum.drag -= (0.5 * rho * v * area * cd) * in.v_rel;
    if (diag) {
      diag->reynolds = reynolds(v, 2.0 * radius, in.air.kinematic_viscosity());
      diag->cd = cd;
    }
  }
  if (diag) {
    diag->spin = omega;
    diag->cl = cl;
  }
}

}  // namespace traj
