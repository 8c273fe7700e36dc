#include "forces/magnus.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "forces/drag.hpp"

namespace traj {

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
  return std::visit(Overloaded{[](const KuttaSphereLift&) { return false; }, [](const KuttaCylinderLift&) { return false; },
                               [](const ConstantCl&) { return false; }, [](const NathanLift&) { return true; },
                               [](const SawickiLift&) { return false; }, [](const FergusonLift&) { return true; }},
                    m);
}

double lift_coefficient(const LiftModel& m, double s) {
  const auto* c = std::get_if<ConstantCl>(&m);
  return lift_coefficient(m, s, c ? c->cl : 0.0);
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

}  // namespace traj
