#include "forces/lane_forces.hpp"

#include <variant>

#include "forces/magnus.hpp"
#include "traj/solve.hpp"

namespace traj {

LaneForces::Drag LaneForces::drag_of(const Problem& p) {
  if (!p.drag || magnus_owns_drag(p)) return Drag::none;
  if (std::holds_alternative<LinearDrag>(p.drag->model)) return Drag::linear;
  return Drag::quadratic;
}

LaneForces::Lift LaneForces::lift_of(const Problem& p) {
  if (!p.spin) return Lift::none;
  if (std::holds_alternative<ConstantCl>(p.spin->model)) return Lift::cl;
  if (std::holds_alternative<NathanLift>(p.spin->model)) return Lift::nathan;
  if (std::holds_alternative<SawickiLift>(p.spin->model)) return Lift::sawicki;
  return Lift::ferguson;
}

bool LaneForces::accepts(const Problem& p) {
  if (closed_form_applies(p) || p.solver.method != Method::dop853) return false;
  if (p.rocket || p.mass_rate || !p.recovery.empty() || p.has_coriolis()) return false;
  if (p.atmosphere.model != AtmosphereModel::constant || p.wind.varies()) return false;
  if (p.drag && !magnus_owns_drag(p)) {
    if (std::holds_alternative<StandardDrag>(p.drag->model)) return false;
    if (const auto* q = std::get_if<QuadraticDrag>(&p.drag->model); q && !std::holds_alternative<ConstantCd>(q->cd))
      return false;
  }
  if (p.spin) {
    const LiftModel& m = p.spin->model;
    if (std::holds_alternative<KuttaSphereLift>(m) || std::holds_alternative<KuttaCylinderLift>(m)) return false;
  }
  return true;
}

LaneForces::LaneForces(const Problem& p)
    : drag_(drag_of(p)),
      lift_(lift_of(p)),
      owns_drag_(magnus_owns_drag(p)),
      decay_(p.spin && p.spin->decay_time > 0.0) {}

bool LaneForces::same_models(const Problem& p) const {
  return drag_of(p) == drag_ && lift_of(p) == lift_ && magnus_owns_drag(p) == owns_drag_ &&
         (p.spin && p.spin->decay_time > 0.0) == decay_;
}

void LaneForces::set_lane(int l, const Problem& p) {
  gravity_.set(l, p.gravity);
  for (int i = 0; i < 3; ++i) wind_[i].set(l, p.wind.velocity[i]);
  const double rho = p.atmosphere.constant.density;
  rho_.set(l, rho);
  area_.set(l, p.body.area);
  cd_scale_.set(l, p.drag ? p.drag->cd_scale : 1.0);
  if (drag_ == Drag::linear) lin_.set(l, std::get<LinearDrag>(p.drag->model).k);
  if (drag_ == Drag::quadratic) {
    const double cd = std::get<ConstantCd>(std::get<QuadraticDrag>(p.drag->model).cd).cd;
    quad_.set(l, rho * 0.5 * p.body.area * cd);
  }
  if (p.spin) {
    radius_.set(l, p.body.diameter / 2.0);
    rate_.set(l, p.spin->rate);
    inv_decay_.set(l, p.spin->decay_time > 0.0 ? 1.0 / p.spin->decay_time : 0.0);
    for (int i = 0; i < 3; ++i) axis_[i].set(l, p.spin->axis[i]);
    if (const auto* c = std::get_if<ConstantCl>(&p.spin->model)) cl_.set(l, c->cl);
  }
}

}  // namespace traj
